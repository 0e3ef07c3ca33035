// criminowl harness: the named tolerances of the noise functions (glsl/criminowl/noise/), each with
// its reason, and the two facts of the noise that their derivations (and the tests) use. The full
// derivations are in the doc blocks of the functions. u = 2^-24, float's unit roundoff.
#pragma once

namespace criminowl::harness::tol {

// The largest |dn/dx_k| of gradientnoise, per axis: maximising each corner's term of the derivative
// over its gradient gives 3.75 (at the cell centre) before the scale 0.964. So |n(p + h) - n(p)| <=
// kNoiseSlope * |h|_1, across cells and the period's wrap too (the fade is flat at the faces).
constexpr double kNoiseSlope = 3.615;
// The largest |n| the 12 gradients allow, 1.03635 (at f = (0.4815, 0.5, 0.6447)), times 0.964.
constexpr double kNoiseBound = 0.99905;
// The largest second partial of gradientnoise, per cell^2 (tests/noise/gradientnoised_test.cpp
// measures it within a factor of 4): |dn/dx_j(p + h) - dn/dx_j(p)| <= kNoiseCurvature * |h|_1.
constexpr double kNoiseCurvature = 40;

// Each float fade is off by at most 1.15e-6 (exhaustive over [0, 1)) and moves the result by at most
// |b - a| <= 4 times that: 1.4e-5 for three; d, g.d, the lerps and the scale: 34 u = 2e-6 more.
constexpr double kGradientnoiseAbs = 2e-5;
// Octave coordinates p * frequency + offset off by (i + 1) u |p| frequency + u |offset| per axis;
// with the finest octave within 256 cells their weighted mean over the axes is at most 5818 u =
// 3.47e-4 of a cell (Chebyshev: weights fall, errors grow), times kNoiseSlope: 1.25e-3, plus the
// noise's own kGradientnoiseAbs and the mean's roundings.
constexpr double kFbmAbs = 1.3e-3;
// fbm's bound: |.| is 1-Lipschitz.
constexpr double kTurbulenceAbs = 1.3e-3;
// gradientnoised: the value's kGradientnoiseAbs; each gradient component through three lerps whose
// fades are off by 1.15e-6 on differences <= 2 (7e-6), and one fade derivative (<= 1.875, 8 ULP
// off) times a corner difference <= 4 (3.6e-6): 1.1e-5, doubled for the GPU's contraction.
constexpr double kGradientnoisedAbs = 4e-5;
// fbmd's gradient on its checked domain (octaves <= 8, lacunarity <= 2: frequencies <= 128; the
// finest octave within 256 cells): octave i's coordinate is off by (i + 1) u 256 cells per axis at
// most (u = 2^-24), which moves its gradient by 3 axes times the noise's curvature (<= 40 per cell,
// tests/noise/fbmd_test.cpp bounds it) times the frequency: 3 * 40 * 8 * 256 u * 128 = 0.23 at the
// finest octave, and the weighted mean of the octaves is at most the finest's. The value is fbm's.
constexpr double kFbmdAbs = 0.25;
// noiseFadedVariance where a stage flushes denormals to 0 (GLSL 4.60 section 4.7.1 allows it): each
// of at most 16 squares below FLT_MIN may be lost, times E|grad n|^2 = 1.3834: 16 * 1.3834 * FLT_MIN.
constexpr double kFlushedSquaresAbs = 16 * 1.3834 * 1.1754943508222875e-38;
// turbulenced on fbmd's checked domain: the value is turbulence's (kTurbulenceAbs); the gradient is
// fbmd's sum with each octave's term times sign(n_i) = +-1 (or 0), so fbmd's bound holds term by
// term wherever the float sign is the double's. Where it may not be (|n_i| within the float error
// of 0) the jump 2 w_i f_i |grad n_i| / norm is added sample by sample: the widening of
// harness/library/widening_noise.hpp.
constexpr double kTurbulencedGradientAbs = kFbmdAbs;
// fbm at lacunarity 2 (exact scaling), |p| <= 8: one rounding per octave coordinate, weighted by
// 2^-i: 588 u = 3.5e-5 of a cell, times kNoiseSlope, plus kGradientnoiseAbs: 1.48e-4; times the
// ramp's slope 1.5 / fuzz <= 15 (fuzz >= 0.1), plus safesmoothstep's 1.5e-6.
constexpr double kSlicednoiseAbs = 2.3e-3;
// slicednoise's bound with p.y * yScale up to 32 (|p| <= 8, yScale <= 4): 1260 u = 7.5e-5 of a cell,
// times kNoiseSlope plus kGradientnoiseAbs: 2.93e-4, times the slope 15, plus 1.5e-6.
constexpr double kStrandsAbs = 4.5e-3;

}  // namespace criminowl::harness::tol
