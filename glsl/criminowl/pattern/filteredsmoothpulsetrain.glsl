/*
name: filteredsmoothpulsetrain
description: smoothpulsetrain box-filtered over a footprint: the mean of the train over
  [x - width/2, x + width/2]. The whole periods in the window contribute the train's mean over a
  period (the filtered pulse over [0, period]); what is left, a window of less than one period
  centred on x, or x + period/2 when the count of whole periods is odd, is the filtered pulse
  there plus the filtered pulse one period over (its neighbour, on the side the window is
  nearer). At width 0 it is smoothpulsetrain; at a width of many periods, the mean (the duty
  cycle).
use: float filteredsmoothpulsetrain(float e0, float e1, float e2, float e3, float period, float x,
  float width)
reference: Apodaca & Gritz 2000, "Advanced RenderMan", ch. 11, filteredpulsetrain (the integral of
  a pulse train: whole periods times the pulse's area, plus the remainder), here with smooth sides
guards:
  - period < kFltMin: the single pulse, filteredsmoothpulse.
  - width as filteredsmoothstep (magnitude, NaN and tiny: unfiltered, clamped to kFilterMaxWidth).
  - more than kFilterMaxPeriods (2^24) periods in the window: float cannot hold the remainder;
    the mean is returned (the remainder's share is below 2^-24 anyway).
  - a pulse reaching outside [0, period] (where smoothpulsetrain itself is discontinuous): the
    neighbour's images are of the whole pulse, so this is the mean of the pulse repeated, not of
    smoothpulsetrain's cut-off copy; spte is the train that is continuous for any edges.
tolerance: abs 1e-4 over the checked domain (smoothpulsetrain's: |x| <= 8, ramps >= period/16):
  the wrapped x is off as in smoothpulsetrain, and the filtered slope is at most the unfiltered's,
  so its 1e-4 holds; the mean and the remainder's weight add a few ULP.
*/
#ifndef FNC_FILTEREDSMOOTHPULSETRAIN
#define FNC_FILTEREDSMOOTHPULSETRAIN

#include "criminowl/math/constants.glsl"
#include "criminowl/math/wrapperiod.glsl"
#include "criminowl/pattern/filteredsmoothpulse.glsl"
#include "criminowl/pattern/smoothpulse.glsl"

// Past 2^24 periods in the window the remainder cannot be resolved in float.
const float kFilterMaxPeriods = 16777216.0;

float filteredsmoothpulsetrain(float e0, float e1, float e2, float e3, float period, float x, float width) {
  float w = min(abs(width), kFilterMaxWidth);
  if (!(period >= kFltMin)) return filteredsmoothpulse(e0, e1, e2, e3, x, w);
  float y = wrapperiod(x, period);
  if (!(w >= kFltMin)) return smoothpulse(e0, e1, e2, e3, y);
  float mean = filteredsmoothpulse(e0, e1, e2, e3, 0.5 * period, period);
  float periods = w / period;
  if (!(periods < kFilterMaxPeriods)) return mean;
  float n = floor(periods);
  float rest = clamp(w - n * period, 0.0, period);
  float c = n - 2.0 * floor(0.5 * n) >= 0.5 ? wrapperiod(y + 0.5 * period, period) : y;
  float image = c > 0.5 * period ? c - period : c + period;
  float local = filteredsmoothpulse(e0, e1, e2, e3, c, rest) + filteredsmoothpulse(e0, e1, e2, e3, image, rest);
  return clamp(mean + (rest / w) * (local - mean), 0.0, 1.0);
}

#endif
