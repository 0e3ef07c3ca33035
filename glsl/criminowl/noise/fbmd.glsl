/*
name: fbmd
description: fbm with its analytic gradient: vec4(fbm, d/dx, d/dy, d/dz). The value is fbm's, the
  same operations in the same order; the gradient is the same weighted mean of the octaves'
  gradients, each times its frequency (the chain rule through p * frequency + offset):
    grad fbm = sum(w_i frequency_i grad n_i(p frequency_i + o_i)) / max(sum w_i, 1)
  The weights do not depend on p, so a fractional octave count fades the last octave's gradient in
  with its value.
use: vec4 fbmd(vec3 p, float octaves, float lacunarity, float gain);
  vec4 noiseOctavesd(vec3 p, float octaves, float lacunarity, float gain, bool folded) (the loop fbmd
  and turbulenced share)
reference: fbm (Ebert et al. 2003, "Texturing & Modeling", ch. 2); gradientnoised for each octave
guards: fbm's.
tolerance: abs 0.25 (tol::kFbmdAbs) on value and gradient, on the checked domain (octaves <= 8,
  lacunarity <= 2, the finest octave within 256 cells): octave i's coordinate is off by at most
  (i + 1) 256 u cells, which moves its gradient by that times 3 axes times the noise's second
  derivative (at most kNoiseCurvature = 40 per cell, tests/noise/fbmd_test.cpp measures it) times
  the frequency (<= 128): 0.23 at the finest octave, and the weighted mean is at most the finest's.
  The value's own error is fbm's 1.3e-3, well inside.
*/
#ifndef FNC_FBMD
#define FNC_FBMD

#include "criminowl/math/constants.glsl"
#include "criminowl/noise/fbm.glsl"
#include "criminowl/noise/gradientnoised.glsl"

// The octave sum of fbmd and turbulenced, one loop: folded false sums n (fbm), true sums |n|
// (turbulence) with each octave's gradient times the sign of its n (0 where n is 0). The value's
// operations are fbm's or turbulence's, in their order.
vec4 noiseOctavesd(vec3 p, float octaves, float lacunarity, float gain, bool folded) {
  float n = clamp(octaves, 0.0, float(kNoiseMaxOctaves));
  float l = clamp(lacunarity, 1.0, kNoiseMaxLacunarity);
  float g = clamp(gain, 0.0, 1.0);
  float sum = 0.0;
  vec3 gradient = vec3(0.0);
  float weights = 0.0;
  float amplitude = 1.0;
  float frequency = 1.0;
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (float(i) >= n) break;
    float w = amplitude * min(n - float(i), 1.0);
    vec4 octave = gradientnoised(p * frequency + float(i) * kNoiseOctaveOffset);
    float side = !folded ? 1.0 : (octave.x > 0.0 ? 1.0 : (octave.x < 0.0 ? -1.0 : 0.0));
    sum += w * (folded ? abs(octave.x) : octave.x);
    gradient += (w * frequency * side) * octave.yzw;
    weights += w;
    amplitude *= g;
    frequency = min(frequency * l, kFltMax);
  }
  float norm = max(weights, 1.0);
  return vec4(sum / norm, gradient / norm);
}

vec4 fbmd(vec3 p, float octaves, float lacunarity, float gain) {
  return noiseOctavesd(p, octaves, lacunarity, gain, false);
}

#endif
