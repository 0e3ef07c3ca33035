// The tolerance's per-sample widening at decisions (Tolerance::widened, harness/core/registry.hpp),
// the per-component absolute bounds, and the widenings of turbulenced and the wood
// (harness/library/widening_noise.hpp, widening_wood.hpp): a jump is allowed only next to a
// decision, and the same jump away from every decision fails.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "criminowl/wood/woodd.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances_noise.hpp"
#include "harness/library/tolerances_wood.hpp"
#include "harness/library/widening_noise.hpp"
#include "harness/library/widening_wood.hpp"

using namespace criminowl::harness;

namespace {

// A step with a decision at 0: sign(x), held to 1e-6, widened by the jump 2 within kNear of 0.
constexpr double kNear = 1e-3;
FunctionSpec step_spec(bool widened) {
  Tolerance t = Tolerance::absolute(1e-6, "a step is exact off its decision");
  if (widened) t.widened([](const double* in, double* extra) { extra[0] = std::fabs(in[0]) <= kNear ? 2 : 0; });
  return define<float(float)>("step", "test/step.glsl", {"x"},
                              [](auto x) { return x > decltype(x)(0) ? decltype(x)(1) : decltype(x)(-1); })
      .domain({{-1, 1}})
      .tolerance(std::move(t));
}

InputSet samples(const std::vector<double>& xs) {
  InputSet inputs;
  inputs.components = 1;
  for (const double& x : xs) inputs.add(&x, SampleKind::Random);
  return inputs;
}

// Samples of a registered function over its domain, the extremes left out.
InputSet domain_samples(const FunctionSpec& spec, size_t random) {
  InputOptions options;
  options.random = random;
  options.grid = 0;
  options.extremes = false;
  return make_inputs(spec, options);
}

// turbulenced's octave terms w_i f_i sign(n_i) grad n_i / norm in double (noiseOctavesd's loop).
struct OctaveTerm {
  double n;
  glm::dvec3 term;
};
std::vector<OctaveTerm> turbulence_terms(const double* in) {
  const glm::dvec3 p(in[0], in[1], in[2]);
  const double n = std::clamp(in[3], 0.0, 12.0), l = std::clamp(in[4], 1.0, 16.0), g = std::clamp(in[5], 0.0, 1.0);
  std::vector<OctaveTerm> terms;
  double weights = 0, amplitude = 1, frequency = 1;
  for (int i = 0; i < 12 && double(i) < n; ++i) {
    const double w = amplitude * std::min(n - double(i), 1.0);
    const glm::dvec4 o = criminowl::gradientnoised(p * frequency + double(i) * criminowl::noiseOctaveOffset<double>());
    const double side = o.x > 0 ? 1 : o.x < 0 ? -1 : 0;
    terms.push_back({o.x, w * frequency * side * glm::dvec3(o.y, o.z, o.w)});
    weights += w;
    amplitude *= g;
    frequency *= l;
  }
  for (auto& t : terms) t.term /= std::max(weights, 1.0);
  return terms;
}

}  // namespace

TEST_CASE("widening: a flipped step passes next to its decision and fails away from it", "[harness][widening]") {
  const InputSet inputs = samples({-0.5, -1e-4, 1e-4, 0.5});
  const std::vector<double> reference = {-1, -1, 1, 1};
  const FunctionSpec widened = step_spec(true), plain = step_spec(false);
  CHECK_THAT(widened.error_tolerance.describe(), Catch::Contains("+ decisions"));

  SECTION("flipped next to 0: within the jump, and each such sample counted") {
    const std::vector<double> flipped = {-1, 1, -1, 1};
    const ErrorStats s = compare(widened, inputs, flipped, reference);
    CHECK(s.pass);
    CHECK(s.widening);
    CHECK(s.widened == 2);
    CHECK(s.widened_needed == 2);
    // The same results without the widening: the flips are over the plain bound.
    const ErrorStats without = compare(plain, inputs, flipped, reference);
    CHECK_FALSE(without.pass);
    CHECK(without.over_tolerance == 2);
    CHECK_FALSE(without.widening);
  }
  SECTION("flipped away from 0: over tolerance, though other samples are widened") {
    const std::vector<double> flipped = {-1, -1, 1, -1};
    const ErrorStats s = compare(widened, inputs, flipped, reference);
    CHECK_FALSE(s.pass);
    CHECK(s.over_tolerance == 1);
    CHECK(s.widened == 2);
    CHECK(s.widened_needed == 0);
    REQUIRE(s.worst);
    CHECK(*s.worst == 3);
  }
  SECTION("the widening is the jump, not more: off by more than 2 next to 0 fails") {
    const std::vector<double> far = {-1, 1.5, 1, 1};
    CHECK_FALSE(compare(widened, inputs, far, reference).pass);
  }
  SECTION("check counts them on every backend, and the table and CSV show them") {
    CheckOptions options;
    options.inputs.random = 4000;
    options.backends = {Backend::Cpu64, Backend::Cpu32};
    const auto rows = check({&widened}, options, nullptr);
    REQUIRE(rows.size() == 2);
    for (const auto& row : rows) {
      CHECK(row.stats.widening);
      CHECK(row.stats.pass);
      // kNear is 1e-3 of the domain's width 2: about 4 of the 4000 random samples, and the grid's.
      CHECK(row.stats.widened < 40);
    }
    CHECK_THAT(format_table(rows), Catch::Contains("widened (needed)"));
    CHECK_THAT(format_csv(rows), Catch::Contains("widened,widened_needed"));
  }
}

TEST_CASE("widening: abs_each bounds each component with its own bound", "[harness][widening]") {
  const FunctionSpec spec =
      define<glm::vec2(float)>("pair", "test/pair.glsl", {"x"},
                               [](auto x) { return glm::vec<2, decltype(x)>(x, decltype(x)(1000) * x); })
          .domain({{-1, 1}})
          .tolerance(Tolerance::absolute_each({1e-6, 1e-3}, "the value, and its scaled copy"));
  CHECK(spec.error_tolerance.describe() == "abs 1e-06/0.001");
  const InputSet inputs = samples({0.5});
  const std::vector<double> reference = {0.5, 500};
  CHECK(compare(spec, inputs, {0.5, 500.0009}, reference).pass);
  CHECK_FALSE(compare(spec, inputs, {0.5 + 1e-5, 500}, reference).pass);  // component 0 holds 1e-6
  FunctionSpec wrong = spec;
  wrong.error_tolerance.abs_each = {1e-6, 1e-3, 1};
  Registry registry;
  CHECK_THROWS_WITH(registry.add(wrong), Catch::Contains("3 absolute bounds for 2 result components"));
}

TEST_CASE("turbulenced: the widening is the jump of the octaves near 0, and only of those", "[harness][widening]") {
  const FunctionSpec& spec = library_registry().get("turbulenced");
  REQUIRE(spec.error_tolerance.widening);
  const InputSet inputs = domain_samples(spec, 100000);
  const std::vector<double> extra = widen(spec, spec.error_tolerance, inputs);
  // On this domain an octave's band is under 4e-3 (kNoiseSlope times 3 axes times the coordinate's
  // roundings, (i + 3) 2^-23 of up to 256 cells, plus the offsets', and the noise's own 4e-5).
  constexpr double kBandCeiling = 4e-3;
  size_t widened = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const auto terms = turbulence_terms(inputs.sample(i));
    double nearest = INFINITY;
    glm::dvec3 jumps(0.0);
    for (const auto& t : terms) {
      nearest = std::min(nearest, std::fabs(t.n));
      if (std::fabs(t.n) <= kBandCeiling) jumps += 2.0 * glm::abs(t.term);
    }
    const double* e = &extra[i * 4];
    CHECK(e[0] == 0);  // the value's kink adds nothing
    if (e[1] == 0 && e[2] == 0 && e[3] == 0) continue;
    ++widened;
    INFO(format_input(spec, inputs.sample(i)));
    CHECK(nearest <= kBandCeiling);
    // Each extra is the jumps of (some of) the octaves near 0, and never more than all of theirs.
    for (int k = 0; k < 3; ++k) CHECK(e[k + 1] <= jumps[k] * (1 + 1e-12));
  }
  // Few samples are near a decision: under 2% (0.7% measured).
  CHECK(widened > 0);
  CHECK(widened < inputs.size() / 50);
}

TEST_CASE("turbulenced: the float mirror needs the widening, and a flipped octave away from 0 fails",
          "[harness][widening]") {
  const FunctionSpec& spec = library_registry().get("turbulenced");
  const double bound = spec.error_tolerance.abs_bound(1);
  const InputSet inputs = domain_samples(spec, 200000);
  const std::vector<double> reference = evaluate(spec, Backend::Cpu64, inputs, nullptr);
  const std::vector<double> extra = widen(spec, spec.error_tolerance, inputs);

  // cpu32: the samples over the plain bound exist (a sign flipped next to an octave's zero
  // surface), and every one is widened, so the check passes.
  const ErrorStats s = compare(spec, inputs, evaluate(spec, Backend::Cpu32, inputs, nullptr), reference);
  CHECK(s.pass);
  CHECK(s.widened_needed > 0);
  CHECK(s.max_abs > bound);

  // The reference with one octave's sign flipped, at samples whose jump passes the plain bound:
  // where that octave is near 0 (widened) it passes; where no octave is (not widened) it fails.
  std::vector<double> near = reference, away = reference;
  size_t flipped_near = 0, flipped_away = 0;
  InputSet near_inputs, away_inputs;
  near_inputs.components = away_inputs.components = inputs.components;
  std::vector<double> near_reference, away_reference, near_out, away_out;
  for (size_t i = 0; i < inputs.size() && (flipped_near < 20 || flipped_away < 200); ++i) {
    const bool widened = extra[i * 4 + 1] > 0 || extra[i * 4 + 2] > 0 || extra[i * 4 + 3] > 0;
    for (const auto& t : turbulence_terms(inputs.sample(i))) {
      // A jump of 2 |term| past twice the plain bound on some axis; next to a decision, the octave
      // there (every octave's band is at least the noise's own error, kGradientnoisedAbs).
      if (std::max({std::fabs(t.term.x), std::fabs(t.term.y), std::fabs(t.term.z)}) <= bound) continue;
      if (widened && std::fabs(t.n) > tol::kGradientnoisedAbs) continue;
      InputSet& in = widened ? near_inputs : away_inputs;
      std::vector<double>& ref = widened ? near_reference : away_reference;
      std::vector<double>& out = widened ? near_out : away_out;
      in.add(inputs.sample(i), SampleKind::Random);
      for (int c = 0; c < 4; ++c) ref.push_back(reference[i * 4 + c]);
      out.push_back(reference[i * 4]);
      for (int k = 0; k < 3; ++k) out.push_back(reference[i * 4 + 1 + k] - 2 * t.term[k]);
      ++(widened ? flipped_near : flipped_away);
      break;
    }
  }
  REQUIRE(flipped_near > 0);
  REQUIRE(flipped_away >= 200);
  const ErrorStats at_decisions = compare(spec, near_inputs, near_out, near_reference);
  INFO("flipped next to a decision: " << flipped_near << ", worst " << at_decisions.worst_reason);
  CHECK(at_decisions.pass);
  CHECK(at_decisions.widened == flipped_near);
  const ErrorStats off_decisions = compare(spec, away_inputs, away_out, away_reference);
  CHECK_FALSE(off_decisions.pass);
  CHECK(off_decisions.over_tolerance >= flipped_away);  // each flip, in at least one component
  CHECK(off_decisions.widened == 0);
}

TEST_CASE("woodd: the brush's widening covers its clamp, and nothing far from its decisions", "[harness][widening]") {
  using criminowl::WoodParams;
  WoodParams w = criminowl::woodDefaults();
  const glm::dvec3 p(0.3, -0.7, 1.1);
  const glm::dvec4 base = criminowl::woodBased(p, w);
  // The marks at p (strength 1, lightness 1: raw = marks, unclamped), then a strength that puts
  // raw = k l marks at 1 for l = 0.4, and at 0.5 for l = 0.2.
  w.brushStrength = 1;
  const double marks = criminowl::woodBrushd(p, w, glm::dvec4(1, 0, 0, 0)).x;
  REQUIRE(marks > 0.01);
  w.brushStrength = float(2.5 / marks);
  const auto with_raw = [&](double raw) { return glm::dvec4(raw / (w.brushStrength * marks), base.y, base.z, base.w); };
  const glm::dvec4 below = criminowl::woodBrushd(p, w, with_raw(1 - 1e-6));  // unclamped, just below 1
  const glm::dvec3 at_clamp = widening::brush_widening(p, w, with_raw(1));
  const glm::dvec3 inside = widening::brush_widening(p, w, with_raw(0.5));
  for (int k = 0; k < 3; ++k) {
    CHECK(below[k + 1] != 0);
    CHECK(at_clamp[k] >= std::fabs(below[k + 1]));  // the whole gradient, on either side of the clamp
    CHECK(inside[k] == 0);                          // no octave's noise near 0 at this p, the lightness 0.2, raw 0.5
  }
}

TEST_CASE("woodd: the float mirror's jumps are all widened, and a gradient off by twice its bound fails",
          "[harness][widening]") {
  for (const char* name : {"woodBrushdDefault", "wooddDefault"}) {
    INFO(name);
    const FunctionSpec& spec = library_registry().get(name);
    REQUIRE(spec.error_tolerance.widening);
    const InputSet inputs = domain_samples(spec, 100000);
    const std::vector<double> reference = evaluate(spec, Backend::Cpu64, inputs, nullptr);
    const ErrorStats s = compare(spec, inputs, evaluate(spec, Backend::Cpu32, inputs, nullptr), reference);
    CHECK(s.pass);
    CHECK(s.widened > 0);
    CHECK(s.widened < inputs.size() / 25);  // 1.8% measured
    // Away from the decisions every gradient component is held to its plain bound.
    const std::vector<double> extra = widen(spec, spec.error_tolerance, inputs);
    std::vector<double> off = reference;
    size_t moved = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
      if (extra[i * 4 + 1] > 0 || extra[i * 4 + 2] > 0 || extra[i * 4 + 3] > 0) continue;
      off[i * 4 + 1] += 2 * spec.error_tolerance.abs_bound(1);
      ++moved;
    }
    const ErrorStats wrong = compare(spec, inputs, off, reference);
    CHECK_FALSE(wrong.pass);
    CHECK(wrong.over_tolerance == moved);
  }
}
