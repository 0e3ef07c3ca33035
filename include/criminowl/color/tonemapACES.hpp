// tonemapACES (C++ twin): Narkowicz's ACES fit and the exposure in stops.
// GLSL and doc block: glsl/criminowl/color/tonemapACES.glsl
// use: glm::vec<3, T> tonemapACES(glm::vec<3, T> x);
//      glm::vec<3, T> exposeEV(glm::vec<3, T> x, T ev)
#pragma once

#include "criminowl/scalar.hpp"

namespace criminowl {

// 2^62: the largest input of tonemapACES (see guards).
constexpr float kAcesMaxInput = 4611686018427387904.0f;
// Exposures beyond +-64 stops are clamped.
constexpr float kExposureMaxEV = 64.0f;
// 2^63: the largest |x| exposeEV scales, so that 2^63 2^64 stays finite.
constexpr float kExposureMaxInput = 9223372036854775808.0f;

template <class T>
glm::vec<3, T> tonemapACES(glm::vec<3, T> x) {
  using V = glm::vec<3, T>;
  x = glm::clamp(x, V(0), V(T(kAcesMaxInput)));
  const V num = x * (T(2.51) * x + T(0.03));
  const V den = x * (T(2.43) * x + T(0.59)) + T(0.14);
  return glm::clamp(num / den, V(0), V(1));
}

template <class T>
glm::vec<3, T> exposeEV(glm::vec<3, T> x, T ev) {
  using V = glm::vec<3, T>;
  ev = glm::clamp(ev, -T(kExposureMaxEV), T(kExposureMaxEV));
  x = glm::clamp(x, V(-T(kExposureMaxInput)), V(T(kExposureMaxInput)));
  return x * glm::exp2(ev);
}

}  // namespace criminowl
