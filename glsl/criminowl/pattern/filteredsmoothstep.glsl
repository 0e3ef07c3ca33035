/*
name: filteredsmoothstep
description: safesmoothstep box-filtered over a footprint: the mean of safesmoothstep(edge0,
  edge1, t) over t in [x - width/2, x + width/2], in closed form. width is the footprint in the
  units of x (fwidth(x) in a fragment shader, or given). At width 0 it is safesmoothstep itself.
  Written so that no term cancels: the window is measured from each edge (u = x - edge0,
  v = x - edge1, each rounded once), a window inside the ramp is the cubic's exact mean
  s(t) + (1 - 2t) (h / r)^2 (h the window's half width, r the ramp's), and a window across an
  edge sums pieces that start at that edge, where the integral of the ramp from its start is
  L t^2 (1 - t / 2) (t = L / r) and to its end L - that, by the ramp's symmetry.
use: float filteredsmoothstep(float edge0, float edge1, float x, float width)
reference: Apodaca & Gritz 2000, "Advanced RenderMan", ch. 11 (shader antialiasing: box-filtering
  a pattern by integrating it over the filter's width in closed form, as filteredpulse does for the
  step); the integral of 3t^2 - 2t^3 is t^3 - t^4 / 2
guards:
  - width negative: its magnitude (a signed derivative passed as it is); NaN or below kFltMin
    (zero, denormal): safesmoothstep, unfiltered.
  - width beyond kFilterMaxWidth (a quarter of kFltMax, inf included): clamped, so that no
    window end overflows; such a window sees 1/2.
  - edge1 - edge0 below 2 kFltMin (safesmoothstep's step): the box filter of step(edge0, x),
    clamp((x - edge0) / width + 1/2, 0, 1).
  - huge x or edges: everything is computed on halves, as in safesmoothstep.
tolerance: abs 3e-6 in [0, 1]: a window inside the ramp is safesmoothstep's 1.5e-6 plus the
  correction's few ULP; across an edge the result's sensitivity to u or v is the filtered slope,
  at most min(1.5 / ramp, 1 / width), times their 0.5 ULP, and the pieces and the division add
  about 8 ULP of the result.
*/
#ifndef FNC_FILTEREDSMOOTHSTEP
#define FNC_FILTEREDSMOOTHSTEP

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safesmoothstep.glsl"

// The widest footprint taken: a quarter of kFltMax, so that x +- width/2 on halves stays finite.
const float kFilterMaxWidth = 0.25 * kFltMax;

// The integral of the ramp over its first L of its width r (both on halves): L t^2 (1 - t/2).
float filteredsmoothstepHead(float len, float ramp) {
  float t = clamp(len / ramp, 0.0, 1.0);
  return len * t * t * (1.0 - 0.5 * t);
}

float filteredsmoothstep(float edge0, float edge1, float x, float width) {
  float w = min(abs(width), kFilterMaxWidth);
  if (!(w >= kFltMin)) return safesmoothstep(edge0, edge1, x);
  float h = 0.25 * w;
  float u = 0.5 * x - 0.5 * edge0;
  float r = 0.5 * edge1 - 0.5 * edge0;
  if (!(r >= kFltMin)) return clamp(u / (2.0 * h) + 0.5, 0.0, 1.0);
  float v = 0.5 * x - 0.5 * edge1;
  if (u + h <= 0.0) return 0.0;
  if (v - h >= 0.0) return 1.0;
  if (u - h >= 0.0 && v + h <= 0.0) {
    float t = clamp(u / r, 0.0, 1.0);
    float k = h / r;
    return clamp(t * t * (3.0 - 2.0 * t) + (1.0 - 2.0 * t) * k * k, 0.0, 1.0);
  }
  float ramp;
  if (u - h <= 0.0) {
    ramp = filteredsmoothstepHead(min(u + h, r), r);
  } else {
    float tail = h - v;
    ramp = tail - filteredsmoothstepHead(tail, r);
  }
  return clamp((ramp + max(v + h, 0.0)) / (2.0 * h), 0.0, 1.0);
}

#endif
