#include "harness/core/engine.hpp"

#include "criminowl/half.hpp"
#include "criminowl/math/constants.hpp"
#include "harness/core/float_round.hpp"
#include "harness/core/vk_context.hpp"
#include "harness/io/csv.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <exception>
#include <random>
#include <sstream>
#include <atomic>
#include <thread>

namespace criminowl::harness {

namespace {
std::string number(double v, int precision = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}
}  // namespace

const std::vector<Backend>& all_backends() {
  static const std::vector<Backend> backends = {Backend::Cpu64, Backend::Cpu32, Backend::Gl,   Backend::GlFrag,
                                                Backend::Vk,    Backend::Cpu16, Backend::VkF16};
  return backends;
}

std::vector<Backend> default_backends(std::string* note) {
  std::vector<Backend> backends = {Backend::Cpu64, Backend::Cpu32, Backend::Gl, Backend::GlFrag};
  const std::string why = vulkan_unavailable_reason();
  if (why.empty()) backends.push_back(Backend::Vk);
  if (note) *note = why.empty() ? std::string() : "vk is left out: " + why;
  return backends;
}

std::string backend_name(Backend b) {
  switch (b) {
    case Backend::Cpu64: return "cpu64";
    case Backend::Cpu32: return "cpu32";
    case Backend::Gl: return "gl";
    case Backend::GlFrag: return "gl-frag";
    case Backend::Vk: return "vk";
    case Backend::Cpu16: return "cpu16";
    case Backend::VkF16: return "vk-f16";
  }
  return "?";
}

std::optional<Backend> parse_backend(const std::string& name) {
  for (Backend b : all_backends())
    if (backend_name(b) == name) return b;
  return std::nullopt;
}

bool backend_needs_gl(Backend b) { return b == Backend::Gl || b == Backend::GlFrag; }
bool backend_needs_vulkan(Backend b) { return b == Backend::Vk || b == Backend::VkF16; }
bool backend_is_gpu(Backend b) { return backend_needs_gl(b) || backend_needs_vulkan(b); }
bool backend_is_half(Backend b) { return b == Backend::Cpu16 || b == Backend::VkF16; }

InputSet half_inputs(const FunctionSpec& spec, const InputSet& inputs) {
  InputSet out = inputs;
  const std::vector<ScalarKind> kinds = spec.input_kinds();
  const size_t n = size_t(inputs.components);
  for (size_t i = 0; i < out.values.size(); ++i)
    if (kinds[i % n] == ScalarKind::Float) out.values[i] = criminowl::round_to_half(float(out.values[i]));
  return out;
}

void InputSet::add(const double* v, SampleKind kind, std::string name) {
  values.insert(values.end(), v, v + components);
  kinds.push_back(kind);
  if (kind == SampleKind::Extreme) extreme_names.push_back(std::move(name));
}

namespace {

constexpr double kFltMax = double(std::numeric_limits<float>::max());
constexpr double kFltMin = double(std::numeric_limits<float>::min());
constexpr double kFltTrueMin = double(std::numeric_limits<float>::denorm_min());

// the extreme set (docs/design.md).
const std::vector<std::pair<const char*, double>>& generic_extreme_values() {
  static const std::vector<std::pair<const char*, double>> values = {{"0", 0.0},
                                                                     {"-0", -0.0},
                                                                     {"denormal", 1e-40},
                                                                     {"-denormal", -1e-40},
                                                                     {"smallest denormal", kFltTrueMin},
                                                                     {"FLT_MIN", kFltMin},
                                                                     {"-FLT_MIN", -kFltMin},
                                                                     {"0.5", 0.5},
                                                                     {"-0.5", -0.5},
                                                                     {"1", 1.0},
                                                                     {"-1", -1.0},
                                                                     {"2", 2.0},
                                                                     {"-2", -2.0},
                                                                     {"1e4", 1e4},
                                                                     {"-1e4", -1e4},
                                                                     {"1e10", 1e10},
                                                                     {"-1e10", -1e10},
                                                                     {"1e20", 1e20},
                                                                     {"-1e20", -1e20},
                                                                     {"1e30", 1e30},
                                                                     {"-1e30", -1e30},
                                                                     {"FLT_MAX", kFltMax},
                                                                     {"-FLT_MAX", -kFltMax}};
  return values;
}

// Exactly what the GPU will see: the nearest float, or the integer.
void round_to_kinds(double* v, const std::vector<ScalarKind>& kinds) {
  for (size_t k = 0; k < kinds.size(); ++k) {
    if (kinds[k] == ScalarKind::Float) {
      v[k] = double(criminowl::harness::round_to_float(std::clamp(v[k], -kFltMax, kFltMax)));
    } else if (kinds[k] == ScalarKind::Int) {
      v[k] = std::nearbyint(std::clamp(v[k], -2147483648.0, 2147483647.0));
    } else {
      v[k] = std::nearbyint(std::clamp(v[k], 0.0, 4294967295.0));
    }
  }
}

// Uniform in [0, 1) from 53 random bits: the same sequence on every platform for a seed
// (std::uniform_real_distribution is implementation-defined).
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1p-53; }

std::string component_label(const FunctionSpec& spec, int k) { return spec.input_columns()[size_t(k)]; }

}  // namespace

void finish_sample(const FunctionSpec& spec, double* v) {
  if (spec.input_domain.canonicalize) spec.input_domain.canonicalize(v);
  round_to_kinds(v, spec.input_kinds());
}

InputSet make_inputs(const FunctionSpec& spec, const InputOptions& options) {
  const int n = spec.input_components();
  const auto kinds = spec.input_kinds();
  const auto& ranges = spec.input_domain.ranges;
  InputSet set;
  set.components = n;
  set.values.reserve((options.random + options.grid + 64 * size_t(n)) * size_t(n));
  std::vector<double> v(static_cast<size_t>(n));
  auto finish = [&](SampleKind kind, std::string name = {}) {
    if (kind != SampleKind::Extreme && spec.input_domain.canonicalize) spec.input_domain.canonicalize(v.data());
    round_to_kinds(v.data(), kinds);
    set.add(v.data(), kind, std::move(name));
  };

  std::mt19937_64 rng(options.seed);
  for (size_t i = 0; i < options.random; ++i) {
    for (int k = 0; k < n; ++k)
      v[size_t(k)] = ranges[size_t(k)].lo + (ranges[size_t(k)].hi - ranges[size_t(k)].lo) * unit(rng);
    finish(SampleKind::Random);
  }

  // A lattice with the same number of steps on each component, corners included. With more
  // components than log2(grid) even two steps each (the corners) outgrow the budget: then `grid`
  // of the corners, taken with an odd stride through their index (an even one, a power of two
  // say, would pin the low components to their lower bound), the first corner included.
  if (options.grid > 0) {
    const int steps = std::max(2, int(std::floor(std::pow(double(options.grid), 1.0 / n) + 1e-9)));
    double total_d = 1;
    for (int k = 0; k < n; ++k) total_d *= double(steps);
    const size_t total = total_d > 1e18 ? size_t(1e18) : size_t(total_d);
    const bool subset = total > options.grid;
    const size_t count = subset ? options.grid : total;
    const size_t stride = subset ? (total / options.grid) | 1 : 1;
    for (size_t i = 0; i < count; ++i) {
      size_t rest = (i * stride) % total;
      for (int k = 0; k < n; ++k) {
        const double t = double(rest % size_t(steps)) / double(steps - 1);
        rest /= size_t(steps);
        v[size_t(k)] = ranges[size_t(k)].lo + (ranges[size_t(k)].hi - ranges[size_t(k)].lo) * t;
      }
      finish(SampleKind::Grid);
    }
  }

  if (options.extremes) {
    std::vector<double> mid(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) mid[size_t(k)] = 0.5 * (ranges[size_t(k)].lo + ranges[size_t(k)].hi);
    if (spec.input_domain.canonicalize) spec.input_domain.canonicalize(mid.data());
    if (spec.input_domain.generic_extremes) {
      for (const auto& [label, value] : generic_extreme_values()) {
        bool any_float = false;
        for (int k = 0; k < n; ++k) {
          if (kinds[size_t(k)] != ScalarKind::Float) continue;
          any_float = true;
          v = mid;
          v[size_t(k)] = value;
          finish(SampleKind::Extreme, component_label(spec, k) + " = " + label);
        }
        if (any_float && n > 1) {
          for (int k = 0; k < n; ++k) v[size_t(k)] = kinds[size_t(k)] == ScalarKind::Float ? value : mid[size_t(k)];
          finish(SampleKind::Extreme, std::string("all = ") + label);
        }
      }
    }
    for (const auto& e : spec.input_domain.extremes) {
      v = e.values;
      finish(SampleKind::Extreme, e.name);
    }
  }
  return set;
}

InputSet inputs_from_columns(const FunctionSpec& spec, const std::vector<Column>& columns) {
  const std::vector<std::string> names = spec.input_columns();
  const std::vector<ScalarKind> kinds = spec.input_kinds();
  std::vector<const Column*> by_index(names.size(), nullptr);
  std::string extra, repeated;
  for (const Column& c : columns) {
    const auto at = std::find(names.begin(), names.end(), c.name);
    if (at == names.end()) {
      extra += (extra.empty() ? "" : ", ") + c.name;
      continue;
    }
    const Column*& slot = by_index[size_t(at - names.begin())];
    if (slot) repeated += (repeated.empty() ? "" : ", ") + c.name;
    slot = &c;
  }
  std::string missing;
  for (size_t k = 0; k < names.size(); ++k)
    if (!by_index[k]) missing += (missing.empty() ? "" : ", ") + names[k];
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ",") + n;
  if (!missing.empty() || !extra.empty() || !repeated.empty()) {
    std::string what = spec.name + " takes the columns " + all + ":";
    if (!missing.empty()) what += " missing " + missing + ";";
    if (!extra.empty()) what += " unknown " + extra + ";";
    if (!repeated.empty()) what += " given twice " + repeated + ";";
    what.pop_back();
    throw std::invalid_argument(what);
  }
  const size_t rows = by_index.empty() ? 0 : by_index[0]->values.size();
  for (size_t k = 0; k < names.size(); ++k)
    if (by_index[k]->values.size() != rows)
      throw std::invalid_argument(spec.name + ": column " + names[k] + " has " +
                                  std::to_string(by_index[k]->values.size()) + " values, column " + names[0] + " has " +
                                  std::to_string(rows));
  InputSet set;
  set.components = int(names.size());
  set.values.resize(rows * names.size());
  set.kinds.assign(rows, SampleKind::User);
  for (size_t k = 0; k < names.size(); ++k) {
    const double* in = by_index[k]->values.data();
    for (size_t i = 0; i < rows; ++i) {
      const double v = in[i];
      double& slot = set.values[i * names.size() + k];
      auto bad = [&](const std::string& why) {
        throw std::invalid_argument(spec.name + ": column " + names[k] + ", row " + std::to_string(i) + ": " +
                                    format_double(v) + " " + why);
      };
      if (kinds[k] == ScalarKind::Float) {
        // FLT_MAX + half an ulp and beyond round to infinity (and converting them is undefined).
        if (std::isfinite(v) && std::fabs(v) >= 0x1.ffffffp+127) bad("is out of float range (|x| <= 3.4028235e+38)");
        slot = double(criminowl::harness::round_to_float(v));
      } else {
        const double lo = kinds[k] == ScalarKind::Int ? -2147483648.0 : 0.0;
        const double hi = kinds[k] == ScalarKind::Int ? 2147483647.0 : 4294967295.0;
        if (!(v == std::floor(v)) || v < lo || v > hi)
          bad(kinds[k] == ScalarKind::Int ? "is not an int" : "is not a uint");
        slot = v;
      }
    }
  }
  return set;
}

namespace {
// Runs body(first, last) over [0, n) in contiguous chunks on every hardware thread (one chunk per
// thread, at least kSamplesPerThread samples each): the CPU backends, whose samples are independent
// and whose mirrors are pure functions, so the result does not depend on the thread count.
constexpr size_t kSamplesPerThread = 16384;
template <class Body>
void parallel_chunks(size_t n, Body body) {
  const size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  const size_t threads = std::min(hardware, std::max<size_t>(1, n / kSamplesPerThread));
  if (threads <= 1) {
    body(size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(threads);
  const size_t chunk = (n + threads - 1) / threads;
  for (size_t t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        body(std::min(n, t * chunk), std::min(n, (t + 1) * chunk));
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}
}  // namespace

std::vector<double> evaluate(const FunctionSpec& spec, Backend backend, const InputSet& inputs, GpuRunner* gpu) {
  const int in_n = spec.input_components(), out_n = spec.output_components();
  if (!backend_is_gpu(backend) && !spec.has_mirror())
    throw std::invalid_argument(spec.name +
                                " has no C++ mirror (it was read from its GLSL), so it runs on gl, "
                                "gl-frag and vk only, not on " +
                                backend_name(backend));
  if (inputs.components != in_n)
    throw std::invalid_argument(spec.name + ": inputs have " + std::to_string(inputs.components) +
                                " components, the function takes " + std::to_string(in_n));
  std::vector<double> out(inputs.size() * size_t(out_n));
  switch (backend) {
    case Backend::Cpu64:
      parallel_chunks(inputs.size(), [&](size_t first, size_t last) {
        for (size_t i = first; i < last; ++i) spec.cpu64(inputs.sample(i), out.data() + i * size_t(out_n));
      });
      return out;
    case Backend::Cpu32:
    case Backend::Cpu16: {
      // The float and the half mirror both take and give floats (a half is exactly a float).
      const bool half = backend == Backend::Cpu16;
      if (half && !spec.cpu16)
        throw std::invalid_argument(spec.name + " has no half instantiation of its mirror (cpu16)");
      const Cpu32Fn& mirror = half ? spec.cpu16 : spec.cpu32;
      parallel_chunks(inputs.size(), [&](size_t first, size_t last) {
        std::vector<float> in(static_cast<size_t>(in_n)), res(static_cast<size_t>(out_n));
        for (size_t i = first; i < last; ++i) {
          const double* v = inputs.sample(i);
          for (int k = 0; k < in_n; ++k) in[size_t(k)] = float(v[k]);
          mirror(in.data(), res.data());
          for (int c = 0; c < out_n; ++c) out[i * size_t(out_n) + size_t(c)] = res[size_t(c)];
        }
      });
      return out;
    }
    case Backend::Gl:
    case Backend::GlFrag:
    case Backend::Vk:
      if (!gpu) throw std::invalid_argument(backend_name(backend) + " needs a GpuRunner");
      return gpu->run(spec, backend, inputs);
    case Backend::VkF16:  // rounded here, so the shader's conversion to float16_t is exact
      if (!gpu) throw std::invalid_argument(backend_name(backend) + " needs a GpuRunner");
      return gpu->run(spec, backend, half_inputs(spec, inputs));
  }
  return out;
}

namespace {
// |value - reference| in units of the spacing, at the reference rounded to the format, of a binary
// format of `digits` significant bits whose smallest normal is `min_normal` (below it, the
// subnormals' fixed spacing). Infinite when exactly one side is NaN or Inf.
double format_ulps(double value, double reference, double rounded, int digits, double min_normal) {
  if (std::isnan(value) || std::isnan(reference)) return (std::isnan(value) && std::isnan(reference)) ? 0 : INFINITY;
  if (std::isinf(value) || std::isinf(reference)) return value == reference ? 0 : INFINITY;
  const double r = std::fabs(rounded);
  double spacing = std::ldexp(min_normal, 1 - digits);
  if (r >= min_normal) {
    int exponent = 0;
    std::frexp(r, &exponent);  // r = m 2^exponent, m in [0.5, 1): spacing 2^(exponent - digits)
    spacing = std::ldexp(1.0, exponent - digits);
  }
  return std::fabs(value - reference) / spacing;
}
}  // namespace

double ulp_distance(double value, double reference) {
  return format_ulps(value, reference, criminowl::harness::round_to_float(reference), 24, kFltMin);
}

double half_ulp_distance(double value, double reference) {
  const float rounded = criminowl::round_to_half(float(criminowl::harness::round_to_float(reference)));
  return format_ulps(value, reference, rounded, 11, double(criminowl::kFltMinHalf));
}

// 1/255 in half's ULP: 8 ULP of [0.5, 1) (2^-11), more below; past 1, relative 1/255 of [1, 2)
// (ULP 2^-10) is 4 to 8 ULP, and the same in every binade above.
const char* const kHalfToleranceName = "half: 1/255 abs, rel past 1 (4-8 half-ULP from 0.5 up)";

const Tolerance& half_display_tolerance() {
  static const Tolerance t{0, 1.0 / 255.0, 1.0 / 255.0,
                           "one step of an 8-bit display (1/255), absolute, or relative past 1: half precision"};
  return t;
}

namespace {

// How compare() judges: the tolerance, and whether a non-finite reference (values computed
// elsewhere, which may be meant to be NaN or Inf) is met by the same non-finite result. `half`:
// ULP in half's spacing, and non-finite results at extreme samples are not failures.
struct Judgement {
  const Tolerance& tolerance;
  bool match_nonfinite = false;
  bool half = false;
  const Envelope* envelope = nullptr;  // the derived envelope, for Tolerance::derived()
  // The tolerance's Widening at each sample (widen()); computed by compare_with when it is needed
  // and not given.
  const std::vector<double>* extra = nullptr;
};

// How far into the envelope a result goes: its distance from the reference over the distance
// from the reference to the envelope's edge on its side, so <= 1 inside (0 for the reference
// itself), > 1 outside. Where the reference lies outside the envelope (cpu64 computes pi and the
// other constants exactly, the GPU with their floats), the edge's distance is taken as 0.
double envelope_ratio(double v, double r, double lo, double hi) {
  if (v == r) return 0;
  const double room = v < r ? r - lo : hi - r;
  const bool inside = v >= lo && v <= hi;
  if (room <= 0) return inside ? 1 : INFINITY;
  const double ratio = std::fabs(v - r) / room;
  return inside ? std::min(ratio, 1.0) : std::max(ratio, std::nextafter(1.0, 2.0));
}

ErrorStats compare_with(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& out,
                        const std::vector<double>& reference, const Judgement& judge) {
  const int out_n = spec.output_components();
  const bool integer = spec.result.kind != ScalarKind::Float;
  ErrorStats s;
  s.samples = inputs.size();
  std::vector<double> own_extra;
  const std::vector<double>* extra = judge.extra;
  if (!extra && judge.tolerance.widening) {
    own_extra = widen(spec, judge.tolerance, inputs);
    extra = &own_extra;
  }
  s.widening = extra != nullptr;
  double ulp_sum = 0;
  size_t ulp_count = 0;
  size_t nonfinite_checked = 0;  // half: NaN or Inf on an in-domain sample
  double worst_abs = -1;
  bool worst_is_failure = false;
  auto mark = [&](size_t i, size_t c, std::string reason, bool failure, double abs_error) {
    if (worst_is_failure && !failure) return;
    if (failure && !worst_is_failure) {
      worst_is_failure = true;
    } else if (abs_error <= worst_abs) {
      return;
    }
    worst_abs = abs_error;
    s.worst = i;
    s.worst_reason = std::move(reason);
    s.worst_value = out[i * size_t(out_n) + c];
    s.worst_reference = reference[i * size_t(out_n) + c];
  };
  for (size_t i = 0; i < inputs.size(); ++i) {
    const bool checked = inputs.kinds[i] != SampleKind::Extreme;
    if (checked) ++s.checked;
    bool widened = false, needed = false;
    for (int c = 0; c < out_n; ++c) {
      const double v = out[i * size_t(out_n) + size_t(c)];
      const double r = reference[i * size_t(out_n) + size_t(c)];
      const double e = extra ? (*extra)[i * size_t(out_n) + size_t(c)] : 0;
      widened = widened || e > 0;
      if (judge.match_nonfinite && !std::isfinite(r)) {
        // Expected NaN or Inf: met by the same, and anything else is over tolerance.
        s.nan += std::isnan(v);
        s.inf += std::isinf(v);
        if (checked && !(std::isnan(r) ? std::isnan(v) : v == r)) {
          ++s.over_tolerance;
          mark(i, size_t(c), "over tolerance", true, INFINITY);
        }
        continue;
      }
      if (std::isnan(v) || std::isinf(v)) {
        ++(std::isnan(v) ? s.nan : s.inf);
        if (judge.half && !checked) continue;  // a float extreme is past half's range: reported only
        if (judge.half) ++nonfinite_checked;
        // Against expected values a NaN or Inf where a number is expected is outside any tolerance.
        if (judge.match_nonfinite && checked) ++s.over_tolerance;
        mark(i, size_t(c), std::isnan(v) ? "NaN" : "Inf", true, INFINITY);
        continue;
      }
      if (spec.documented_range && (checked || !judge.half) &&
          (v < spec.documented_range->lo || v > spec.documented_range->hi)) {
        ++s.out_of_range;
        mark(i, size_t(c), "outside the documented range", true, INFINITY);
      }
      const double abs_error = std::fabs(v - r);
      // An integer result's unit in the last place is 1.
      const double ulp = integer ? abs_error : judge.half ? half_ulp_distance(v, r) : ulp_distance(v, r);
      const double rel = r == 0 ? (v == 0 ? 0 : INFINITY) : abs_error / std::fabs(r);
      if (!checked || !std::isfinite(r)) continue;
      s.max_abs = std::max(s.max_abs, abs_error);
      s.max_ulp = std::max(s.max_ulp, ulp);
      if (std::fabs(r) >= kUlpZeroThreshold) s.max_ulp_nonzero = std::max(s.max_ulp_nonzero, ulp);
      s.max_rel = std::max(s.max_rel, rel);
      if (std::isfinite(ulp)) {
        ulp_sum += ulp;
        ++ulp_count;
      }
      bool ok = false;
      std::string outside;
      const size_t component = size_t(c);
      const bool any_bound = judge.tolerance.has_bounds() || e > 0;
      if (judge.envelope) {
        const size_t at = i * size_t(out_n) + size_t(c);
        const double lo = judge.envelope->lo[at], hi = judge.envelope->hi[at];
        const bool inside = v >= lo && v <= hi;
        const bool bounds = any_bound && judge.tolerance.accepts(ulp, abs_error, rel, component, e);
        ok = inside || abs_error == 0 || bounds;
        needed = needed || (bounds && !inside && e > 0 && !judge.tolerance.accepts(ulp, abs_error, rel, component));
        double ratio = envelope_ratio(v, r, lo, hi);
        if (any_bound) ratio = std::min(ratio, judge.tolerance.ratio(ulp, abs_error, rel, component, e));
        s.max_tolerance_ratio = std::max(s.max_tolerance_ratio, ratio);
        if (!ok) {
          ++s.outside_envelope;
          outside = "outside the GLSL precision envelope [" + number(lo, 9) + ", " + number(hi, 9) +
                    "] (a driver bug, or a mirror unfaithful to its GLSL)";
        }
      } else {
        s.max_tolerance_ratio =
            std::max(s.max_tolerance_ratio, judge.tolerance.ratio(ulp, abs_error, rel, component, e));
        ok = judge.tolerance.accepts(ulp, abs_error, rel, component, e);
        needed = needed || (ok && e > 0 && !judge.tolerance.accepts(ulp, abs_error, rel, component));
      }
      const bool past_half = judge.half && std::fabs(r) > double(criminowl::kFltMaxHalf);
      s.past_half_range += past_half;
      if (!ok) ++s.over_tolerance;
      mark(i, size_t(c),
           ok                 ? "largest abs error"
           : !outside.empty() ? outside
           : past_half        ? "over tolerance (cpu64 past half's 65504)"
           : e > 0            ? "over tolerance, widened at a decision by " + number(e)
                              : "over tolerance",
           !ok, abs_error);
    }
    if (checked) {
      s.widened += widened;
      s.widened_needed += needed;
    }
  }
  s.mean_ulp = ulp_count ? ulp_sum / double(ulp_count) : 0;
  const bool finite = judge.half ? nonfinite_checked == 0 : (s.nan == 0 && s.inf == 0);
  s.pass = s.out_of_range == 0 && s.over_tolerance == 0 && (judge.match_nonfinite || finite);
  return s;
}

}  // namespace

ErrorStats compare(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& out,
                   const std::vector<double>& reference) {
  return compare_with(spec, inputs, out, reference, Judgement{spec.error_tolerance});
}

std::vector<double> widen(const FunctionSpec& spec, const Tolerance& tolerance, const InputSet& inputs) {
  if (!tolerance.widening) return {};
  const size_t out_n = size_t(spec.output_components());
  std::vector<double> extra(inputs.size() * out_n, 0.0);
  parallel_chunks(inputs.size(), [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i)
      if (inputs.kinds[i] != SampleKind::Extreme) tolerance.widening(inputs.sample(i), &extra[i * out_n]);
  });
  return extra;
}

Envelope derive_envelope(const FunctionSpec& spec, const InputSet& inputs) {
  if (!spec.cpu_bound)
    throw std::invalid_argument(spec.name +
                                " has no mirror on criminowl::bound::Derived, so its envelope cannot be derived: "
                                "--tolerance derived needs a C++ mirror registered with define<>");
  const size_t out_n = size_t(spec.output_components());
  Envelope e;
  e.lo.resize(inputs.size() * out_n);
  e.hi.resize(inputs.size() * out_n);
  e.flags.assign(inputs.size(), 0);
  std::atomic<size_t> total{0};
  parallel_chunks(inputs.size(), [&](size_t first, size_t last) {
    size_t local = 0;
    for (size_t i = first; i < last; ++i) {
      const criminowl::bound::Enclosure r = spec.cpu_bound(inputs.sample(i), &e.lo[i * out_n], &e.hi[i * out_n]);
      e.flags[i] = uint8_t((r.undecided ? Envelope::kUndecided : 0) | (r.lost ? Envelope::kLost : 0));
      local += r.paths;
    }
    total += local;
  });
  e.paths = total;
  return e;
}

namespace {
// What makes an envelope wide: its width at sample i, component c, with each allowance class of
// the model made exact in turn (bound::ExactScope), as the share of the width that goes.
std::vector<std::pair<std::string, double>> width_shares(const FunctionSpec& spec, const InputSet& inputs, size_t i,
                                                         size_t c, double width) {
  std::vector<std::pair<std::string, double>> shares;
  if (!(width > 0) || !std::isfinite(width)) return shares;
  const size_t out_n = size_t(spec.output_components());
  std::vector<double> lo(out_n), hi(out_n);
  for (unsigned k = 0; k < criminowl::bound::kAllowances; ++k) {
    const unsigned cls = 1u << k;
    const criminowl::bound::ExactScope exact(cls);
    spec.cpu_bound(inputs.sample(i), lo.data(), hi.data());
    const double without = hi[c] - lo[c];
    const double share = std::isfinite(without) ? std::clamp(1 - without / width, 0.0, 1.0) : 0.0;
    if (share > 0) shares.emplace_back(criminowl::bound::allowance_name(cls), share);
  }
  std::stable_sort(shares.begin(), shares.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return shares;
}

// "sin/cos's assumed 2^-11 92%, rounding of + - * (either direction) 7%": the classes that make
// at least kCauseShare of the width, or what is left when none alone does.
constexpr double kCauseShare = 0.05;
std::string describe_shares(const std::vector<std::pair<std::string, double>>& shares) {
  std::string text;
  for (const auto& [name, share] : shares) {
    if (share < kCauseShare) break;
    text += (text.empty() ? "" : ", ") + name + " " + std::to_string(int(std::lround(share * 100))) + "%";
  }
  return text.empty() ? "no one allowance alone (each under " + std::to_string(int(kCauseShare * 100)) + "% of it)"
                      : text;
}

std::string describe_sample(const FunctionSpec& spec, const InputSet& inputs, size_t i) {
  std::string text = format_input(spec, inputs.sample(i));
  if (inputs.kinds[i] == SampleKind::Extreme) {
    size_t e = 0;
    for (size_t j = 0; j < i; ++j) e += inputs.kinds[j] == SampleKind::Extreme;
    text += " (extreme: " + inputs.extreme_names[e] + ")";
  }
  if (i < inputs.lines.size()) text += " (line " + std::to_string(inputs.lines[i]) + ")";
  return text;
}
}  // namespace

namespace {
// compare_derived, with the Widening's extra bounds when they are computed already (else null).
ErrorStats compare_derived_with(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& out,
                                const std::vector<double>& reference, const Envelope& envelope,
                                const std::vector<double>* extra) {
  const size_t out_n = size_t(spec.output_components());
  if (envelope.lo.size() != inputs.size() * out_n)
    throw std::invalid_argument(spec.name + ": the envelope has " + std::to_string(envelope.lo.size()) +
                                " values for " + std::to_string(inputs.size() * out_n));
  ErrorStats s =
      compare_with(spec, inputs, out, reference, Judgement{spec.error_tolerance, false, false, &envelope, extra});
  s.derived = true;
  std::vector<double> widths, widths_ulp;
  widths.reserve(inputs.size() * out_n);
  widths_ulp.reserve(inputs.size() * out_n);
  std::vector<std::pair<double, size_t>> ill;  // (relative width, sample)
  double widest = -1;
  std::optional<size_t> widest_sample;
  size_t widest_component = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const bool checked = inputs.kinds[i] != SampleKind::Extreme;
    if (checked) {
      s.undecided += (envelope.flags[i] & Envelope::kUndecided) != 0;
      s.lost += (envelope.flags[i] & Envelope::kLost) != 0;
    }
    double worst_relative = 0;
    for (size_t c = 0; c < out_n; ++c) {
      const size_t at = i * out_n + c;
      const double width = envelope.hi[at] - envelope.lo[at];
      const double r = reference[at];
      if (!std::isfinite(r)) continue;
      // Relative to the value, or to kUlpZeroThreshold nearer 0 (where a float's spacing, and so
      // any relative measure, shrinks to nothing).
      const double relative = width == 0 ? 0 : width / std::max(std::fabs(r), kUlpZeroThreshold);
      worst_relative = std::max(worst_relative, relative);
      // The widths measure precision: at an undecided sample the envelope hulls both sides of a
      // discontinuity (its width is the jump), and a lost one is [-inf, inf]; both are counted apart.
      if (!checked || envelope.flags[i] != 0) continue;
      widths.push_back(width);
      if (width > widest) {
        widest = width;
        widest_sample = i;
        widest_component = c;
      }
      if (std::fabs(r) >= kUlpZeroThreshold) widths_ulp.push_back(width / criminowl::bound::detail::float_ulp(r));
    }
    if (worst_relative > 1) ill.emplace_back(worst_relative, i);
  }
  auto max_and_median = [](std::vector<double>& v, double& max, double& median) {
    if (v.empty()) return;
    max = *std::max_element(v.begin(), v.end());
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    median = v[v.size() / 2];
  };
  auto envelope_of = [&](size_t i) {
    std::string values;
    for (size_t c = 0; c < out_n; ++c)
      values += (c ? ", " : "") + std::string("[") + number(envelope.lo[i * out_n + c], 6) + ", " +
                number(envelope.hi[i * out_n + c], 6) + "]";
    return values;
  };
  if (widest_sample) {
    s.derived_widest_input =
        describe_sample(spec, inputs, *widest_sample) + " -> envelope " + envelope_of(*widest_sample);
    s.derived_widest_shares = width_shares(spec, inputs, *widest_sample, widest_component, widest);
    s.derived_widest_cause = describe_shares(s.derived_widest_shares);
  }
  max_and_median(widths, s.derived_max_width, s.derived_median_width);
  max_and_median(widths_ulp, s.derived_max_width_ulp, s.derived_median_width_ulp);
  s.ill_conditioned = ill.size();
  const size_t listed = std::min(ill.size(), kDifferentialInputs);
  std::partial_sort(ill.begin(), ill.begin() + std::ptrdiff_t(listed), ill.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  for (size_t k = 0; k < listed; ++k) {
    const size_t i = ill[k].second;
    s.ill_conditioned_inputs.push_back(describe_sample(spec, inputs, i) + " -> cpu64 " +
                                       number(reference[i * out_n], 6) + ", envelope " + envelope_of(i));
  }
  return s;
}
}  // namespace

ErrorStats compare_derived(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& out,
                           const std::vector<double>& reference, const Envelope& envelope) {
  return compare_derived_with(spec, inputs, out, reference, envelope, nullptr);
}

double envelope_over_hand(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& reference,
                          const Envelope& envelope, const Tolerance& hand) {
  if (!hand.has_bounds()) return -1;
  const size_t out_n = size_t(spec.output_components());
  double worst = -1;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (inputs.kinds[i] == SampleKind::Extreme || envelope.flags[i] != 0) continue;
    for (size_t c = 0; c < out_n; ++c) {
      const size_t at = i * out_n + c;
      const double r = reference[at];
      if (!std::isfinite(r)) continue;
      const double reach = std::max({envelope.hi[at] - r, r - envelope.lo[at], 0.0});
      if (!std::isfinite(reach)) continue;
      // The reach in the tolerance's own units, as a sample's error is judged (infinite where the
      // hand tolerance allows nothing, a relative bound at 0: left out).
      const double over = hand.ratio(reach / criminowl::bound::detail::float_ulp(r), reach, reach / std::fabs(r), c);
      if (std::isfinite(over)) worst = std::max(worst, over);
    }
  }
  return worst;
}

namespace {
double max_abs_difference(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& a,
                          const std::vector<double>& b) {
  const size_t out_n = size_t(spec.output_components());
  double worst = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (inputs.kinds[i] != SampleKind::Random && inputs.kinds[i] != SampleKind::Grid) continue;
    for (size_t c = 0; c < out_n; ++c) {
      const double d = std::fabs(a[i * out_n + c] - b[i * out_n + c]);
      if (!std::isnan(d)) worst = std::max(worst, d);
    }
  }
  return worst;
}
}  // namespace

namespace {
// The GL path against the Vulkan path, sample by sample (see DifferentialRow). Under an envelope
// tolerance (Tolerance::derived()) two paths disagree beyond it where either lies outside the
// sample's envelope: a difference the GLSL rules allow both is no disagreement.
DifferentialRow compare_paths(const FunctionSpec& spec, const InputSet& inputs, Backend a, Backend b,
                              const std::vector<double>& out_a, const std::vector<double>& out_b,
                              const Envelope* envelope, const std::vector<double>& extra) {
  const size_t out_n = size_t(spec.output_components());
  const Tolerance& tolerance = spec.error_tolerance;
  const bool integer = spec.result.kind != ScalarKind::Float;
  DifferentialRow row;
  row.function = spec.name;
  row.a = a;
  row.b = b;
  row.samples = inputs.size();
  row.tolerance = tolerance.describe();
  // "input -> a x, y, b x, y" for sample i.
  const auto both = [&](size_t i) {
    std::string a_values, b_values;
    for (size_t c = 0; c < out_n; ++c) a_values += (c ? ", " : "") + number(out_a[i * out_n + c], 9);
    for (size_t c = 0; c < out_n; ++c) b_values += (c ? ", " : "") + number(out_b[i * out_n + c], 9);
    return describe_sample(spec, inputs, i) + " -> " + backend_name(a) + " " + a_values + ", " + backend_name(b) + " " +
           b_values;
  };
  std::optional<size_t> largest;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const bool checked = inputs.kinds[i] != SampleKind::Extreme;
    bool differs = false, beyond = false;
    for (size_t c = 0; c < out_n; ++c) {
      const double x = out_a[i * out_n + c], y = out_b[i * out_n + c];
      if (std::isnan(x) && std::isnan(y)) continue;
      if (std::memcmp(&x, &y, sizeof x) != 0) differs = true;
      if (!checked) continue;
      if (!std::isfinite(x) || !std::isfinite(y)) {
        beyond |= x != y;
        continue;
      }
      const double abs = std::fabs(x - y);
      // Symmetric: ULP at the larger of the two, relative to the larger magnitude.
      const double ulp = integer ? abs : std::min(ulp_distance(x, y), ulp_distance(y, x));
      const double big = std::max(std::fabs(x), std::fabs(y));
      const double rel = big == 0 ? 0 : abs / big;
      if (abs > row.max_abs) largest = i;
      row.max_abs = std::max(row.max_abs, abs);
      row.max_ulp = std::max(row.max_ulp, ulp);
      // Next to a decision (the tolerance's Widening) the two paths may take its two sides.
      const double e = extra.empty() ? 0 : extra[i * out_n + c];
      if (envelope) {
        const size_t at = i * out_n + c;
        const double lo = envelope->lo[at], hi = envelope->hi[at];
        if (abs > 0 && !(x >= lo && x <= hi && y >= lo && y <= hi) && !tolerance.accepts(ulp, abs, rel, c, e))
          beyond = true;
      } else if (abs > 0 && !tolerance.accepts(ulp, abs, rel, c, e)) {
        beyond = true;
      }
    }
    row.differing += differs;
    if (!beyond) continue;
    ++row.beyond_tolerance;
    if (row.disagreements.size() < kDifferentialInputs) row.disagreements.push_back(both(i));
  }
  if (largest) row.largest = both(*largest);
  return row;
}
}  // namespace

std::vector<CheckRow> check(const std::vector<const FunctionSpec*>& functions, const CheckOptions& options,
                            GpuRunner* gpu, std::vector<DifferentialRow>* differential) {
  const auto asked = [&](Backend b) {
    return std::find(options.backends.begin(), options.backends.end(), b) != options.backends.end();
  };
  // The GL side of the differential: gl, else gl-frag.
  std::optional<Backend> gl_side;
  if (differential && asked(Backend::Vk)) {
    if (asked(Backend::Gl))
      gl_side = Backend::Gl;
    else if (asked(Backend::GlFrag))
      gl_side = Backend::GlFrag;
  }
  std::vector<CheckRow> rows;
  for (const FunctionSpec* spec : functions)
    if (!spec->has_mirror())
      throw std::invalid_argument(spec->name +
                                  " has no C++ mirror to check against: give expected values "
                                  "(check_expected, or `criminowl check --expected`)");
  for (const FunctionSpec* spec : functions) {
    const InputSet inputs = make_inputs(*spec, options.inputs);
    const std::vector<double> reference = evaluate(*spec, Backend::Cpu64, inputs, nullptr);
    std::optional<Envelope> envelope;
    if (spec->error_tolerance.envelope) envelope = derive_envelope(*spec, inputs);
    // The Widening's extra bounds, once for every backend (empty without one).
    const std::vector<double> extra = widen(*spec, spec->error_tolerance, inputs);
    const std::vector<double>* extra_or_null = spec->error_tolerance.widening ? &extra : nullptr;
    std::vector<double> float_mirror;    // cpu32, computed once when a GPU row needs it
    std::vector<double> gl_out, vk_out;  // kept for the differential
    double gl_error = 0, vk_error = 0;
    // The half backends' inputs and reference (cpu64 at the half inputs), made once when asked.
    std::optional<InputSet> at_half;
    std::vector<double> half_reference;
    for (Backend backend : options.backends) {
      const bool half = backend_is_half(backend);
      if (half && !at_half) {
        at_half = half_inputs(*spec, inputs);
        // cpu64 at the half inputs; where a float input is past half's range (infinite in half: a
        // float extreme), at the float input, since the mirrors are defined for finite inputs.
        // Those samples are reported, not judged (compare_with, Judgement::half).
        InputSet finite = *at_half;
        const size_t n = size_t(inputs.components);
        for (size_t i = 0; i < finite.size(); ++i) {
          double* v = finite.values.data() + i * n;
          if (!std::all_of(v, v + n, [](double x) { return std::isfinite(x); }))
            std::copy(inputs.sample(i), inputs.sample(i) + n, v);
        }
        half_reference = evaluate(*spec, Backend::Cpu64, finite, nullptr);
      }
      const InputSet& in = half ? *at_half : inputs;
      if (gpu) gpu->prepare(*spec, backend);  // compile outside the timed region
      const auto start = std::chrono::steady_clock::now();
      const std::vector<double> out = backend == Backend::Cpu64 ? reference : evaluate(*spec, backend, in, gpu);
      const auto stop = std::chrono::steady_clock::now();
      CheckRow row;
      row.function = spec->name;
      row.backend = backend;
      row.stats = half ? compare_with(*spec, in, out, half_reference, Judgement{half_display_tolerance(), false, true})
                  : envelope ? compare_derived_with(*spec, inputs, out, reference, *envelope, extra_or_null)
                             : compare_with(*spec, inputs, out, reference,
                                            Judgement{spec->error_tolerance, false, false, nullptr, extra_or_null});
      if (backend_is_gpu(backend) && !half) {
        if (float_mirror.empty()) float_mirror = evaluate(*spec, Backend::Cpu32, inputs, nullptr);
        row.stats.max_abs_vs_cpu32 = max_abs_difference(*spec, inputs, out, float_mirror);
      }
      row.tolerance = half ? kHalfToleranceName : spec->error_tolerance.describe();
      row.seconds = std::chrono::duration<double>(stop - start).count();
      if (row.stats.worst) row.worst_input = describe_sample(*spec, in, *row.stats.worst);
      if (gl_side && backend == *gl_side) {
        gl_out = out;
        gl_error = row.stats.max_abs;
      } else if (gl_side && backend == Backend::Vk) {
        vk_out = out;
        vk_error = row.stats.max_abs;
      }
      rows.push_back(std::move(row));
    }
    if (gl_side) {
      DifferentialRow d =
          compare_paths(*spec, inputs, *gl_side, Backend::Vk, gl_out, vk_out, envelope ? &*envelope : nullptr, extra);
      d.a_max_abs = gl_error;
      d.b_max_abs = vk_error;
      differential->push_back(std::move(d));
    }
  }
  return rows;
}

std::vector<CheckRow> check_expected(const FunctionSpec& spec, const InputSet& inputs,
                                     const std::vector<double>& expected, const Tolerance& tolerance,
                                     const std::vector<Backend>& backends, GpuRunner* gpu) {
  std::vector<std::vector<double>> outputs;
  std::vector<double> seconds;
  for (Backend backend : backends) {
    if (gpu) gpu->prepare(spec, backend);
    const auto start = std::chrono::steady_clock::now();
    outputs.push_back(evaluate(spec, backend, inputs, gpu));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return compare_expected(spec, inputs, expected, tolerance, backends, outputs, seconds);
}

std::vector<CheckRow> compare_expected(const FunctionSpec& spec, const InputSet& inputs,
                                       const std::vector<double>& expected, const Tolerance& tolerance,
                                       const std::vector<Backend>& backends,
                                       const std::vector<std::vector<double>>& outputs,
                                       const std::vector<double>& seconds) {
  const size_t values = inputs.size() * size_t(spec.output_components());
  if (expected.size() != values)
    throw std::invalid_argument(spec.name + ": " + std::to_string(expected.size()) + " expected values for " +
                                std::to_string(inputs.size()) + " samples of " +
                                std::to_string(spec.output_components()) + " components");
  if (outputs.size() != backends.size() || seconds.size() != backends.size())
    throw std::invalid_argument(spec.name + ": one output and one time per backend");
  std::vector<CheckRow> rows;
  if (tolerance.envelope && !spec.cpu_bound)
    throw std::invalid_argument(spec.name +
                                " has no C++ mirror, so no envelope can be derived for it: give --tolerance as "
                                "ulp:N, abs:X or rel:X");
  std::optional<Envelope> envelope;
  if (tolerance.envelope) envelope = derive_envelope(spec, inputs);
  for (size_t b = 0; b < backends.size(); ++b) {
    if (outputs[b].size() != values)
      throw std::invalid_argument(spec.name + " on " + backend_name(backends[b]) + ": " +
                                  std::to_string(outputs[b].size()) + " results for " + std::to_string(values));
    CheckRow row;
    row.function = spec.name;
    row.backend = backends[b];
    row.stats = compare_with(spec, inputs, outputs[b], expected,
                             Judgement{tolerance, true, false, envelope ? &*envelope : nullptr});
    row.tolerance = tolerance.describe();
    row.reference = "expected";
    row.seconds = seconds[b];
    if (row.stats.worst) row.worst_input = describe_sample(spec, inputs, *row.stats.worst);
    rows.push_back(std::move(row));
  }
  return rows;
}

double derived_tightness(const ErrorStats& s) {
  if (!s.derived || s.max_abs == 0) return -1;
  return s.derived_max_width / s.max_abs;
}

std::string format_input(const FunctionSpec& spec, const double* values) {
  std::ostringstream out;
  out.precision(9);
  const auto columns = spec.input_columns();
  for (size_t k = 0; k < columns.size(); ++k) out << (k ? " " : "") << columns[k] << "=" << values[k];
  return out.str();
}

namespace {
// Left-aligned columns, two spaces apart, the header first.
std::string format_columns(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& cells) {
  std::vector<size_t> width(header.size());
  for (size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& row : cells) width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& row) {
    for (size_t c = 0; c < row.size(); ++c) {
      out << row[c];
      if (c + 1 < row.size()) out << std::string(width[c] - row[c].size() + 2, ' ');
    }
    out << "\n";
  };
  line(header);
  for (const auto& row : cells) line(row);
  return out.str();
}
}  // namespace

std::string format_differential(const std::vector<DifferentialRow>& rows, bool inputs) {
  if (rows.empty()) return {};
  const std::string pair = backend_name(rows.front().a) + " vs " + backend_name(rows.front().b);
  const std::vector<std::string> header = {"function", "paths", "samples", "differing",        "max abs",
                                           "max ulp",  "a err", "b err",   "beyond tolerance", "tolerance"};
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows)
    cells.push_back({r.function, backend_name(r.a) + "/" + backend_name(r.b), std::to_string(r.samples),
                     std::to_string(r.differing), number(r.max_abs), number(r.max_ulp), number(r.a_max_abs),
                     number(r.b_max_abs), std::to_string(r.beyond_tolerance), r.tolerance});
  std::ostringstream out;
  out << "\nGPU paths against each other (" << pair
      << "; a err and b err: each one's max abs error against cpu64; differing: samples not equal bit for bit)\n"
      << format_columns(header, cells);
  for (const auto& r : rows)
    if (!r.largest.empty()) out << "  " << r.function << ": largest difference at " << r.largest << "\n";
  if (inputs) {
    for (const auto& r : rows) {
      if (r.disagreements.empty()) continue;
      out << "  " << r.function << ": " << r.beyond_tolerance << " samples beyond " << r.tolerance
          << (r.beyond_tolerance > r.disagreements.size() ? ", the first " + std::to_string(r.disagreements.size())
                                                          : std::string())
          << ":\n";
      for (const auto& d : r.disagreements) out << "    " << d << "\n";
    }
  }
  return out.str();
}

std::string format_table(const std::vector<CheckRow>& rows) {
  const std::vector<std::string> header = {"function", "backend",  "samples", "max ulp", "mean ulp",  "max abs",
                                           "max rel",  "vs cpu32", "nan/inf", "range",   "tolerance", "pass"};
  const bool derived = std::any_of(rows.begin(), rows.end(), [](const CheckRow& r) { return r.stats.derived; });
  std::vector<std::string> head = header;
  if (derived) head.insert(head.end() - 2, {"env ulp max/med", "env abs max", "tightness", "undecided"});
  const bool widening = std::any_of(rows.begin(), rows.end(), [](const CheckRow& r) { return r.stats.widening; });
  if (widening) head.insert(head.end() - 2, "widened (needed)");
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows) {
    const ErrorStats& s = r.stats;
    cells.push_back(
        {r.function, backend_name(r.backend), std::to_string(s.samples), number(s.max_ulp), number(s.mean_ulp),
         number(s.max_abs), number(s.max_rel), s.max_abs_vs_cpu32 < 0 ? "-" : number(s.max_abs_vs_cpu32),
         std::to_string(s.nan) + "/" + std::to_string(s.inf),
         s.out_of_range ? std::to_string(s.out_of_range) + " out" : "ok", r.tolerance, s.pass ? "pass" : "FAIL"});
    if (derived) {
      std::vector<std::string> extra = {"-", "-", "-", "-"};
      if (s.derived) {
        extra = {number(s.derived_max_width_ulp) + "/" + number(s.derived_median_width_ulp),
                 number(s.derived_max_width), derived_tightness(s) < 0 ? "-" : number(derived_tightness(s)),
                 std::to_string(s.undecided) + (s.lost ? " (" + std::to_string(s.lost) + " lost)" : "")};
      }
      cells.back().insert(cells.back().end() - 2, extra.begin(), extra.end());
    }
    if (widening)
      cells.back().insert(cells.back().end() - 2,
                          s.widening ? std::to_string(s.widened) + " (" + std::to_string(s.widened_needed) + ")" : "-");
  }
  std::ostringstream out;
  out << format_columns(head, cells);
  if (widening)
    out << "  widened: checked samples next to a decision of the function (an octave's noise sign, a clamp) that a "
           "float evaluation may take the other way, whose bound the function widens by the jump there; needed: "
           "those whose error passed by the widening alone\n";
  if (derived)
    out << "  env: the GLSL precision envelope's width hi - lo over the decided samples (max and median; ULP at the "
           "cpu64 value, where |cpu64| >= 2^-20); tightness: its max over the max abs error; undecided: samples that "
           "straddle a comparison or floor (their envelope hulls both sides)\n";
  for (const auto& r : rows) {
    if (r.stats.pass || !r.stats.worst) continue;
    out << "  " << r.function << " on " << backend_name(r.backend) << ": " << r.stats.worst_reason << " at sample "
        << *r.stats.worst << " [" << r.worst_input << "], got " << number(r.stats.worst_value, 9) << ", "
        << (r.reference.empty() ? "cpu64" : r.reference) << " " << number(r.stats.worst_reference, 9) << "\n";
  }
  // Where the envelope is loosest against the observed error, its widest decided sample.
  for (const auto& r : rows)
    if (r.stats.derived && derived_tightness(r.stats) > kLooseTightness && !r.stats.derived_widest_input.empty())
      out << "  " << r.function << " on " << backend_name(r.backend) << ": tightness "
          << number(derived_tightness(r.stats)) << ", widest envelope (" << number(r.stats.derived_max_width) << ") at "
          << r.stats.derived_widest_input << "; of its width, " << r.stats.derived_widest_cause << "\n";
  // The ill-conditioned samples, once per function (every backend shares the envelope).
  std::string last;
  for (const auto& r : rows) {
    if (!r.stats.derived || r.function == last || r.stats.ill_conditioned == 0) continue;
    last = r.function;
    out << "  " << r.function << ": " << r.stats.ill_conditioned
        << " samples where the envelope is wider than the value, or than 2^-20 near 0 (no correct digit is guaranteed)"
        << (r.stats.ill_conditioned > r.stats.ill_conditioned_inputs.size()
                ? ", the widest " + std::to_string(r.stats.ill_conditioned_inputs.size())
                : std::string())
        << ":\n";
    for (const auto& line : r.stats.ill_conditioned_inputs) out << "    " << line << "\n";
  }
  return out.str();
}

std::string format_csv(const std::vector<CheckRow>& rows) {
  std::ostringstream out;
  out << "function,backend,samples,checked,max_ulp,mean_ulp,max_abs,max_rel,max_abs_vs_cpu32,nan,inf,out_of_range,"
         "over_tolerance,tolerance,pass,seconds,derived_max_width,derived_median_width,derived_max_width_ulp,"
         "derived_median_width_ulp,tightness,undecided,lost,outside_envelope,ill_conditioned,widest_cause,widened,"
         "widened_needed\n";
  for (const auto& r : rows) {
    const ErrorStats& s = r.stats;
    out << r.function << "," << backend_name(r.backend) << "," << s.samples << "," << s.checked << ","
        << number(s.max_ulp, 9) << "," << number(s.mean_ulp, 9) << "," << number(s.max_abs, 9) << ","
        << number(s.max_rel, 9) << "," << (s.max_abs_vs_cpu32 < 0 ? "" : number(s.max_abs_vs_cpu32, 9)) << "," << s.nan
        << "," << s.inf << "," << s.out_of_range << "," << s.over_tolerance << ",\"" << r.tolerance << "\","
        << (s.pass ? "pass" : "fail") << "," << number(r.seconds, 6);
    if (s.derived) {
      out << "," << number(s.derived_max_width, 9) << "," << number(s.derived_median_width, 9) << ","
          << number(s.derived_max_width_ulp, 9) << "," << number(s.derived_median_width_ulp, 9) << ","
          << (derived_tightness(s) < 0 ? std::string() : number(derived_tightness(s), 6)) << "," << s.undecided << ","
          << s.lost << "," << s.outside_envelope << "," << s.ill_conditioned << ",\"" << s.derived_widest_cause << "\"";
    } else {
      out << ",,,,,,,,,,";
    }
    if (s.widening)
      out << "," << s.widened << "," << s.widened_needed;
    else
      out << ",,";
    out << "\n";
  }
  return out.str();
}

}  // namespace criminowl::harness
