// filteredsmoothstep (C++ twin): safesmoothstep box-filtered over a footprint, in closed form.
// GLSL and doc block: glsl/criminowl/pattern/filteredsmoothstep.glsl
// use: T filteredsmoothstep(T edge0, T edge1, T x, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"

namespace criminowl {

// The widest footprint taken: a quarter of kFltMax (of half's for criminowl::half, as the GLSL's
// CRIMINOWL_HALF branch computes it from its kFltMax).
constexpr float kFilterMaxWidth = 0.25f * kFltMax;
template <class T>
T filterMaxWidth() {
  return T(kIsHalf<T> ? 0.25f * kFltMaxHalf : kFilterMaxWidth);
}

// The integral of the ramp over its first len of its width (both on halves): len t^2 (1 - t/2).
template <class T>
T filteredsmoothstepHead(T len, T ramp) {
  T t = glm::clamp(len / ramp, T(0), T(1));
  return len * t * t * (T(1) - T(0.5) * t);
}

template <class T>
T filteredsmoothstep(T edge0, T edge1, T x, T width) {
  T w = glm::min(glm::abs(width), filterMaxWidth<T>());
  if (!(w >= fltMin<T>())) return safesmoothstep(edge0, edge1, x);
  T h = T(0.25) * w;
  T u = T(0.5) * x - T(0.5) * edge0;
  T r = T(0.5) * edge1 - T(0.5) * edge0;
  if (!(r >= fltMin<T>())) return glm::clamp(u / (T(2) * h) + T(0.5), T(0), T(1));
  T v = T(0.5) * x - T(0.5) * edge1;
  if (u + h <= T(0)) return T(0);
  if (v - h >= T(0)) return T(1);
  if (u - h >= T(0) && v + h <= T(0)) {
    T t = glm::clamp(u / r, T(0), T(1));
    T k = h / r;
    return glm::clamp(t * t * (T(3) - T(2) * t) + (T(1) - T(2) * t) * k * k, T(0), T(1));
  }
  T ramp;
  if (u - h <= T(0)) {
    ramp = filteredsmoothstepHead(glm::min(u + h, r), r);
  } else {
    T tail = h - v;
    ramp = tail - filteredsmoothstepHead(tail, r);
  }
  return glm::clamp((ramp + glm::max(v + h, T(0))) / (T(2) * h), T(0), T(1));
}

}  // namespace criminowl
