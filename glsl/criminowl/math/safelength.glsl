/*
name: safelength
description: length of a 2D pattern coordinate that cannot overflow: the components are clamped to
  +-kPatternMaxCoord (2^60) first.
use: float safelength(vec2 p)
reference: GLSL 4.50 section 8.5, length(x) = sqrt(dot(x, x))
guards:
  - |p| beyond 2^64 (dot(p, p) overflows to inf): components clamped to +-2^60, so the result is at
    most 2^60.5. Below 2^60 the clamp changes nothing; above it no pattern of unit scale is
    representable in float, so only finiteness matters there.
  - tiny p (dot underflows to 0): returns 0, which the patterns treat as their centre.
tolerance: 2.5 ULP (sqrt is inherited from 1/inversesqrt in GLSL 4.50 section 4.7.1: 2 ULP, plus
  the rounding of the dot product)
envelope: safelength is tighter than the GLSL 4.60 envelope: GLSL's sqrt is 1 / inversesqrt, 2 ULP
  and then the division's 2.5, where the 2.5 ULP above counts sqrt as 2; so it is a claim about
  llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds any conforming GPU
  (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_SAFELENGTH
#define FNC_SAFELENGTH

#include "criminowl/math/constants.glsl"

float safelength(vec2 p) {
  return length(clamp(p, -kPatternMaxCoord, kPatternMaxCoord));
}

#endif
