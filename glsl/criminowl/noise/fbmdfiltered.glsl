/*
name: fbmdfiltered
description: fbmd and turbulenced limited to what a footprint can show: fbmfiltered's fade, with
  the analytic gradient. Octave i keeps weight v_i = 1 - smoothstep(1/2, 3/2, footprint f_i) on its
  value and on its gradient; a faded octave contributes its mean (0, or kTurbulenceMean for |n|)
  and no gradient, and at v_i = 0 it is not evaluated. The fade is taken as constant over the
  footprint (it is a function of the pixel, not of p), so the gradient is sum_i w_i v_i f_i grad n_i
  (times sign(n_i) when folded) over the norm.
  noiseFadedVariance gives what the fade removed from the gradient, for specular antialiasing
  (Toksvig 2005): the faded parts (1 - v_i) n_i(f_i p) are independent octaves whose gradients have
  E|grad n|^2 = kNoiseGradientSquareMean (the sum over the three axes), so
    Var(removed grad) = kNoiseGradientSquareMean sum_i (w_i (1 - v_i) f_i)^2 / norm^2
  (the same for turbulence: |grad |n|| = |grad n| away from n's zero surface). It reads only the
  octave weights, not the noise. At footprint 0 every v_i is 1: the result is fbmd's or
  turbulenced's bit for bit, and the variance 0.
  footprint is in p's units (fwidth of the noise's coordinate, or given), as for fbmfiltered.
use: vec4 fbmdfiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint);
  vec4 turbulencedfiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint);
  vec4 noiseOctavesdFiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint,
  bool folded) (their shared loop);
  float noiseFadedVariance(float octaves, float lacunarity, float gain, float footprint)
reference: Ebert et al. 2003, "Texturing & Modeling: A Procedural Approach", 3rd ed., ch. 2
  (band-limiting a spectral sum); Toksvig 2005, "Mipmapping Normal Maps", J. Graphics Tools 10(3)
  (the variance of the normals a filter averages away); fbmd, turbulenced and fbmfiltered
guards: fbmd's, turbulenced's and fbmfiltered's (footprint negative: its magnitude; NaN or 0:
  unfiltered; inf: every octave faded: the mean and a zero gradient). noiseFadedVariance: finite
  for any input (frequencies clamped at kFltMax, the square of a weight times one at most
  kFltMax), 0 at footprint 0 or NaN.
tolerance: value as fbmfiltered's (tol::kFbmAbs); gradient as fbmd's and turbulenced's
  (tol::kFbmdAbs on the same domain, each octave's error weighted by v_i <= 1);
  noiseFadedVariance the derived envelope: the fade's smoothstep cancels at its start (t = x - 1/2),
  so its relative error there is unbounded and its absolute one grows with f^2; the envelope
  follows each sample (the squares are summed without cancellation, 1 - v taken as the smoothstep
  itself).
  kNoiseGradientSquareMean = 1.3834, E|grad gradientnoise|^2 measured over 2^22 seeded points in
  [-1000, 1000]^3 (tests/noise/fbmdfiltered_test.cpp measures it again over other points).
*/
#ifndef FNC_FBMDFILTERED
#define FNC_FBMDFILTERED

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safesmoothstep.glsl"
#include "criminowl/noise/fbm.glsl"
#include "criminowl/noise/fbmfiltered.glsl"
#include "criminowl/noise/gradientnoised.glsl"

// E|grad gradientnoise|^2, the three axes summed.
const float kNoiseGradientSquareMean = 1.3834;

vec4 noiseOctavesdFiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint, bool folded) {
  float n = clamp(octaves, 0.0, float(kNoiseMaxOctaves));
  float l = clamp(lacunarity, 1.0, kNoiseMaxLacunarity);
  float g = clamp(gain, 0.0, 1.0);
  float mean = folded ? kTurbulenceMean : 0.0;
  float sum = 0.0;
  vec3 gradient = vec3(0.0);
  float weights = 0.0;
  float amplitude = 1.0;
  float frequency = 1.0;
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (float(i) >= n) break;
    float w = amplitude * min(n - float(i), 1.0);
    float v = noiseFade(footprint, frequency);
    if (v > 0.0) {
      vec4 octave = gradientnoised(p * frequency + float(i) * kNoiseOctaveOffset);
      float side = !folded ? 1.0 : (octave.x > 0.0 ? 1.0 : (octave.x < 0.0 ? -1.0 : 0.0));
      sum += w * (v * (folded ? abs(octave.x) : octave.x) + (1.0 - v) * mean);
      gradient += (w * frequency * side * v) * octave.yzw;
    } else {
      sum += w * mean;
    }
    weights += w;
    amplitude *= g;
    frequency = min(frequency * l, kFltMax);
  }
  float norm = max(weights, 1.0);
  return vec4(sum / norm, gradient / norm);
}

vec4 fbmdfiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint) {
  return noiseOctavesdFiltered(p, octaves, lacunarity, gain, footprint, false);
}

vec4 turbulencedfiltered(vec3 p, float octaves, float lacunarity, float gain, float footprint) {
  return noiseOctavesdFiltered(p, octaves, lacunarity, gain, footprint, true);
}

float noiseFadedVariance(float octaves, float lacunarity, float gain, float footprint) {
  float n = clamp(octaves, 0.0, float(kNoiseMaxOctaves));
  float l = clamp(lacunarity, 1.0, kNoiseMaxLacunarity);
  float g = clamp(gain, 0.0, 1.0);
  float removed = 0.0;
  float weights = 0.0;
  float amplitude = 1.0;
  float frequency = 1.0;
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (float(i) >= n) break;
    float w = amplitude * min(n - float(i), 1.0);
    float r = min(w * noiseFadeOut(footprint, frequency) * frequency, 1.8e19);  // r^2 < kFltMax
    removed = min(removed + r * r, kFltMax);
    weights += w;
    amplitude *= g;
    frequency = min(frequency * l, kFltMax);
  }
  float norm = max(weights, 1.0);
  return kNoiseGradientSquareMean * (removed / (norm * norm));
}

#endif
