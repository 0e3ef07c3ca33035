// criminowl harness: precision at large coordinates, measured.
//
// For a function whose first argument is a position, samples are drawn with every position
// component of magnitude in [M, 2M) (random sign) for each decade M = 1, 10, ..., 1e7; the other
// arguments sit at the middle of their domain. Two errors are reported per decade:
//   - exact-input error: the backend on the float position against cpu64 on the same float
//     position. The GPU's (or float mirror's) own error: it should not grow with M.
//   - coordinate error: the backend on the float position against cpu64 on the unrounded double
//     position. What a user sees when a float holds the coordinate: it grows with ulp(M) and
//     reaches the function's whole range once ulp(M) is as large as the feature size.
// A decade is "usable" while the mean coordinate error stays below 1% of the documented range.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/core/engine.hpp"

namespace criminowl::harness {

struct MagnitudeRow {
  double magnitude = 0;
  size_t samples = 0;
  double exact_max_abs = 0;       // backend(float p) vs cpu64(float p)
  double coordinate_max_abs = 0;  // backend(float p) vs cpu64(double p)
  double coordinate_mean_abs = 0;
  size_t non_finite = 0;
  bool usable = false;
};

struct MagnitudeOptions {
  std::vector<double> magnitudes = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7};
  size_t samples = 20000;  // per decade
  uint64_t seed = 1;
  // A decade is usable while the mean coordinate error is below this fraction of the range.
  double usable_fraction = 0.01;
};

std::vector<MagnitudeRow> precision_vs_magnitude(const FunctionSpec& spec, Backend backend, GpuRunner* gpu,
                                                 const MagnitudeOptions& options = {});

std::string format_magnitude_table(const FunctionSpec& spec, Backend backend, const std::vector<MagnitudeRow>& rows);

// What `check` prints after its table: the magnitude table of each function that asks for a sweep
// (FunctionSpec::sweep_magnitude), on the first of gl, gl-frag and vk among `backends`, each
// preceded by an empty line. Empty when no function asks, or no GPU backend is among them.
std::string format_magnitude_sweeps(const std::vector<const FunctionSpec*>& functions,
                                    const std::vector<Backend>& backends, GpuRunner* gpu, uint64_t seed);

}  // namespace criminowl::harness
