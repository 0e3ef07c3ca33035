// eye (C++ twin): the owl-eye rings (the paper's Algorithm 2).
// GLSL and doc block: glsl/criminowl/pattern/eye.glsl
// use: T eye(glm::vec<2, T> p, T fuzz, T gap, T thickness, T warp, T exponent)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/pattern/spte.hpp"

namespace criminowl {

constexpr float kEyeMinExponent = 0.0625f;
constexpr float kEyeMaxExponent = 16.0f;
constexpr float kEyeMinPeriodScale = 0.00390625f;

template <class T>
T eye(glm::vec<2, T> p, T fuzz, T gap, T thickness, T warp, T exponent) {
  using V = glm::vec<2, T>;
  T width = glm::max(thickness, T(0));
  T pitch = glm::min(glm::max(gap, T(0)) + width, fltMax<T>());
  T w = glm::clamp(warp, T(0), T(1));
  T inverseExponent = T(1) / glm::clamp(exponent, T(kEyeMinExponent), T(kEyeMaxExponent));
  V q = glm::clamp(p, V(-patternMaxCoord<T>()), V(patternMaxCoord<T>()));
  T r = safelength(p);
  T sum = r >= fltMin<T>() ? (q.x + q.y) / r : T(1);
  T factor = glm::max((T(1) - w) + glm::pow(glm::max(sum, T(0)), inverseExponent) * w, T(kEyeMinPeriodScale));
  T period = glm::min(pitch * factor, fltMax<T>());
  return spte(-T(0.5) * width, T(0.5) * width, fuzz, period, glm::min(glm::pow(r, inverseExponent), fltMax<T>()));
}

}  // namespace criminowl
