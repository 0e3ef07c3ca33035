// criminowl harness: the named tolerances of the library functions, each with its reason. The
// derivations are in the doc blocks of the functions (glsl/criminowl/..., include/criminowl/...);
// GLSL 4.50 section 4.7.1 gives the GPU's allowances: + - * correctly rounded, / 2.5 ULP,
// exp2 and log2 3 ULP (log2 absolute 2^-21 in [0.5, 2]), inversesqrt 2 ULP, sqrt from it, pow
// from exp2(y * log2(x)).
#pragma once

namespace criminowl::harness::tol {

// A ratio of two differences of exact floats has a relative error of at most 3.5 ULP whatever
// the ramp width; the ramp's slope is at most 1.5; plus about 4 ULP for 3t^2 - 2t^3.
constexpr double kSafeSmoothstepAbs = 1.5e-6;
// dot (3 roundings) then sqrt (inherited from 1/inversesqrt: 2 ULP + 0.5): at most 4 ULP.
constexpr double kSafeLengthUlp = 4;
// safenormalize, per component: the division by the largest component 5u, the normalisation 10.5u.
constexpr double kSafenormalizeUlp = 16;
// The same bound in absolute terms, for the functions built on safenormalize's unit vectors: 16 ULP
// of a component of at most 1 is at most 16 * 2^-24 = 9.5e-7.
constexpr double kSafenormalizeAbs = 1e-6;
// Two safesmoothstep errors and an exact subtraction.
constexpr double kSmoothpulseAbs = 3e-6;
// Wrapped x off by 0.5 ULP of |x| <= 8, ramp slope <= 96 (ramps >= period/16, period >= 0.25),
// doubled for the division in floor's argument and the smoothstep error.
constexpr double kSmoothpulsetrainAbs = 1e-4;
// Distance to the pulse centre off by 1 ULP of |x - c| <= 5, slope <= 96 (fuzz >= period/16).
constexpr double kSpteAbs = 1e-4;
// r off by 2.5 ULP of r <= 5.7, the wrap by 0.5 ULP more, slope <= 30 (fuzz >= 0.05).
constexpr double kConcentricAbs = 1e-4;
// pow = exp2(y log2 x): r^(1/e) <= 8 and the period carry about 1.6e-6 relative error each, so the
// wrapped distance is off by about 2.6e-5, times the slope 1.5 / fuzz <= 30.
constexpr double kEyeAbs = 1e-3;

// The filtered patterns (box filter over a footprint). A window inside a ramp: safesmoothstep's
// error plus the correction's few ULP; across an edge: the filtered slope (at most that of the
// ramp) times the offsets' 0.5 ULP, and about 8 ULP of the result for the pieces and the division.
constexpr double kFilteredSmoothstepAbs = 3e-6;
// Two filtered steps and an exact subtraction.
constexpr double kFilteredSmoothpulseAbs = 6e-6;
// The trains, the rings and the eye: the filtered slope is at most the unfiltered one, so the
// unfiltered derivations hold (the wrapped x, d, r, the powers off as before); the pieces, the
// mean and the remainder's weight add filteredsmoothstep's 3e-6 at most, inside their margins.
constexpr double kFilteredSmoothpulsetrainAbs = kSmoothpulsetrainAbs;
constexpr double kFilteredSpteAbs = kSpteAbs;
constexpr double kFilteredConcentricAbs = kConcentricAbs;
constexpr double kFilteredEyeAbs = kEyeAbs;

}  // namespace criminowl::harness::tol
