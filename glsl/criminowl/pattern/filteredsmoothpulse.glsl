/*
name: filteredsmoothpulse
description: smoothpulse box-filtered over a footprint: the mean of smoothpulse(e0, e1, e2, e3, t)
  over t in [x - width/2, x + width/2], the difference of the two filtered steps. At width 0 it
  is smoothpulse; a footprint much wider than the pulse sees its integral spread over the width.
use: float filteredsmoothpulse(float e0, float e1, float e2, float e3, float x, float width)
reference: Apodaca & Gritz 2000, "Advanced RenderMan", ch. 11, filteredpulse (the box-filtered
  pulse as a difference of integrated steps), here with smooth sides (filteredsmoothstep)
guards: filteredsmoothstep's. Edges out of order (e2 < e0 or e3 < e1): the difference is clamped at
  0 as in smoothpulse, which is then not the mean of the clamped pulse (the mean of a difference
  that goes negative); for ordered edges the difference never goes negative and is exact.
tolerance: abs 6e-6: two filteredsmoothstep errors (3e-6 each) and one exact subtraction.
*/
#ifndef FNC_FILTEREDSMOOTHPULSE
#define FNC_FILTEREDSMOOTHPULSE

#include "criminowl/pattern/filteredsmoothstep.glsl"

float filteredsmoothpulse(float e0, float e1, float e2, float e3, float x, float width) {
  return max(filteredsmoothstep(e0, e1, x, width) - filteredsmoothstep(e2, e3, x, width), 0.0);
}

#endif
