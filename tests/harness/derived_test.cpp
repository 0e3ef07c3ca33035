// Tolerance::derived(): every registered function's results lie inside the envelope that its mirror
// on criminowl::bound::Interval derives from the GLSL precision rules, on the float mirror (a
// conforming implementation on the CPU) and on both GL paths; and a GLSL constant truncated to
// 1e-5 relative, which a loose hand tolerance lets through, is caught.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>

#include "criminowl/math/constants.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/shader.hpp"

using namespace criminowl::harness;

namespace {

// Random samples per function (with a grid over the domain's corners, and the extremes): enough
// to meet each function's regions, few enough that the library's affine envelopes (hundreds of
// operations each for the noise and the wood) take seconds, and a minute under the sanitizers.
constexpr size_t kSamples = 4000;

std::vector<FunctionSpec> library_with_derived() {
  std::vector<FunctionSpec> specs;
  for (const FunctionSpec* spec : library_registry().all()) {
    specs.push_back(*spec);
    specs.back().error_tolerance = Tolerance::derived();
  }
  return specs;
}

FunctionSpec pi_scale(Tolerance tolerance) {
  return define<float(float)>("piScale", "derived/pi_scale.glsl", {"x"},
                              [](auto x) { return x * decltype(x)(criminowl::kPi); })
      .domain({{1, 2}})
      .generic_extremes(false)  // x * pi overflows at FLT_MAX: the test is about the constant
      .tolerance(std::move(tolerance));
}

}  // namespace

TEST_CASE("derived: every library function's float mirror lies inside its envelope", "[harness][derived]") {
  InputOptions options;
  options.random = kSamples;
  options.grid = 512;
  for (const FunctionSpec& spec : library_with_derived()) {
    INFO(spec.name);
    REQUIRE(spec.cpu_bound);
    const InputSet inputs = make_inputs(spec, options);
    const Envelope envelope = derive_envelope(spec, inputs);
    const auto reference = evaluate(spec, Backend::Cpu64, inputs, nullptr);
    const ErrorStats s =
        compare_derived(spec, inputs, evaluate(spec, Backend::Cpu32, inputs, nullptr), reference, envelope);
    INFO("outside " << s.outside_envelope << ", worst: " << s.worst_reason);
    CHECK(s.outside_envelope == 0);
    CHECK(s.pass);
    CHECK(s.derived);
    CHECK(s.checked >= kSamples);
    // Widths are finite where nothing was lost.
    INFO("widest at " << s.derived_widest_input);
    CHECK(std::isfinite(s.derived_max_width));
  }
}

TEST_CASE("derived: a result a few ULP outside the envelope fails and says so", "[harness][derived]") {
  FunctionSpec spec = library_registry().get("smoothpulse");
  spec.error_tolerance = Tolerance::derived();
  InputOptions options;
  options.random = 2000;
  const InputSet inputs = make_inputs(spec, options);
  const Envelope envelope = derive_envelope(spec, inputs);
  const auto reference = evaluate(spec, Backend::Cpu64, inputs, nullptr);
  std::vector<double> off = evaluate(spec, Backend::Cpu32, inputs, nullptr);
  size_t moved = 0;
  for (size_t i = 0; i < off.size(); ++i) {
    // 4 ULP below the envelope, staying inside the documented range [0, 1].
    if (inputs.kinds[i] == SampleKind::Extreme || !(envelope.lo[i] > 0.1)) continue;
    off[i] = envelope.lo[i] - 4 * (float(envelope.lo[i]) - std::nextafter(float(envelope.lo[i]), 0.0f));
    ++moved;
  }
  REQUIRE(moved > 100);
  const ErrorStats s = compare_derived(spec, inputs, off, reference, envelope);
  INFO(s.worst_reason);
  CHECK_FALSE(s.pass);
  CHECK(s.outside_envelope == moved);
  CHECK(s.worst_reason.find("outside the GLSL precision envelope") != std::string::npos);
  CHECK(s.max_tolerance_ratio > 1);
}

TEST_CASE("derived: the widest envelope names the allowance that makes it", "[harness][derived]") {
  InputOptions options;
  options.random = 500;
  const auto cause = [&](const std::string& name) {
    FunctionSpec spec = library_registry().get(name);
    spec.error_tolerance = Tolerance::derived();
    const InputSet inputs = make_inputs(spec, options);
    const auto reference = evaluate(spec, Backend::Cpu64, inputs, nullptr);
    const ErrorStats s = compare_derived(spec, inputs, evaluate(spec, Backend::Cpu32, inputs, nullptr), reference,
                                         derive_envelope(spec, inputs));
    INFO(name << ": " << s.derived_widest_cause);
    REQUIRE_FALSE(s.derived_widest_shares.empty());
    for (const auto& [what, share] : s.derived_widest_shares) CHECK((share > 0 && share <= 1));
    return s;
  };
  // equirectToDir's direction is cos and sin of the angles: their assumed 2^-11 is nearly all of it.
  const ErrorStats trig = cause("equirectToDir");
  CHECK(trig.derived_widest_shares.front().first.find("sin/cos") != std::string::npos);
  CHECK(trig.derived_widest_shares.front().second > 0.9);
  CHECK(trig.derived_widest_cause.find("sin/cos") == 0);
  // smoothpulse is + - * and smoothstep's division: neither sine nor atan has a part in it.
  const ErrorStats plain = cause("smoothpulse");
  for (const auto& [what, share] : plain.derived_widest_shares) {
    CHECK(what.find("sin/cos") == std::string::npos);
    CHECK(what.find("atan") == std::string::npos);
  }
}

TEST_CASE("derived: a hand tolerance is measured against the envelope's reach", "[harness][derived]") {
  FunctionSpec spec = library_registry().get("smoothpulse");
  InputOptions options;
  options.random = 2000;
  const InputSet inputs = make_inputs(spec, options);
  const Envelope envelope = derive_envelope(spec, inputs);
  const auto reference = evaluate(spec, Backend::Cpu64, inputs, nullptr);
  // The farthest reach from cpu64 over the checked decided samples, computed here directly.
  double reach = 0;
  for (size_t i = 0; i < inputs.size(); ++i)
    if (inputs.kinds[i] != SampleKind::Extreme && envelope.flags[i] == 0)
      reach = std::max({reach, envelope.hi[i] - reference[i], reference[i] - envelope.lo[i]});
  REQUIRE(reach > 0);
  const double abs = 1e-6;
  CHECK(envelope_over_hand(spec, inputs, reference, envelope, Tolerance::absolute(abs, "test")) ==
        Approx(reach / abs).epsilon(1e-12));
  // smoothpulse's own abs 3e-6 is looser than the envelope, a bound of 1e-9 far tighter.
  CHECK(envelope_over_hand(spec, inputs, reference, envelope, spec.error_tolerance) < 1);
  CHECK(envelope_over_hand(spec, inputs, reference, envelope, Tolerance::absolute(1e-9, "test")) > 100);
  // A tolerance with no bound has nothing to measure.
  CHECK(envelope_over_hand(spec, inputs, reference, envelope, Tolerance::derived()) == -1);
}

TEST_CASE("derived: the whole library passes on gl and gl-frag", "[harness][derived][gpu]") {
  const std::vector<FunctionSpec> specs = library_with_derived();
  std::vector<const FunctionSpec*> functions;
  for (const FunctionSpec& spec : specs) functions.push_back(&spec);
  ShaderLibrary library;
  GpuRunner gpu(shared_headless_context(), library);
  CheckOptions options;
  options.inputs.random = kSamples;
  options.inputs.grid = 512;
  options.backends = {Backend::Gl, Backend::GlFrag};
  const auto rows = check(functions, options, &gpu);
  REQUIRE(rows.size() == 2 * specs.size());
  for (const auto& row : rows) {
    INFO(row.function << " on " << backend_name(row.backend) << ": " << row.stats.worst_reason << " at "
                      << row.worst_input);
    CHECK(row.stats.pass);
    CHECK(row.stats.derived);
    CHECK(row.stats.outside_envelope == 0);
  }
}

TEST_CASE("derived: pi written 3.1416 in the GLSL fails the envelope and passes a loose hand tolerance",
          "[harness][derived][gpu]") {
  ShaderLibrary library;
  library.add_directory(CRIMINOWL_SOURCE_DIR "/tests/data/glsl");
  GpuRunner gpu(shared_headless_context(), library);
  CheckOptions options;
  options.inputs.random = 10000;
  options.backends = {Backend::Gl, Backend::GlFrag};
  // 3.1416 / pi - 1 = 2.3e-6: inside rel 1e-4, about 40 ULP outside half an ULP.
  Registry loose;
  loose.add(pi_scale(Tolerance{0, 0, 1e-4, "a hand tolerance of rel 1e-4"}));
  for (const auto& row : check(loose.all(), options, &gpu)) {
    INFO(format_table({row}));
    CHECK(row.stats.pass);
    CHECK(row.stats.max_rel == Approx(3.1416 / criminowl::kPi - 1).epsilon(0.05));
  }
  Registry derived;
  derived.add(pi_scale(Tolerance::derived()));
  for (const auto& row : check(derived.all(), options, &gpu)) {
    INFO(format_table({row}));
    CHECK_FALSE(row.stats.pass);
    CHECK(row.stats.outside_envelope >= options.inputs.random);
    CHECK(row.stats.worst_reason.find("outside the GLSL precision envelope") != std::string::npos);
    // The envelope of one product is the two floats around it: at most 1 ULP wide.
    CHECK(row.stats.derived_max_width_ulp <= 1.0);
  }
}
