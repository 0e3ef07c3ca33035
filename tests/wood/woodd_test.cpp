// woodd: the wood's height with its analytic gradient (glsl/criminowl/wood/woodd.glsl).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "criminowl/wood/wood.hpp"
#include "criminowl/wood/woodd.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"
#include "tests/support/pattern_support.hpp"

namespace {

using namespace criminowl;
using criminowl::test::kSeed;
using criminowl::test::uniform;
using namespace criminowl::harness;

constexpr int kTrials = 20000;
constexpr double kBox = 2;  // the owl's rest positions, as the registered wood functions

// The height's central differences in double with step h and 2h. The layers are smooth except at
// turbulence's creases (an octave's zero surface), the brush's clamp at 1 and the height's clamp:
// where the two steps disagree by more than their truncation allows, a kink lies within 2h and
// the point is left out (Richardson's consistency test); elsewhere both agree with the analytic
// gradient. The finest frequency of the default layers is 24 * 2^3 = 192 (scratches, 4 octaves):
// h = 1e-6 is 1.9e-4 of its cell, truncation (h f)^2 / 6 * 400 * f * (ramp slope 15) ~ 7e-5;
// cancellation 2 DBL_EPSILON / h = 4.4e-10.
constexpr double kStep = 1e-6;
constexpr double kCentralAbs = 2e-3;

glm::dvec3 central(const WoodParams& w, glm::dvec3 p, double h) {
  glm::dvec3 g;
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 d(0.0);
    d[k] = h;
    g[k] = (wood(p + d, w).w - wood(p - d, w).w) / (2 * h);
  }
  return g;
}

// Every layer alone, and all five: the gradient of each layer is tested through the height.
std::vector<WoodParams> layer_sets() {
  std::vector<WoodParams> sets{woodDefaults()};
  for (int only = 0; only < 5; ++only) {
    WoodParams w = woodDefaults();
    float* flags[5] = {&w.baseEnabled, &w.brushEnabled, &w.scratchEnabled, &w.veinEnabled, &w.chipEnabled};
    for (int k = 0; k < 5; ++k) *flags[k] = k == only || (only == 1 && k == 0) ? 1.0f : 0.0f;  // brush reads the base
    sets.push_back(w);
  }
  return sets;
}

}  // namespace

TEMPLATE_TEST_CASE("woodd: the height and the albedo are wood's bit for bit, each layer alone and all five",
                   "[wood][woodd]", float, double) {
  using T = TestType;
  std::mt19937_64 rng(kSeed);
  for (const WoodParams& w : layer_sets())
    for (int i = 0; i < kTrials; ++i) {
      const glm::vec<3, T> p(T(uniform(rng, -kBox, kBox)), T(uniform(rng, -kBox, kBox)), T(uniform(rng, -kBox, kBox)));
      INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ")");
      glm::vec<3, T> albedo;
      const glm::vec<4, T> got = woodd(p, w, albedo), want = wood(p, w);
      REQUIRE(got.x == want.w);
      REQUIRE(albedo == glm::vec<3, T>(want));
    }
}

TEST_CASE("woodd: the gradient matches central differences of wood's height off its kinks", "[wood][woodd]") {
  std::mt19937_64 rng(kSeed + 1);
  for (const WoodParams& w : layer_sets()) {
    int tested = 0, kinks = 0;
    for (int i = 0; i < kTrials / 4; ++i) {
      const glm::dvec3 p(uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox));
      const glm::dvec3 a = central(w, p, kStep), b = central(w, p, 2 * kStep);
      if (glm::length(a - b) > kCentralAbs) {
        ++kinks;
        continue;
      }
      ++tested;
      const glm::dvec4 got = woodd(p, w);
      INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") analytic " << got.y << " " << got.z << " " << got.w
                 << " central " << a.x << " " << a.y << " " << a.z);
      REQUIRE(glm::length(glm::dvec3(got.y, got.z, got.w) - a) <= 2 * kCentralAbs);
    }
    INFO(kinks << " points next to a kink");
    CHECK(kinks < kTrials / 40);
    CHECK(tested > 0);
  }
}

TEST_CASE("woodd: gl and gl-frag match the float mirror", "[wood][woodd][gpu]") {
  // Against cpu32 rather than cpu64: float and double disagree on the sign of an octave's noise
  // next to its zero surface, where turbulence's gradient jumps; the GPU and the float mirror
  // take the same float operations, GLSL's 2.5 ULP division (the ramp slopes, the norms) against
  // 0.5: 4 ULP of slopes up to 15 per unit of fbm and gradients up to 3000 per unit of p, 5e-3.
  constexpr double kGpuVsFloatAbs = 5e-3;
  GpuRunner* gpu = criminowl::test::gpu_or_skip();
  if (!gpu) return;
  const FunctionSpec spec =
      define<glm::vec4(glm::vec3)>("wooddDefault", "criminowl/wood/woodd.glsl", {"p"}, [](auto p) {
        return criminowl::wooddDefault(p);
      }).domain({{-kBox, kBox}, {-kBox, kBox}, {-kBox, kBox}});
  std::mt19937_64 rng(kSeed + 2);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < kTrials; ++i)
    rows.push_back({uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox)});
  const InputSet inputs = criminowl::test::user_inputs(spec, rows);
  const std::vector<double> mirror = evaluate(spec, Backend::Cpu32, inputs, nullptr);
  for (Backend backend : {Backend::Gl, Backend::GlFrag}) {
    const std::vector<double> out = evaluate(spec, backend, inputs, gpu);
    double worst = 0;
    for (size_t k = 0; k < out.size(); ++k) worst = std::max(worst, std::fabs(out[k] - mirror[k]));
    INFO(backend_name(backend) << ": largest difference " << worst);
    CHECK(worst <= kGpuVsFloatAbs);
  }
}
