// The vk-f16 backend: the library rewritten in float16_t (harness/core/half_glsl.hpp) and run on
// the Vulkan device (lavapipe in CI: shaderFloat16, so these tests never skip), next to cpu16, the
// mirror in criminowl::half. The two are independent implementations of the same half arithmetic:
// where they agree, the half verdicts of the datasheet are the function's, not one path's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/vk_context.hpp"

using namespace criminowl::harness;
using Catch::Matchers::Contains;

namespace {

// Largest |cpu16 - vk-f16| over the random and grid samples where both are finite, and the count
// of samples where exactly one is NaN or Inf.
struct PathDifference {
  double max_abs = 0;
  size_t one_nonfinite = 0;
};

PathDifference half_paths(const FunctionSpec& spec, GpuRunner& gpu, size_t random) {
  InputOptions options;
  options.random = random;
  options.grid = 256;
  options.extremes = false;
  const InputSet inputs = half_inputs(spec, make_inputs(spec, options));
  const auto mirror = evaluate(spec, Backend::Cpu16, inputs, nullptr);
  const auto shader = evaluate(spec, Backend::VkF16, inputs, &gpu);
  PathDifference d;
  for (size_t i = 0; i < mirror.size(); ++i) {
    const bool a = std::isfinite(mirror[i]), b = std::isfinite(shader[i]);
    if (a != b) ++d.one_nonfinite;
    if (a && b) d.max_abs = std::max(d.max_abs, std::fabs(mirror[i] - shader[i]));
  }
  return d;
}

}  // namespace

TEST_CASE("vk-f16: the device has shaderFloat16, and every library function runs in float16_t", "[vk]") {
  REQUIRE(shared_vulkan_device().info().float16);
  const ShaderLibrary library;
  GpuRunner gpu(library);
  CheckOptions options;
  options.inputs.random = 2000;
  options.inputs.grid = 256;
  options.backends = {Backend::VkF16};
  for (const FunctionSpec* spec : library_registry().all()) {
    const auto rows = check({spec}, options, &gpu);
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].backend == Backend::VkF16);
    CHECK_THAT(rows[0].tolerance, Contains("half: "));
    CHECK(rows[0].stats.checked > 0);
  }
}

TEST_CASE("vk-f16: the half-safe guards hold on the GPU as in the mirror", "[vk]") {
  const ShaderLibrary library;
  GpuRunner gpu(library);
  const auto one = [&](const char* name, std::initializer_list<double> v, Backend b) {
    const FunctionSpec& spec = *library_registry().find(name);
    InputSet in;
    in.components = spec.input_components();
    const std::vector<double> values(v);
    in.add(values.data(), SampleKind::Grid);
    return evaluate(spec, b, in, b == Backend::VkF16 ? &gpu : nullptr);
  };
  for (const Backend b : {Backend::Cpu16, Backend::VkF16}) {
    INFO(backend_name(b));
    // Equal edges: a step at edge0 (float's FLT_MIN floor would be 0 in half: 0 / 0).
    CHECK(one("safesmoothstep", {-4, -4, -4}, b)[0] == 1.0);
    CHECK(one("safesmoothstep", {-4, -4, -5}, b)[0] == 0.0);
    // 2^EV past half's range saturates at 65504 instead of overflowing.
    const auto exposed = one("exposeEV", {-10000, 10000, 0, 16}, b);
    CHECK(exposed[0] == -65504.0);
    CHECK(exposed[1] == 65504.0);
    CHECK(exposed[2] == 0.0);
    // The Hammersley point past half's 65504: finite, in [0, 1).
    const auto point = one("hammersley", {65535, 65536}, b);
    CHECK(point[0] >= 0.0);
    CHECK(point[0] < 1.0);
    CHECK(point[1] >= 0.0);
    CHECK(point[1] < 1.0);
    // Negative lattice cells hash as the float noise's do: the half noise at a cell centre is
    // within half's arithmetic of the float noise there (a wrong cell is off by ~1).
    const FunctionSpec& noise = *library_registry().find("gradientnoise");
    InputSet cells;
    cells.components = 3;
    for (int k = 0; k < 64; ++k) {
      const double p[3] = {-40.5 + k, 17.25 - 0.5 * k, -3.75 - k};
      cells.add(p, SampleKind::Grid);
    }
    const auto half = evaluate(noise, b, cells, b == Backend::VkF16 ? &gpu : nullptr);
    const auto exact = evaluate(noise, Backend::Cpu64, cells, nullptr);
    // 2^-6: the fade polynomial and the trilinear blend, about ten half operations each rounded
    // by 2^-12 on values up to 2, then the 0.964 scale; far below the ~1 of a wrong cell.
    constexpr double kHalfNoiseArithmetic = 1.0 / 64.0;
    for (size_t i = 0; i < exact.size(); ++i) CHECK(std::fabs(half[i] - exact[i]) < kHalfNoiseArithmetic);
  }
}

TEST_CASE("vk-f16: the GLSL in float16_t and the mirror in half agree", "[vk]") {
  const ShaderLibrary library;
  GpuRunner gpu(library);
  // Functions whose result has a slope of at most a few in each input: one half rounding (2^-11
  // relative) on either side, and transcendental functions that the GPU and the mirror each
  // compute in float and round, differ by a few half ULP of values up to 1. 4 ULP of 1 in half:
  // 2^-8. (The steep patterns amplify one ULP of phase by 1/fuzz: they are compared in the
  // datasheet, not held here.)
  constexpr double kHalfPathAgreement = 1.0 / 256.0;
  for (const char* name : {"safesmoothstep", "safenormalize", "F_Schlick", "tonemapACES", "linearToSrgb",
                           "srgbToLinear", "radicalInverse", "hammersley", "gradientnoise", "morphBlend"}) {
    const PathDifference d = half_paths(*library_registry().find(name), gpu, 20000);
    INFO(name << ": max |cpu16 - vk-f16| " << d.max_abs << ", " << d.one_nonfinite << " one-sided NaN/Inf");
    CHECK(d.max_abs <= kHalfPathAgreement);
    CHECK(d.one_nonfinite == 0);
  }
}
