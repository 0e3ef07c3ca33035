/*
name: filteredeye
description: eye's rings box-filtered over a footprint. The rings are spte of s = r^(1/e) with
  the period P(p) = g mix(1, sum^(1/e), warp); a footprint of width in p's units covers
  width |grad s - (s / P) grad P| of s in the pattern's own units (the ring phase s / P moves at
  |grad (s / P)|, and spte's x and period are both in units of s), and the result is filteredspte
  over that width. The gradients are analytic:
    grad s   = (1/e) (s / r) p / r
    grad sum = ((1, 1) - sum p / r) / r
    grad P   = g warp (1/e) sum^(1/e - 1) grad sum   (0 where P is floored or sum <= 0)
  At width 0 it is eye; where the rings crowd (warp 1, near the line x = -y) the footprint covers
  many of them and the result goes to their mean.
use: float filteredeye(vec2 p, float fuzz, float gap, float thickness, float warp, float exponent,
  float width)
reference: "Principles of Rendering: Criminowl", Algorithm 2 (the eye); filteredspte; the
  footprint mapped by the phase's gradient, as in Apodaca & Gritz 2000, "Advanced RenderMan",
  ch. 11 (filter widths carried through a change of variables by the derivative)
guards:
  - eye's (centre, sum <= 0, the period floor, warp and exponent clamps, overflow).
  - r < kFltMin: the gradients are taken at r = kFltMin (the direction is undefined at the
    centre); a period below kFltMin: the phase's second term is 0.
  - the mapped width overflowing or NaN: clamped to kFltMax; NaN is unfiltered (filteredspte).
  - width as filteredspte (magnitude; NaN or tiny: unfiltered).
tolerance: abs 1e-3 over eye's checked domain: s and the period carry eye's errors, the filtered
  slope is at most the unfiltered's, and the mapped width's relative error of a few 1e-6 moves the
  mean by no more than that.
*/
#ifndef FNC_FILTEREDEYE
#define FNC_FILTEREDEYE

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safelength.glsl"
#include "criminowl/pattern/eye.glsl"
#include "criminowl/pattern/filteredspte.glsl"

float filteredeye(vec2 p, float fuzz, float gap, float thickness, float warp, float exponent, float width) {
  if (!(abs(width) >= kFltMin)) return eye(p, fuzz, gap, thickness, warp, exponent);
  float ringWidth = max(thickness, 0.0);
  float pitch = min(max(gap, 0.0) + ringWidth, kFltMax);
  float w = clamp(warp, 0.0, 1.0);
  float inverseExponent = 1.0 / clamp(exponent, kEyeMinExponent, kEyeMaxExponent);
  vec2 q = clamp(p, -kPatternMaxCoord, kPatternMaxCoord);
  float r = safelength(p);
  float sum = r >= kFltMin ? (q.x + q.y) / r : 1.0;
  float sumPow = pow(max(sum, 0.0), inverseExponent);
  float rawFactor = (1.0 - w) + sumPow * w;
  float factor = max(rawFactor, kEyeMinPeriodScale);
  float period = min(pitch * factor, kFltMax);
  float s = min(pow(r, inverseExponent), kFltMax);
  float rr = max(r, kFltMin);
  vec2 dir = r >= kFltMin ? q / r : vec2(0.0);
  vec2 gradS = min(inverseExponent * (s / rr), kFltMax) * dir;
  float dFactor = rawFactor > kEyeMinPeriodScale && sum >= kFltMin ? w * inverseExponent * sumPow / max(sum, kFltMin) : 0.0;
  vec2 gradSum = (vec2(1.0) - sum * dir) / rr;
  vec2 gradP = clamp(pitch * dFactor * gradSum, -kFltMax, kFltMax);
  float phase = period >= kFltMin ? s / period : 0.0;
  vec2 g = clamp(gradS - phase * gradP, -kFltMax, kFltMax);
  float footprint = min(abs(width) * safelength(g), kFltMax);
  return filteredspte(-0.5 * ringWidth, 0.5 * ringWidth, fuzz, period, s, footprint);
}

#endif
