/*
name: turbulence
description: turbulence, the fractal sum of |noise| with fbm's octaves and weights:
  octaves of gradientnoise, each lacunarity times the frequency and gain times the amplitude of
  the one before, normalised as the amplitude-weighted MEAN sum(w_i |n_i|) / sum(w_i): the range
  stays [0, 1] (at most 0.99905) for every octave count, lacunarity and gain, so a cap or a colour
  ramp set on it does not move when the octaves change.
  w_i = gain^i clamp(octaves - i, 0, 1): a fractional octave count fades the last octave in, so
  the result is continuous in octaves (no popping when a level of detail animates it):
  d/dw_k (S / W) = (n_k - S / W) / W with |n_k - S / W| <= 1 and W >= 1, and dw_k/doctaves =
  gain^k <= 1, so |d/doctaves| <= 1.
  The divisor is max(sum w_i, 1): for octaves >= 1 that is sum w_i (w_0 = 1); below one octave it
  fades the first octave in from 0, so octaves 0 gives 0, the result is continuous at 0 as well,
  and no division by a vanishing weight sum can occur.
  Octave i samples gradientnoise(p * lacunarity^i + i * kNoiseOctaveOffset); the offset (19.125,
  47.3125, 83.6875) (dyadic: exact floats, the same value in both mirrors) moves each octave to
  other cells and off the others' lattice points, so octaves decorrelate even at lacunarity 1 and
  do not all vanish at the integer points.
use: float turbulence(vec3 p, float octaves, float lacunarity, float gain)
reference: Perlin 1985, "An Image Synthesizer", SIGGRAPH '85 (turbulence: the sum of |noise|
  over octaves); Ebert et al. 2003, "Texturing & Modeling: A Procedural Approach", 3rd ed., ch. 2
guards:
  - octaves clamped to [0, kNoiseMaxOctaves = 12]: the loop runs at most 12 times and breaks at
    i >= octaves (a runtime count).
  - lacunarity clamped to [1, kNoiseMaxLacunarity = 16], gain to [0, 1]: the weights never grow
    with i (the tolerance's bound relies on it) and the frequency stays below 16^11 = 1.8e13.
  - p * frequency may overflow to +-inf for huge p: gradientnoise clamps it to +-2^100 first
    thing (inf plus a finite offset stays inf; no inf - inf, and no 0 * inf since frequency >= 1).
  - the frequency is kept at most kFltMax, as in fbm: the half guard (a no-op in float).
tolerance: abs 1.3e-3 (tol::kTurbulenceAbs) on the checked domain (|p| <= 64, octaves [0, 12],
  lacunarity [1, 4], gain [0, 1], with the finest octave's coordinates |p| lacunarity^(ceil(octaves) - 1) <=
  256 cells): float rounds octave i's coordinate p * frequency + offset (frequency after i - 1
  rounded products, then the product and the sum) by at most (i + 1) u |p| frequency + u |offset|
  per axis (u = 2^-24), 768 (i + 1) u + 150.125 i u over the three axes. The weights never grow
  and these bounds do, so their weighted mean is at most the plain mean over 12 octaves
  (Chebyshev's sum inequality): 5818 u = 3.47e-4 of a cell, times the noise's slope 3.615 per
  axis: 1.25e-3; plus gradientnoise's own 2e-5 and the mean's few roundings. |.| is 1-Lipschitz,
  so fbm's bound holds as it is. Beyond 256 cells the error grows with the coordinate: float's
  spacing there is the limit, not the formula.
*/
#ifndef FNC_TURBULENCE
#define FNC_TURBULENCE

#include "criminowl/noise/fbm.glsl"
#include "criminowl/noise/gradientnoise.glsl"

float turbulence(vec3 p, float octaves, float lacunarity, float gain) {
  float n = clamp(octaves, 0.0, float(kNoiseMaxOctaves));
  float l = clamp(lacunarity, 1.0, kNoiseMaxLacunarity);
  float g = clamp(gain, 0.0, 1.0);
  float sum = 0.0;
  float weights = 0.0;
  float amplitude = 1.0;
  float frequency = 1.0;
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (float(i) >= n) break;
    float w = amplitude * min(n - float(i), 1.0);
    sum += w * abs(gradientnoise(p * frequency + float(i) * kNoiseOctaveOffset));
    weights += w;
    amplitude *= g;
    frequency = min(frequency * l, kFltMax);
  }
  return sum / max(weights, 1.0);
}

#endif
