#include "harness/core/precision.hpp"
#include "harness/core/float_round.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <sstream>

namespace criminowl::harness {

std::vector<MagnitudeRow> precision_vs_magnitude(const FunctionSpec& spec, Backend backend, GpuRunner* gpu,
                                                 const MagnitudeOptions& options) {
  if (!spec.sweep_magnitude) throw std::invalid_argument(spec.name + " has no position argument to sweep");
  const int n = spec.input_components();
  const int position = spec.args[0].type.components;
  std::vector<double> middle(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    middle[size_t(k)] = 0.5 * (spec.input_domain.ranges[size_t(k)].lo + spec.input_domain.ranges[size_t(k)].hi);
  const double range = spec.documented_range ? spec.documented_range->hi - spec.documented_range->lo : 1.0;

  std::vector<MagnitudeRow> rows;
  std::mt19937_64 rng(options.seed);
  auto unit = [&rng] { return double(rng() >> 11) * 0x1p-53; };
  for (double magnitude : options.magnitudes) {
    InputSet exact, unrounded;
    exact.components = unrounded.components = n;
    std::vector<double> v = middle;
    for (size_t i = 0; i < options.samples; ++i) {
      for (int k = 0; k < position; ++k) {
        const double sign = (rng() & 1) ? -1.0 : 1.0;
        v[size_t(k)] = sign * magnitude * (1.0 + unit());
      }
      unrounded.add(v.data(), SampleKind::User);
      std::vector<double> rounded = v;
      for (int k = 0; k < n; ++k) rounded[size_t(k)] = double(criminowl::harness::round_to_float(rounded[size_t(k)]));
      exact.add(rounded.data(), SampleKind::User);
    }
    const auto out = evaluate(spec, backend, exact, gpu);
    const auto ref_exact = evaluate(spec, Backend::Cpu64, exact, nullptr);
    const auto ref_true = evaluate(spec, Backend::Cpu64, unrounded, nullptr);
    MagnitudeRow row;
    row.magnitude = magnitude;
    row.samples = options.samples;
    double sum = 0;
    size_t count = 0;
    for (size_t i = 0; i < out.size(); ++i) {
      if (!std::isfinite(out[i])) {
        ++row.non_finite;
        continue;
      }
      row.exact_max_abs = std::max(row.exact_max_abs, std::fabs(out[i] - ref_exact[i]));
      const double e = std::fabs(out[i] - ref_true[i]);
      row.coordinate_max_abs = std::max(row.coordinate_max_abs, e);
      sum += e;
      ++count;
    }
    row.coordinate_mean_abs = count ? sum / double(count) : INFINITY;
    row.usable = row.non_finite == 0 && row.coordinate_mean_abs < options.usable_fraction * range;
    rows.push_back(row);
  }
  return rows;
}

std::string format_magnitude_table(const FunctionSpec& spec, Backend backend, const std::vector<MagnitudeRow>& rows) {
  std::ostringstream out;
  char line[200];
  out << spec.name << " on " << backend_name(backend) << ": error as |" << spec.args[0].name
      << "| grows (each component in +-[M, 2M))\n";
  std::snprintf(line, sizeof line, "  %-8s %8s %16s %18s %18s %8s %7s\n", "M", "samples", "exact-input max",
                "coordinate max", "coordinate mean", "nan/inf", "usable");
  out << line;
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "  %-8.0e %8zu %16.3g %18.3g %18.3g %8zu %7s\n", r.magnitude, r.samples,
                  r.exact_max_abs, r.coordinate_max_abs, r.coordinate_mean_abs, r.non_finite, r.usable ? "yes" : "no");
    out << line;
  }
  return out.str();
}

std::string format_magnitude_sweeps(const std::vector<const FunctionSpec*>& functions,
                                    const std::vector<Backend>& backends, GpuRunner* gpu, uint64_t seed) {
  // The first GPU backend asked, in the order gl, gl-frag, vk; none: no sweep.
  std::optional<Backend> chosen;
  for (const Backend b : {Backend::Gl, Backend::GlFrag, Backend::Vk})
    if (!chosen && std::find(backends.begin(), backends.end(), b) != backends.end()) chosen = b;
  if (!chosen) return {};
  const Backend backend = *chosen;
  std::string out;
  for (const auto* spec : functions) {
    if (!spec->sweep_magnitude) continue;
    MagnitudeOptions sweep;
    sweep.seed = seed;
    out += "\n" + format_magnitude_table(*spec, backend, precision_vs_magnitude(*spec, backend, gpu, sweep));
  }
  return out;
}

}  // namespace criminowl::harness
