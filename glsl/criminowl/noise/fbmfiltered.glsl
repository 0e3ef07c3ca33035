/*
name: fbmfiltered
description: fbm and turbulence limited to what a footprint can show: octave i, of frequency f_i
  (cells of 1 / f_i), keeps its full weight while its cell spans at least two footprints and fades
  out, smoothly, as the footprint grows to 1.5 of its cells:
    v_i = 1 - smoothstep(kNoiseFadeStart, kNoiseFadeEnd, footprint f_i)   (1/2 and 3/2)
  A box of width w keeps much of an octave whose cell is 2w (the box's response at the noise's
  main frequency is far from 0 there), so the fade starts late; of seven fades measured against
  the box mean of fbm over a cube of side w (w = 1/64 to 1/4, gain 0.5 and 0.8), this one came
  closest: 0.26 to 0.67 of a point sample's RMS error (tests/noise/fbmfiltered_test.cpp).
    sum = sum_i w_i (v_i n_i + (1 - v_i) mean) / max(sum_i w_i, 1)
  A faded octave is replaced by its mean over many cells, not dropped: 0 for fbm, E|n| =
  kTurbulenceMean for turbulence, and the divisor keeps every weight, so the coarse octaves' contrast
  does not rise as the fine ones go (no pop, no brightening with distance). An octave at v = 0 is
  not evaluated: a distant owl pays only for the octaves its pixels can show. At footprint 0 every
  v_i is 1 and the result is fbm's or turbulence's bit for bit.
  footprint is in p's units: fwidth(p) of the noise's coordinate (its largest component), or given.
use: float fbmfiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint);
  float turbulencefiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint);
  float noiseOctavesFiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint,
  bool folded) (their shared loop); float noiseFade(float footprint, float frequency) (octave i's
  weight v_i at frequency f_i); float noiseFadeOut(float footprint, float frequency) (1 - v_i, exact
  where v_i is near 1)
reference: Ebert et al. 2003, "Texturing & Modeling: A Procedural Approach", 3rd ed., ch. 2
  (clamping: band-limiting a spectral sum by omitting the frequencies above the sampling rate,
  with a smooth fade); Perlin 1985 (turbulence); fbm and turbulence for the sums
guards: fbm's and turbulence's. footprint negative: its magnitude; NaN or 0: unfiltered; inf: every
  octave faded, the mean.
tolerance: fbm's and turbulence's 1.3e-3 (tol::kFbmAbs): each octave's error is weighted by v_i <= 1,
  and v_i's own (the smoothstep's 1.5e-6, on |n - mean| <= 2) adds 3e-6.
  kTurbulenceMean = 0.2123, E|gradientnoise| measured over 2^22 seeded points in [-1000, 1000]^3
  (tests/noise/fbmfiltered_test.cpp measures it again over other points).
*/
#ifndef FNC_FBMFILTERED
#define FNC_FBMFILTERED

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safesmoothstep.glsl"
#include "criminowl/noise/fbm.glsl"
#include "criminowl/noise/gradientnoise.glsl"

// The footprint in cells of an octave: the octave whole up to 1/2, gone from 3/2.
const float kNoiseFadeStart = 0.5;
const float kNoiseFadeEnd = 1.5;
// E|gradientnoise|, the value a faded turbulence octave is replaced by.
const float kTurbulenceMean = 0.2123;

// How much of octave i the footprint fades out, 1 - v_i: 0 at footprint 0 (or NaN), rising from 1/2
// to 3/2 cells; and its weight v_i.
float noiseFadeOut(float footprint, float frequency) {
  float fp = abs(footprint);
  return fp > 0.0 ? safesmoothstep(kNoiseFadeStart, kNoiseFadeEnd, min(fp * frequency, kFltMax)) : 0.0;
}

float noiseFade(float footprint, float frequency) {
  return abs(footprint) > 0.0 ? 1.0 - noiseFadeOut(footprint, frequency) : 1.0;
}

float noiseOctavesFiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint, bool folded) {
  float n = clamp(octaves, 0.0, float(kNoiseMaxOctaves));
  float l = clamp(lacunarity, 1.0, kNoiseMaxLacunarity);
  float g = clamp(gain, 0.0, 1.0);
  float mean = folded ? kTurbulenceMean : 0.0;
  float sum = 0.0;
  float weights = 0.0;
  float amplitude = 1.0;
  float frequency = 1.0;
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (float(i) >= n) break;
    float w = amplitude * min(n - float(i), 1.0);
    float v = noiseFade(footprint, frequency);
    if (v > 0.0) {
      float octave = gradientnoise(p * frequency + float(i) * kNoiseOctaveOffset);
      sum += w * (v * (folded ? abs(octave) : octave) + (1.0 - v) * mean);
    } else {
      sum += w * mean;
    }
    weights += w;
    amplitude *= g;
    frequency = min(frequency * l, kFltMax);
  }
  return sum / max(weights, 1.0);
}

float fbmfiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint) {
  return noiseOctavesFiltered(p, octaves, lacunarity, gain, footprint, false);
}

float turbulencefiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint) {
  return noiseOctavesFiltered(p, octaves, lacunarity, gain, footprint, true);
}

#endif
