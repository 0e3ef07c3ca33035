// gradientnoised: gradientnoise with its analytic gradient (glsl/criminowl/noise/gradientnoised.glsl).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "criminowl/noise/gradientnoise.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"
#include "tests/support/pattern_support.hpp"

namespace {

using criminowl::gradientnoise;
using criminowl::gradientnoised;
using criminowl::test::kSeed;
using criminowl::test::uniform;
using criminowl::test::wild;
using namespace criminowl::harness;

constexpr int kTrials = 200000;

// Central differences of the double mirror's value, step kStep: the truncation is h^2 / 6 times the
// third derivative. The quintic fade's third derivative is at most 60 (at the faces), its first and
// second 1.875 and 5.77; with corner values |g.d| <= 2, differences <= 4 and unit gradients, each
// third partial is at most about 60 * 4 + 3 * 5.77 * 2 * 1.875... < 400 times the scale, so
// h^2 / 6 * 400 = 6.7e-9 at h = 1e-5; the cancellation adds 2 DBL_EPSILON / h = 4.4e-11.
constexpr double kStep = 1e-5;
constexpr double kCentralAbs = 1e-8;

glm::dvec3 central(glm::dvec3 p, double h) {
  glm::dvec3 g;
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 d(0.0);
    d[k] = h;
    g[k] = (gradientnoise(p + d) - gradientnoise(p - d)) / (2 * h);
  }
  return g;
}

}  // namespace

TEMPLATE_TEST_CASE("gradientnoised: the value is gradientnoise's bit for bit", "[noise][gradientnoised]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < kTrials; ++i) {
    const glm::vec<3, T> p(T(wild(rng)), T(wild(rng)), T(wild(rng)));
    INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ")");
    REQUIRE(gradientnoised(p).x == gradientnoise(p));
  }
}

TEST_CASE("gradientnoised: the gradient matches central differences of the double value", "[noise][gradientnoised]") {
  std::mt19937_64 rng(kSeed + 1);
  for (int i = 0; i < kTrials / 4; ++i) {
    // Half the points near a cell face (f within 1e-3 of 0 or 1), where the fade's derivative
    // vanishes and the next cell takes over: the gradient is continuous there.
    glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    if (i % 2 == 0) p.y = std::round(p.y) + uniform(rng, -1e-3, 1e-3);
    const glm::dvec3 got(gradientnoised(p).y, gradientnoised(p).z, gradientnoised(p).w);
    const glm::dvec3 want = central(p, kStep);
    INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") analytic " << got.x << " " << got.y << " " << got.z
               << " central " << want.x << " " << want.y << " " << want.z);
    REQUIRE(std::fabs(got.x - want.x) <= kCentralAbs);
    REQUIRE(std::fabs(got.y - want.y) <= kCentralAbs);
    REQUIRE(std::fabs(got.z - want.z) <= kCentralAbs);
  }
}

TEST_CASE("gradientnoised: the slope is at most 3.615 per axis and the curvature at most kNoiseCurvature",
          "[noise][gradientnoised]") {
  // The bounds the noise's doc block and fbmd's tolerance rely on: |dn/dx_k| <= 3.75 * 0.964, and
  // every second partial (by central differences of the analytic gradient) within 40 per cell^2.
  constexpr double kSlope = 3.75 * 0.964, kNoiseCurvature = 40, h = 1e-6;
  std::mt19937_64 rng(kSeed + 2);
  double slope = 0, curvature = 0;
  for (int i = 0; i < kTrials / 4; ++i) {
    const glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    const glm::dvec4 n = gradientnoised(p);
    slope = std::max({slope, std::fabs(n.y), std::fabs(n.z), std::fabs(n.w)});
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 d(0.0);
      d[k] = h;
      const glm::dvec4 a = gradientnoised(p + d), b = gradientnoised(p - d);
      for (int j = 1; j < 4; ++j) curvature = std::max(curvature, std::fabs(a[j] - b[j]) / (2 * h));
    }
  }
  INFO("largest slope " << slope << ", largest second partial " << curvature);
  CHECK(slope <= kSlope);
  CHECK(curvature <= kNoiseCurvature);
  // Not a vacuous bound: the measured extremes come within a factor of 2 of both.
  CHECK(slope >= kSlope / 2);
  CHECK(curvature >= kNoiseCurvature / 4);
}

TEST_CASE("gradientnoised: at a lattice point the value is 0 and the gradient is the corner's gradient, scaled",
          "[noise][gradientnoised]") {
  // f = 0 puts weight 1 on corner 000 and the fade's derivative is 0: the gradient is 0.964 g_000,
  // two components +-0.964 and one 0.
  for (const glm::dvec3 p : {glm::dvec3(3, -7, 12), glm::dvec3(0, 0, 0), glm::dvec3(-100, 41, 7)}) {
    const glm::dvec4 n = gradientnoised(p);
    CHECK(n.x == 0);
    int zeros = 0, units = 0;
    for (int j = 1; j < 4; ++j) {
      zeros += n[j] == 0;
      units += std::fabs(n[j]) == double(0.964f);
    }
    CHECK(zeros == 1);
    CHECK(units == 2);
  }
}

TEST_CASE("gradientnoised: the GPU's value is gradientnoise's on gl and gl-frag, and check passes",
          "[noise][gradientnoised][gpu]") {
  GpuRunner* gpu = criminowl::test::gpu_or_skip();
  if (!gpu) return;
  const FunctionSpec& with = library_registry().get("gradientnoised");
  const FunctionSpec& plain = library_registry().get("gradientnoise");
  std::mt19937_64 rng(kSeed + 3);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 20000; ++i) rows.push_back({uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64)});
  const InputSet inputs = criminowl::test::user_inputs(plain, rows);
  for (Backend backend : {Backend::Gl, Backend::GlFrag}) {
    const std::vector<double> a = evaluate(with, backend, inputs, gpu), b = evaluate(plain, backend, inputs, gpu);
    size_t differ = 0;
    for (size_t i = 0; i < inputs.size(); ++i) differ += a[4 * i] != b[i];
    INFO(backend_name(backend));
    CHECK(differ == 0);
  }
  criminowl::test::require_check_passes(with, *gpu);
}
