// filteredeye (C++ twin): eye's rings box-filtered over a footprint mapped to the ring phase.
// GLSL and doc block: glsl/criminowl/pattern/filteredeye.glsl
// use: T filteredeye(glm::vec<2, T> p, T fuzz, T gap, T thickness, T warp, T exponent, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/pattern/eye.hpp"
#include "criminowl/pattern/filteredspte.hpp"

namespace criminowl {

template <class T>
T filteredeye(glm::vec<2, T> p, T fuzz, T gap, T thickness, T warp, T exponent, T width) {
  using V = glm::vec<2, T>;
  if (!(glm::abs(width) >= fltMin<T>())) return eye(p, fuzz, gap, thickness, warp, exponent);
  T ringWidth = glm::max(thickness, T(0));
  T pitch = glm::min(glm::max(gap, T(0)) + ringWidth, fltMax<T>());
  T w = glm::clamp(warp, T(0), T(1));
  T inverseExponent = T(1) / glm::clamp(exponent, T(kEyeMinExponent), T(kEyeMaxExponent));
  V q = glm::clamp(p, V(-patternMaxCoord<T>()), V(patternMaxCoord<T>()));
  T r = safelength(p);
  T sum = r >= fltMin<T>() ? (q.x + q.y) / r : T(1);
  T sumPow = glm::pow(glm::max(sum, T(0)), inverseExponent);
  T rawFactor = (T(1) - w) + sumPow * w;
  T factor = glm::max(rawFactor, T(kEyeMinPeriodScale));
  T period = glm::min(pitch * factor, fltMax<T>());
  T s = glm::min(glm::pow(r, inverseExponent), fltMax<T>());
  T rr = glm::max(r, fltMin<T>());
  V dir = r >= fltMin<T>() ? q / r : V(T(0));
  V gradS = glm::min(inverseExponent * (s / rr), fltMax<T>()) * dir;
  T dFactor = rawFactor > T(kEyeMinPeriodScale) && sum >= fltMin<T>()
                  ? w * inverseExponent * sumPow / glm::max(sum, fltMin<T>())
                  : T(0);
  V gradSum = (V(T(1)) - sum * dir) / rr;
  V gradP = glm::clamp(pitch * dFactor * gradSum, V(-fltMax<T>()), V(fltMax<T>()));
  T phase = period >= fltMin<T>() ? s / period : T(0);
  V g = glm::clamp(gradS - phase * gradP, V(-fltMax<T>()), V(fltMax<T>()));
  T footprint = glm::min(glm::abs(width) * safelength(g), fltMax<T>());
  return filteredspte(-T(0.5) * ringWidth, T(0.5) * ringWidth, fuzz, period, s, footprint);
}

}  // namespace criminowl
