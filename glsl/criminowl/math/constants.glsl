/*
name: constants
description: float limits shared by the guards of the library, and pi with the multiples of it
  that more than one topic uses (same values in the C++ mirror). With CRIMINOWL_HALF defined (the
  library in float16_t), the limits are half's: that is what makes every guard built on them
  half-safe (the mirror: fltMax<T>(), fltMin<T>() and patternMaxCoord<T>(), half's for
  criminowl::half).
use: kFltMax, kFltMin, kPatternMaxCoord, kPi, kTwoPi, kInvPi
reference: IEEE 754 binary32; GLSL 4.50 section 4.7.1 (range and precision); pi, 2 pi and 1 / pi
  are the nearest floats in GLSL (3.14159274 is 0.5 ULP above pi); the double mirror uses their
  exact values, so cpu64 is the exact formula and the float's rounding is part of every measured
  error
tolerance: exact constants
*/
#ifndef FNC_CONSTANTS
#define FNC_CONSTANTS

#ifdef CRIMINOWL_HALF
// The library computed in float16_t (the vk-f16 backend rewrites float as float16_t): half's own
// limits, since float's are infinite (2^128) or 0 (2^-126) in half and would undo every guard.
// Largest finite half, 2^16 - 2^5.
const float kFltMax = 65504.0;
// Smallest normal half, 2^-14 (a GPU may flush half denormals too).
const float kFltMin = 0.00006103515625;
// 2^7: dot(p, p) of a clamped vec3 stays below 3 2^14 = 49152 < kFltMax. Past 128 half's spacing
// is 1/8 or coarser: no pattern finer than that can be resolved anyway.
const float kPatternMaxCoord = 128.0;
#else
// Largest finite float, 2^128 - 2^104.
const float kFltMax = 3.402823466e+38;
// Smallest normal float, 2^-126. Guards compare against it rather than 0 because a GPU may flush
// denormals to zero: "d >= kFltMin" is false for a denormal on the CPU and a flushed 0 on the GPU.
const float kFltMin = 1.175494351e-38;
// 2^60: pattern coordinates are clamped to +-2^60 before squaring, so dot(p, p) stays below
// 2^121 < kFltMax. Beyond about 2^24 pitches float cannot resolve a pattern anyway.
const float kPatternMaxCoord = 1152921504606846976.0;
#endif
// pi and its multiples, rounded to the nearest float (the BRDF and IBL terms).
const float kPi = 3.14159265358979323846;
const float kTwoPi = 6.28318530717958647693;
const float kInvPi = 0.318309886183790671538;

#endif
