// spte (C++ twin): a smooth pulse train with the same fuzz on each side.
// GLSL and doc block: glsl/criminowl/pattern/spte.glsl
// use: T spte(T edge0, T edge1, T fuzz, T period, T x)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/math/wrapperiod.hpp"

namespace criminowl {

template <class T>
T spte(T edge0, T edge1, T fuzz, T period, T x) {
  T halfFuzz = T(0.5) * glm::max(fuzz, T(0));
  T centre = T(0.5) * edge0 + T(0.5) * edge1;
  T halfWidth = glm::max(T(0.5) * edge1 - T(0.5) * edge0, T(0));
  T offset = glm::clamp(x - centre, -fltMax<T>(), fltMax<T>());
  T d;
  if (period >= fltMin<T>()) {
    T u = wrapperiod(offset, period);
    d = glm::min(u, period - u);
  } else {
    d = glm::abs(offset);
  }
  return T(1) - safesmoothstep(halfWidth - halfFuzz, glm::min(halfWidth + halfFuzz, fltMax<T>()), d);
}

}  // namespace criminowl
