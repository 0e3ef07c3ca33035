/*
name: turbulenced
description: turbulence with its analytic gradient: vec4(turbulence, d/dx, d/dy, d/dz). The value
  is turbulence's, the same operations in the same order; the gradient is fbmd's with each octave's
  gradient times the sign of its noise (d|n| = sign(n) dn). Where an octave's noise is exactly 0,
  |n| has a kink and no derivative: there the octave contributes 0, the mean of the two one-sided
  derivatives (+-dn), which is also what a symmetric difference across the kink tends to. The kink
  is a set of measure 0 (the noise's zero surfaces); next to it the gradient jumps by
  2 w frequency |dn| / sum w, as turbulence's creases do.
use: vec4 turbulenced(vec3 p, float octaves, float lacunarity, float gain)
reference: turbulence (Perlin 1985, "An Image Synthesizer"); gradientnoised for each octave
guards: turbulence's; sign(0) = 0 at the kink.
tolerance: value abs 1.3e-3 as turbulence (tol::kTurbulenceAbs); gradient abs 0.25 as fbmd
  (tol::kTurbulencedGradientAbs = kFbmdAbs: each octave's term is fbmd's times a fixed sign), on
  fbmd's domain. Next to a zero surface a rounding of n can flip the sign and the gradient by
  2 w frequency |dn| / sum w: there the bound is widened, sample by sample, by that jump for each
  octave whose double n lies within the float evaluation's error of 0 (its coordinate's roundings,
  an ULP either way, times the noise's slope 3.615 per axis, plus gradientnoised's own 4e-5;
  harness/library/widening_noise.hpp). `criminowl check` counts those samples (0.7% of them).
*/
#ifndef FNC_TURBULENCED
#define FNC_TURBULENCED

#include "criminowl/noise/fbmd.glsl"

vec4 turbulenced(vec3 p, float octaves, float lacunarity, float gain) {
  return noiseOctavesd(p, octaves, lacunarity, gain, true);
}

#endif
