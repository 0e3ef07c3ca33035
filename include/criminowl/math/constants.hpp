// constants (C++ twin): float limits and pi, shared by every topic.
// GLSL and doc block: glsl/criminowl/math/constants.glsl
// use: kFltMax, kFltMin, kPatternMaxCoord, kPi, kTwoPi, kInvPi
//
// kFltMax, kFltMin and kPatternMaxCoord are floats: the double mirror converts them, so both
// precisions take the same branches for the same float inputs. kPi, kTwoPi and kInvPi are
// doubles: T(kPi) is the nearest float to pi for float (as in GLSL) and pi itself for double, so
// cpu64 is the exact formula and the float rounding is part of every measured error.
//
// The guards read the limits through fltMax<T>(), fltMin<T>() and patternMaxCoord<T>(): float's
// for float and double (so both take the same branches), half's own for criminowl::half, as the
// GLSL's CRIMINOWL_HALF branch defines them (float's are infinite or 0 in half).
#pragma once

#include <type_traits>

#include "criminowl/scalar.hpp"

namespace criminowl {

// Largest finite float, 2^128 - 2^104.
constexpr float kFltMax = 3.402823466e+38f;
// Smallest normal float, 2^-126. Guards compare against it rather than 0 because a GPU may flush
// denormals to zero: "d >= kFltMin" is false for a denormal on the CPU and a flushed 0 on the GPU.
constexpr float kFltMin = 1.175494351e-38f;
// 2^60: pattern coordinates are clamped to +-2^60 before squaring, so dot(p, p) stays below
// 2^121 < kFltMax. Beyond about 2^24 pitches float cannot resolve a pattern anyway.
constexpr float kPatternMaxCoord = 1152921504606846976.0f;
// Half's: largest finite 2^16 - 2^5, smallest normal 2^-14, and 2^7 for the pattern coordinates
// (dot(p, p) of a clamped vec3 stays below 3 2^14 < 65504).
constexpr float kFltMaxHalf = 65504.0f;
constexpr float kFltMinHalf = 0.00006103515625f;
constexpr float kPatternMaxCoordHalf = 128.0f;

template <class T>
inline constexpr bool kIsHalf = std::is_same_v<T, half>;

// The guards' limits in T: float's for float and double, half's for half.
template <class T>
T fltMax() {
  return T(kIsHalf<T> ? kFltMaxHalf : kFltMax);
}
template <class T>
T fltMin() {
  return T(kIsHalf<T> ? kFltMinHalf : kFltMin);
}
template <class T>
T patternMaxCoord() {
  return T(kIsHalf<T> ? kPatternMaxCoordHalf : kPatternMaxCoord);
}

// pi and its multiples (the BRDF and IBL terms): doubles, see the header.
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647693;
constexpr double kInvPi = 0.318309886183790671538;

}  // namespace criminowl
