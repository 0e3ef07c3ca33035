// criminowl harness: where turbulence's gradient may jump in float (Tolerance::widened), for
// turbulenced and for the wood's brush, which calls it. turbulenced's octave i adds
// w_i f_i sign(n_i) grad n_i / norm to the gradient (glsl/criminowl/noise/fbmd.glsl). Where n_i lies
// within the float evaluation's error of 0, the float's sign may be the other one or 0, and the
// gradient is off by up to the jump 2 w_i f_i |grad n_i| / norm, which no bound on rounding covers.
// With the float path's sign s_f and the double's s_d, the float term minus the double's is
//   [float term - w f s_f grad n / norm] + (s_f - s_d) w f grad n / norm,
// the bracket the plain bound's (the same octave with a fixed sign, as fbmd's) and the rest at most
// the jump, computed here in double. Everything runs on the double mirror: this is the reference's
// own arithmetic, with a bound on what float does to each octave's noise.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "harness/library/tolerances_noise.hpp"

namespace criminowl::harness::widening {

// One GLSL operation's rounding, relative to its result: an ULP either way, 2^-23 (GLSL 4.60
// section 4.7.1 leaves the rounding direction undefined, so twice round to nearest's 2^-24). The
// decision bands below take it: a wider band only widens a few more samples, where a narrower one
// than the GPU's error would not be sound.
constexpr double kRound = 0x1p-23;
// gradientnoise's own error in a band: gradientnoised's (the value's kGradientnoiseAbs, doubled for
// the GPU's contraction and rounding direction).
constexpr double kNoiseOwnError = tol::kGradientnoisedAbs;

// What the float evaluation of one octave's noise may be off by, at double coordinate x = q f + i o
// with f the octave's frequency in double: q's components off by q_error before the octave, the
// frequency after i float products off by (1 + kRound)^i - 1 relative, the product q f and the sum
// with the (exact) offset rounded once each (an FMA rounds fewer times); the noise moves by at most
// kNoiseSlope per axis per cell (|n(a) - n(b)| <= kNoiseSlope |a - b|_1), plus its own error.
inline double octave_noise_error(glm::dvec3 q, glm::dvec3 q_error, glm::dvec3 x, double frequency, int i) {
  const double drift = std::pow(1 + kRound, i) - 1;  // the float frequency's relative error
  const double f_hi = frequency * (1 + drift);
  double cells = 0;
  for (int k = 0; k < 3; ++k) {
    const double product =
        q_error[k] * f_hi + std::fabs(q[k]) * frequency * drift + kRound * (std::fabs(q[k]) + q_error[k]) * f_hi;
    cells += product + kRound * (std::fabs(x[k]) + product);
  }
  return (tol::kNoiseSlope * cells + kNoiseOwnError) * (1 + 0x1p-20);  // 2^-20: this double arithmetic's own
}

// The widening of turbulenced(q, octaves, lacunarity, gain)'s gradient (noiseOctavesd folded, its
// loop in double): per component, the jumps of the octaves whose noise may take the other sign.
struct OctaveSigns {
  glm::dvec3 extra{0.0};  // in the gradient's units (per unit of q)
  int near = 0;           // octaves within their band of 0
};

inline OctaveSigns turbulence_signs(glm::dvec3 q, glm::dvec3 q_error, double octaves, double lacunarity, double gain) {
  const double n = std::clamp(octaves, 0.0, double(kNoiseMaxOctaves));
  const double l = std::clamp(lacunarity, 1.0, double(kNoiseMaxLacunarity));
  const double g = std::clamp(gain, 0.0, 1.0);
  const glm::dvec3 offset = noiseOctaveOffset<double>();
  OctaveSigns out;
  double weights = 0, amplitude = 1, frequency = 1;
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (double(i) >= n) break;
    const double w = amplitude * std::min(n - double(i), 1.0);
    const glm::dvec3 x = q * frequency + double(i) * offset;
    const glm::dvec4 octave = gradientnoised(x);
    if (std::fabs(octave.x) <= octave_noise_error(q, q_error, x, frequency, i)) {
      out.extra += 2 * w * frequency * glm::abs(glm::dvec3(octave.y, octave.z, octave.w));
      ++out.near;
    }
    weights += w;
    amplitude *= g;
    frequency = std::min(frequency * l, double(std::numeric_limits<float>::max()));
  }
  out.extra /= std::max(weights, 1.0);
  return out;
}

// turbulenced's registered widening: its inputs are exact floats (q_error 0); the value's kinks
// add nothing (|.| is 1-Lipschitz, so the value keeps the plain bound).
inline void turbulenced_widening(const double* in, double* extra) {
  const OctaveSigns s = turbulence_signs(glm::dvec3(in[0], in[1], in[2]), glm::dvec3(0.0), in[3], in[4], in[5]);
  extra[0] = 0;
  for (int k = 0; k < 3; ++k) extra[k + 1] = s.extra[k];
}

}  // namespace criminowl::harness::widening
