// filteredsmoothpulsetrain (C++ twin): smoothpulsetrain box-filtered over a footprint.
// GLSL and doc block: glsl/criminowl/pattern/filteredsmoothpulsetrain.glsl
// use: T filteredsmoothpulsetrain(T e0, T e1, T e2, T e3, T period, T x, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/wrapperiod.hpp"
#include "criminowl/pattern/filteredsmoothpulse.hpp"
#include "criminowl/pattern/smoothpulse.hpp"

namespace criminowl {

// Past 2^24 periods in the window the remainder cannot be resolved in float.
constexpr float kFilterMaxPeriods = 16777216.0f;

template <class T>
T filteredsmoothpulsetrain(T e0, T e1, T e2, T e3, T period, T x, T width) {
  T w = glm::min(glm::abs(width), filterMaxWidth<T>());
  if (!(period >= fltMin<T>())) return filteredsmoothpulse(e0, e1, e2, e3, x, w);
  T y = wrapperiod(x, period);
  if (!(w >= fltMin<T>())) return smoothpulse(e0, e1, e2, e3, y);
  T mean = filteredsmoothpulse(e0, e1, e2, e3, T(0.5) * period, period);
  T periods = w / period;
  if (!(periods < T(kFilterMaxPeriods))) return mean;
  T n = glm::floor(periods);
  T rest = glm::clamp(w - n * period, T(0), period);
  T c = n - T(2) * glm::floor(T(0.5) * n) >= T(0.5) ? wrapperiod(y + T(0.5) * period, period) : y;
  T image = c > T(0.5) * period ? c - period : c + period;
  T local = filteredsmoothpulse(e0, e1, e2, e3, c, rest) + filteredsmoothpulse(e0, e1, e2, e3, image, rest);
  return glm::clamp(mean + (rest / w) * (local - mean), T(0), T(1));
}

}  // namespace criminowl
