// wrapperiod (C++ twin): x wrapped into one period, GLSL mod made total.
// GLSL and doc block: glsl/criminowl/math/wrapperiod.glsl
// use: T wrapperiod(T x, T period)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
T wrapperiod(T x, T period) {
  if (!(period >= fltMin<T>())) return x;
  return glm::clamp(x - period * glm::floor(x / period), T(0), period);
}

}  // namespace criminowl
