// tonemapACES (C++ twin): Narkowicz's ACES fit and the exposure in stops.
// GLSL and doc block: glsl/criminowl/color/tonemapACES.glsl
// use: glm::vec<3, T> tonemapACES(glm::vec<3, T> x);
//      glm::vec<3, T> exposeEV(glm::vec<3, T> x, T ev)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

// 2^62: the largest input of tonemapACES (see guards).
constexpr float kAcesMaxInput = 4611686018427387904.0f;
// Exposures beyond +-64 stops are clamped.
constexpr float kExposureMaxEV = 64.0f;
// 2^63: the largest |x| exposeEV scales, so that 2^63 2^64 stays finite.
constexpr float kExposureMaxInput = 9223372036854775808.0f;
// Half's (the GLSL's CRIMINOWL_HALF branch): the input limit and the exposure range.
constexpr float kAcesMaxInputHalf = 128.0f;
constexpr float kExposureMaxEVHalf = 15.0f;
constexpr float kExposureMaxInputHalf = kFltMaxHalf;

template <class T>
glm::vec<3, T> tonemapACES(glm::vec<3, T> x) {
  using V = glm::vec<3, T>;
  x = glm::clamp(x, V(0), V(T(kIsHalf<T> ? kAcesMaxInputHalf : kAcesMaxInput)));
  const V num = x * (T(2.51) * x + T(0.03));
  const V den = x * (T(2.43) * x + T(0.59)) + T(0.14);
  return glm::clamp(num / den, V(0), V(1));
}

template <class T>
glm::vec<3, T> exposeEV(glm::vec<3, T> x, T ev) {
  using V = glm::vec<3, T>;
  const T maxEV = T(kIsHalf<T> ? kExposureMaxEVHalf : kExposureMaxEV);
  const T maxInput = T(kIsHalf<T> ? kExposureMaxInputHalf : kExposureMaxInput);
  ev = glm::clamp(ev, -maxEV, maxEV);
  x = glm::clamp(x, V(-maxInput), V(maxInput));
  return glm::clamp(x * glm::exp2(ev), V(-fltMax<T>()), V(fltMax<T>()));
}

}  // namespace criminowl
