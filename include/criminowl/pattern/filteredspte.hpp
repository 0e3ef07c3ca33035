// filteredspte (C++ twin): spte box-filtered over a footprint.
// GLSL and doc block: glsl/criminowl/pattern/filteredspte.glsl
// use: T filteredspte(T edge0, T edge1, T fuzz, T period, T x, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/math/wrapperiod.hpp"
#include "criminowl/pattern/filteredsmoothpulsetrain.hpp"
#include "criminowl/pattern/filteredsmoothstep.hpp"
#include "criminowl/pattern/spte.hpp"

namespace criminowl {

// The mean of 1 - s(|d|) over a window of width r centred c from a pulse centre and q from the
// next midpoint, folded at both (see the GLSL).
template <class T>
T filteredspteWindow(T e0, T e1, T c, T q, T halfPeriod, T r) {
  if (!(r >= fltMin<T>())) return T(1) - safesmoothstep(e0, e1, c);
  T hr = T(0.5) * r;
  T below = glm::max(hr - c, T(0));
  T above = glm::max(hr - q, T(0));
  T len = r;
  T mid = c;
  if (below > T(0) && above > T(0)) {
    len = halfPeriod;
    mid = T(0.5) * halfPeriod;
  } else if (below > T(0)) {
    len = c + hr;
    mid = T(0.5) * len;
  } else if (above > T(0)) {
    len = q + hr;
    mid = halfPeriod - T(0.5) * len;
  }
  T ramp = len * filteredsmoothstep(e0, e1, mid, len) + below * filteredsmoothstep(e0, e1, T(0.5) * below, below) +
           above * filteredsmoothstep(e0, e1, halfPeriod - T(0.5) * above, above);
  return glm::clamp(T(1) - ramp / glm::max(r, fltMin<T>()), T(0), T(1));
}

template <class T>
T filteredspte(T edge0, T edge1, T fuzz, T period, T x, T width) {
  T w = glm::min(glm::abs(width), filterMaxWidth<T>());
  if (!(w >= fltMin<T>())) return spte(edge0, edge1, fuzz, period, x);
  T halfFuzz = T(0.5) * glm::max(fuzz, T(0));
  T centre = T(0.5) * edge0 + T(0.5) * edge1;
  T halfWidth = glm::max(T(0.5) * edge1 - T(0.5) * edge0, T(0));
  T offset = glm::clamp(x - centre, -fltMax<T>(), fltMax<T>());
  T e0 = halfWidth - halfFuzz;
  T e1 = glm::min(halfWidth + halfFuzz, fltMax<T>());
  if (!(period >= fltMin<T>())) return filteredspteWindow(e0, e1, glm::abs(offset), fltMax<T>(), fltMax<T>(), w);
  T halfPeriod = T(0.5) * period;
  T u = wrapperiod(offset, period);
  T c = glm::min(u, period - u);
  T q = glm::max(halfPeriod - c, T(0));
  T mean = T(1) - filteredsmoothstep(e0, e1, T(0.5) * halfPeriod, halfPeriod);
  T periods = w / period;
  if (!(periods < T(kFilterMaxPeriods))) return mean;
  T n = glm::floor(periods);
  T rest = glm::clamp(w - n * period, T(0), period);
  bool odd = n - T(2) * glm::floor(T(0.5) * n) >= T(0.5);
  T local = filteredspteWindow(e0, e1, odd ? q : c, odd ? c : q, halfPeriod, rest);
  return glm::clamp(mean + (rest / w) * (local - mean), T(0), T(1));
}

}  // namespace criminowl
