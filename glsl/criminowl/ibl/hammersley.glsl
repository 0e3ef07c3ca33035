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
  - In float16_t (CRIMINOWL_HALF; the mirror on criminowl::half): float(bits) is infinite past 65504
    and 2^-32 is 0 in half, so radicalInverse keeps the top 11 bits of the reversal, exact in half,
    times 2^-11: at most 2047/2048, below 1, within 2^-11 of the float result. i / n shifts both
    right until n fits 11 bits (at most 2047, finite in half), so neither is infinite: i / n is
    then good to half's own resolution. The clamp is to 1 - 2^-11, half's largest value below 1.
tolerance: abs 6e-8 for radicalInverse (float(bits) rounds by half a float ULP below 1: 2^-25),
  abs 2e-7 for hammersley (i / n: int-to-float roundings and GLSL's 2.5 ULP division, below 1).
*/
#ifndef FNC_HAMMERSLEY
#define FNC_HAMMERSLEY

#ifdef CRIMINOWL_HALF
// The largest half below 1, 1 - 2^-11.
const float kHammersleyBelowOne = 0.99951171875;
#else
// The largest float below 1, 1 - 2^-24.
const float kHammersleyBelowOne = 0.99999994;
#endif

float radicalInverse(int i) {
  uint bits = bitfieldReverse(uint(i));
#ifdef CRIMINOWL_HALF
  return float(bits >> 21u) * 0.00048828125;
#else
  return min(float(bits) * 2.3283064365386963e-10, kHammersleyBelowOne);
#endif
}

vec2 hammersley(int i, int n) {
  int count = max(n, 1);
#ifdef CRIMINOWL_HALF
  int shift = max(findMSB(count) - 10, 0);
  float x = clamp(float(i >> shift) / float(count >> shift), 0.0, kHammersleyBelowOne);
#else
  float x = clamp(float(i) / float(count), 0.0, kHammersleyBelowOne);
#endif
  return vec2(x, radicalInverse(i));
}

#endif
