/*
name: hammersley
description: the Hammersley point set: point i of n is (i / n, radicalInverse(i)), where
  radicalInverse is the base-2 Van der Corput sequence: the bits of i mirrored about the binary
  point (i = 0b1011 -> 0.1101b). The first n points of any n stratify [0, 1)^2 in both coordinates
  (for n a power of two, every interval [k/n, (k+1)/n) holds exactly one y).
use: float radicalInverse(int i); vec2 hammersley(int i, int n)
reference: Hammersley & Handscomb 1964, "Monte Carlo Methods", section 3.4; Van der Corput 1935;
  Pharr, Jakob & Humphreys 2016, "Physically Based Rendering" 3rd ed., section 7.4.1 (radical
  inverse by bit reversal: reverse the 32 bits, multiply by 2^-32)
guards:
  - i negative: the bits of uint(i) (two's complement) are reversed, a valid point in [0, 1).
  - float(bits) rounds up to 2^32 for bits above 2^32 - 128, which would give 1.0, outside [0, 1):
    the result is clamped to 0.99999994, the largest float below 1.
  - n <= 0 (division by zero): n is taken as 1; i outside [0, n): i / n is clamped to [0, 0.99999994].
tolerance: abs 6e-8 for radicalInverse (float(bits) rounds by half a float ULP below 1: 2^-25),
  abs 2e-7 for hammersley (i / n: int-to-float roundings and GLSL's 2.5 ULP division, below 1).
*/
#ifndef FNC_HAMMERSLEY
#define FNC_HAMMERSLEY

// The largest float below 1, 1 - 2^-24.
const float kHammersleyBelowOne = 0.99999994;

float radicalInverse(int i) {
  uint bits = bitfieldReverse(uint(i));
  return min(float(bits) * 2.3283064365386963e-10, kHammersleyBelowOne);
}

vec2 hammersley(int i, int n) {
  int count = max(n, 1);
  float x = clamp(float(i) / float(count), 0.0, kHammersleyBelowOne);
  return vec2(x, radicalInverse(i));
}

#endif
