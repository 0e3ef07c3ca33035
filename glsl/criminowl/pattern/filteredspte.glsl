/*
name: filteredspte
description: spte box-filtered over a footprint: the mean of spte(edge0, edge1, fuzz, period, t)
  over t in [x - width/2, x + width/2]. spte is a function of the distance d to the nearest pulse
  centre, 1 - s(d) with s a smoothstep of d, and d is a triangle wave: even about each centre and
  about each midpoint between two centres. So a window folds at those points into pieces of
  [0, period/2] that each start or end at a fold, and each piece is a filteredsmoothstep of d
  (filteredspteWindow). Whole periods in the window contribute the mean over a period, as in
  filteredsmoothpulsetrain. At width 0 it is spte; at a width of many periods the mean, the duty
  cycle (edge1 - edge0) / period while the ramps fit in the period.
use: float filteredspte(float edge0, float edge1, float fuzz, float period, float x, float width)
reference: Apodaca & Gritz 2000, "Advanced RenderMan", ch. 11, filteredpulsetrain (whole periods
  and the remainder), on spte's pulse; filteredsmoothstep for each piece
guards:
  - spte's (fuzz < 0, reversed edges, overlapping ramps, period < kFltMin, overflow).
  - width as filteredsmoothstep (magnitude, NaN and tiny: unfiltered, clamped to kFilterMaxWidth).
  - period < kFltMin: one pulse; the window folds at its centre only.
  - more than kFilterMaxPeriods (2^24) periods in the window: the mean.
tolerance: abs 1e-4 over spte's checked domain: d is off as in spte and the filtered slope is at
  most the unfiltered's, so spte's 1e-4 holds; each piece adds filteredsmoothstep's 3e-6, weighted
  by its share of the window.
*/
#ifndef FNC_FILTEREDSPTE
#define FNC_FILTEREDSPTE

#include "criminowl/math/constants.glsl"
#include "criminowl/math/wrapperiod.glsl"
#include "criminowl/pattern/filteredsmoothpulsetrain.glsl"
#include "criminowl/pattern/filteredsmoothstep.glsl"
#include "criminowl/pattern/spte.glsl"

// The mean of 1 - s(|d|), s = smoothstep(e0, e1, .), over a window of width r whose centre is c
// from a pulse centre and q from the next midpoint (q = kFltMax for a single pulse), with
// c + q = halfPeriod (a window narrower than kFltMin is the point c): the window's part on the far side of the centre (below) and past the
// midpoint (above) are folded back, and each piece of [0, halfPeriod] is filtered where it lies.
float filteredspteWindow(float e0, float e1, float c, float q, float halfPeriod, float r) {
  if (!(r >= kFltMin)) return 1.0 - safesmoothstep(e0, e1, c);
  float hr = 0.5 * r;
  float below = max(hr - c, 0.0);
  float above = max(hr - q, 0.0);
  float len = r;
  float mid = c;
  if (below > 0.0 && above > 0.0) {
    len = halfPeriod;
    mid = 0.5 * halfPeriod;
  } else if (below > 0.0) {
    len = c + hr;
    mid = 0.5 * len;
  } else if (above > 0.0) {
    len = q + hr;
    mid = halfPeriod - 0.5 * len;
  }
  float ramp = len * filteredsmoothstep(e0, e1, mid, len) + below * filteredsmoothstep(e0, e1, 0.5 * below, below) +
               above * filteredsmoothstep(e0, e1, halfPeriod - 0.5 * above, above);
  return clamp(1.0 - ramp / max(r, kFltMin), 0.0, 1.0);
}

float filteredspte(float edge0, float edge1, float fuzz, float period, float x, float width) {
  float w = min(abs(width), kFilterMaxWidth);
  if (!(w >= kFltMin)) return spte(edge0, edge1, fuzz, period, x);
  float halfFuzz = 0.5 * max(fuzz, 0.0);
  float centre = 0.5 * edge0 + 0.5 * edge1;
  float halfWidth = max(0.5 * edge1 - 0.5 * edge0, 0.0);
  float offset = clamp(x - centre, -kFltMax, kFltMax);
  float e0 = halfWidth - halfFuzz;
  float e1 = min(halfWidth + halfFuzz, kFltMax);
  if (!(period >= kFltMin)) return filteredspteWindow(e0, e1, abs(offset), kFltMax, kFltMax, w);
  float halfPeriod = 0.5 * period;
  float u = wrapperiod(offset, period);
  float c = min(u, period - u);
  float q = max(halfPeriod - c, 0.0);
  float mean = 1.0 - filteredsmoothstep(e0, e1, 0.5 * halfPeriod, halfPeriod);
  float periods = w / period;
  if (!(periods < kFilterMaxPeriods)) return mean;
  float n = floor(periods);
  float rest = clamp(w - n * period, 0.0, period);
  bool odd = n - 2.0 * floor(0.5 * n) >= 0.5;
  float local = filteredspteWindow(e0, e1, odd ? q : c, odd ? c : q, halfPeriod, rest);
  return clamp(mean + (rest / w) * (local - mean), 0.0, 1.0);
}

#endif
