/*
name: constants
description: float limits shared by the guards of the library, and pi with the multiples of it
  that more than one topic uses (same values in the GLSL mirror).
use: kFltMax, kFltMin, kPatternMaxCoord (float constants; the double mirror converts them, so
     both precisions take the same branches for the same float inputs); kPi, kTwoPi, kInvPi
     (doubles: T(kPi) is the nearest float to pi for float, pi itself for double)
reference: IEEE 754 binary32; GLSL 4.50 section 4.7.1 (range and precision); pi, 2 pi and 1 / pi
  are the nearest floats in GLSL (3.14159274 is 0.5 ULP above pi); the double mirror uses their
  exact values, so cpu64 is the exact formula and the float's rounding is part of every measured
  error
tolerance: exact constants
*/
#pragma once

namespace criminowl {

// Largest finite float, 2^128 - 2^104.
constexpr float kFltMax = 3.402823466e+38f;
// Smallest normal float, 2^-126. Guards compare against it rather than 0 because a GPU may flush
// denormals to zero: "d >= kFltMin" is false for a denormal on the CPU and a flushed 0 on the GPU.
constexpr float kFltMin = 1.175494351e-38f;
// 2^60: pattern coordinates are clamped to +-2^60 before squaring, so dot(p, p) stays below
// 2^121 < kFltMax. Beyond about 2^24 pitches float cannot resolve a pattern anyway.
constexpr float kPatternMaxCoord = 1152921504606846976.0f;
// pi and its multiples (the BRDF and IBL terms): doubles, see above.
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647693;
constexpr double kInvPi = 0.318309886183790671538;

}  // namespace criminowl
