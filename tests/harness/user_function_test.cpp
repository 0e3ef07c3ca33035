// The README's worked example (examples/downstream/, which CI also builds against an installed
// criminowl): a user's GLSL function and its C++ mirror, registered and checked on all four backends.
#include <catch2/catch.hpp>

#include <iostream>

#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/shader.hpp"
#include "examples/downstream/include/user/register_vignette.hpp"

using namespace criminowl::harness;

namespace {
// How far off the wrong mirrors below are where the vignette is partly open: 100 times the hand
// tolerance of 1e-5 (a namespace constant: a generic lambda uses it).
constexpr double kWrongMirrorBias = 1e-3;

// `spec` checked on gl and gl-frag with the example's GLSL, 20000 random samples.
std::vector<CheckRow> check_on_gl_paths(const FunctionSpec& spec) {
  Registry registry;
  registry.add(spec);
  ShaderLibrary library;
  library.add_directory(CRIMINOWL_SOURCE_DIR "/examples/downstream/glsl");
  GpuRunner gpu(shared_headless_context(), library);
  CheckOptions options;
  options.inputs.random = 20000;
  options.backends = {Backend::Gl, Backend::GlFrag};
  return check(registry.all(), options, &gpu);
}
}  // namespace

TEST_CASE("user function: the README example passes on every backend", "[harness][user][gpu]") {
  // --- README example begins ---
  Registry registry;
  registry.add(vignette_spec());
  ShaderLibrary library;                                                    // criminowl's glsl/ ...
  library.add_directory(CRIMINOWL_SOURCE_DIR "/examples/downstream/glsl");  // ... and yours
  GpuRunner gpu(shared_headless_context(), library);
  CheckOptions options;
  options.inputs.random = 100000;
  const auto rows = check(registry.all(), options, &gpu);
  std::cout << format_table(rows);
  // --- README example ends ---
  REQUIRE(rows.size() == 4);
  for (const auto& row : rows) {
    INFO(format_table(rows));
    CHECK(row.stats.pass);
    CHECK(row.stats.checked >= options.inputs.random);
  }
}

TEST_CASE("user function: a mirror that disagrees with its GLSL fails the check", "[harness][user][gpu]") {
  // The same GLSL with a mirror that is off by 1e-3 where the vignette is partly open: the engine
  // must see it on both GPU backends, and cpu32 (same wrong mirror in float) must still agree.
  FunctionSpec wrong = vignette_spec();
  // A hand tolerance: the example's own, Tolerance::derived(), judges by the envelope of the
  // mirror on the bound type, which this wrong cpu64 leaves alone (the next test changes both).
  wrong.error_tolerance = Tolerance::absolute(1e-5, "the vignette's hand tolerance");
  wrong.cpu64 = [](const double* in, double* out) {
    const double v = user::vignette(glm::dvec2(in[0], in[1]), in[2], in[3]);
    out[0] = v > 0 && v < 1 ? v - kWrongMirrorBias : v;
  };
  const auto rows = check_on_gl_paths(wrong);
  REQUIRE(rows.size() == 2);
  for (const auto& row : rows) {
    INFO(format_table(rows));
    CHECK_FALSE(row.stats.pass);
    CHECK(row.stats.over_tolerance > 0);
    CHECK(row.stats.max_abs == Approx(kWrongMirrorBias).epsilon(0.01));
    CHECK(row.worst_input.find("uv.x=") != std::string::npos);
  }
}

TEST_CASE("user function: a mirror that disagrees with its GLSL falls outside the derived envelope",
          "[harness][user][gpu]") {
  // The whole mirror off by 1e-3 where the vignette is partly open, on every scalar it is
  // instantiated for: the envelope derived from it no longer holds the GPU's results.
  FunctionSpec wrong =
      define<float(glm::vec2, float, float)>("vignette", "user/vignette.glsl", {"uv", "radius", "softness"},
                                             [](auto uv, auto radius, auto softness) {
                                               using T = decltype(radius);
                                               const T v = user::vignette(uv, radius, softness);
                                               return v > T(0) && v < T(1) ? v - T(kWrongMirrorBias) : v;
                                             })
          .domain({{0, 1}, {0, 1}, {0.3, 0.7}, {0.05, 0.5}})
          .generic_extremes(false)
          .tolerance(Tolerance::derived());
  const auto rows = check_on_gl_paths(wrong);
  REQUIRE(rows.size() == 2);
  for (const auto& row : rows) {
    INFO(format_table(rows));
    CHECK_FALSE(row.stats.pass);
    CHECK(row.stats.outside_envelope > 0);
    CHECK(row.stats.worst_reason.find("outside the GLSL precision envelope") != std::string::npos);
  }
}
