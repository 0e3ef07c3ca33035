// woodd: the wood's height with its analytic gradient (glsl/criminowl/wood/woodd.glsl).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <random>
#include <vector>

#include "criminowl/wood/wood.hpp"
#include "criminowl/pattern/filteredsmoothstep.hpp"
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

TEST_CASE("woodd: the height and every layer with its gradient pass check on gl and gl-frag", "[wood][woodd][gpu]") {
  // The registered wooddDefault and woodBasedDefault ... woodChipsdDefault, with their widening at
  // the brush's and the height's decisions (harness/library/widening_wood.hpp): under 4% of the
  // samples are widened (1.8% measured). A quarter of kScaleSamples: the wood is the library's
  // costliest function on llvmpipe.
  GpuRunner* gpu = criminowl::test::gpu_or_skip();
  if (!gpu) return;
  CheckOptions options;
  options.inputs.random = criminowl::test::kScaleSamples / 4;
  options.inputs.seed = kSeed;
  options.backends = {Backend::Cpu32, Backend::Gl, Backend::GlFrag};
  for (const char* name : {"wooddDefault", "woodBasedDefault", "woodBrushdDefault", "woodScratchesdDefault",
                           "woodVeinsdDefault", "woodChipsdDefault"}) {
    const std::vector<CheckRow> rows = check({&library_registry().get(name)}, options, gpu);
    INFO(format_table(rows));
    REQUIRE(rows.size() == 3);
    for (const auto& row : rows) {
      CHECK(row.stats.pass);
      CHECK(row.stats.widened < row.stats.checked / 25);
    }
  }
}

TEST_CASE("woodd: woodRampFiltered is the box-filtered ramp, its derivative and its mean squared slope",
          "[wood][woodd]") {
  // value: filteredsmoothstep; slope: d/dx of the box mean at a fixed width, (s(x + w/2) - s(x -
  // w/2)) / w, against central differences of filteredsmoothstep; slopeSquareMean: the box mean of
  // woodRampSlope^2, against a midpoint sum of 20000 panels (error O(1/n^2) on the smooth ramp, and
  // at most 2 panels' worth at its ends: 2 * 2.25 / 20000 relative to the ramp's peak 1.5/width).
  std::mt19937_64 rng(kSeed + 3);
  for (int i = 0; i < 2000; ++i) {
    const double e0 = uniform(rng, -1, 1), e1 = e0 + std::pow(10.0, uniform(rng, -2, 0.5));
    const double x = uniform(rng, e0 - 1, e1 + 1), w = std::pow(10.0, uniform(rng, -2.5, 0.5)) * (e1 - e0);
    double slope, square;
    const double value = woodRampFiltered(e0, e1, x, w, slope, square);
    INFO("edges " << e0 << " " << e1 << " x " << x << " width " << w);
    REQUIRE(value == filteredsmoothstep(e0, e1, x, w));
    const double h = 1e-6 * (e1 - e0);
    const double numeric = (filteredsmoothstep(e0, e1, x + h, w) - filteredsmoothstep(e0, e1, x - h, w)) / (2 * h);
    REQUIRE(std::fabs(slope - numeric) <= 1e-6 * 1.5 / (e1 - e0));
    const int n = 20000;
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double r = woodRampSlope(e0, e1, x - 0.5 * w + (k + 0.5) * w / n);
      sum += r * r;
    }
    const double peak = 1.5 / (e1 - e0);
    REQUIRE(std::fabs(square - sum / n) <= 1e-3 * peak * peak);
  }
}

TEST_CASE("woodd: under a footprint, the base layer's gradient is its filtered height's", "[wood][woodd]") {
  // At a fixed footprint the fades are constants, and so would be the ramps' box widths if they
  // were the pixel's alone; they are footprint |grad n|, which moves with p, and woodd leaves that
  // width's own derivative out (it is the pixel's filter, not the surface). On the base layer
  // alone, whose ramp is 2 wide against spreads of a few 1e-2, that term stays within
  // kWidthTermRel of the gradient, and the rest is the filtered height's: the unfiltered test's
  // bound plus that share, footprints from 3e-5 to 3e-2.
  WoodParams w = woodDefaults();
  w.brushEnabled = w.scratchEnabled = w.veinEnabled = w.chipEnabled = 0.0f;
  std::mt19937_64 rng(kSeed + 4);
  int tested = 0;
  for (int i = 0; i < kTrials / 8; ++i) {
    const glm::dvec3 p(uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox));
    const double fp = std::pow(10.0, uniform(rng, -4.5, -1.5));
    const auto height = [&](glm::dvec3 q) {
      glm::dvec3 albedo;
      double variance;
      return woodd(q, w, fp, albedo, variance).x;
    };
    glm::dvec3 a;
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 d(0.0);
      d[k] = kStep;
      a[k] = (height(p + d) - height(p - d)) / (2 * kStep);
    }
    glm::dvec3 albedo;
    double variance;
    const glm::dvec4 got = woodd(p, w, fp, albedo, variance);
    INFO("footprint " << fp << " analytic " << got.y << " " << got.z << " " << got.w << " central " << a.x << " " << a.y
                      << " " << a.z);
    constexpr double kWidthTermRel = 0.02;
    REQUIRE(glm::length(glm::dvec3(got.y, got.z, got.w) - a) <= 2 * kCentralAbs + kWidthTermRel * glm::length(a));
    REQUIRE(variance >= 0);
    ++tested;
  }
  CHECK(tested == kTrials / 8);
}

TEST_CASE("woodd: a footprint smooths the gradient and reports what it removed", "[wood][woodd]") {
  // Over many points, the mean square of the height's gradient falls as the footprint grows (the
  // fine octaves go and the ramps widen), the variance (the gradient's spread left inside the
  // footprint) is 0 at footprint 0 and positive beyond; and it is of the size of what the filter
  // took out: the mean square of grad h(0) - grad h(fp) is within a factor of 3 of the mean
  // variance (measured 0.5 to 2.8: the spread is a model, the layers taken as independent and the
  // ramps' slopes averaged over their box). The variance is not monotone: past the finest cells
  // the filtered ramps no longer reach the slices' edges, and their spread falls again.
  const WoodParams w = woodDefaults();
  std::mt19937_64 rng(kSeed + 5);
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 4000; ++i)
    points.push_back({uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox), uniform(rng, -kBox, kBox)});
  double previous_square = std::numeric_limits<double>::infinity();
  for (double fp : {0.0, 4e-3, 1.6e-2, 6.4e-2, 0.25}) {
    double square = 0, variance_sum = 0, removed = 0;
    for (const glm::dvec3& p : points) {
      glm::dvec3 albedo;
      double variance;
      const glm::dvec4 f = woodd(p, w, fp, albedo, variance);
      const glm::dvec4 u = woodd(p, w);
      square += f.y * f.y + f.z * f.z + f.w * f.w;
      variance_sum += variance;
      const glm::dvec3 d(u.y - f.y, u.z - f.z, u.w - f.w);
      removed += glm::dot(d, d);
      if (fp == 0) REQUIRE(variance == 0);
    }
    square /= double(points.size());
    variance_sum /= double(points.size());
    removed /= double(points.size());
    INFO("footprint " << fp << ": mean |grad h|^2 " << square << ", mean variance " << variance_sum
                      << ", mean |removed|^2 " << removed);
    std::printf("woodd footprint %g: mean |grad h|^2 %.4g, variance %.4g, |removed|^2 %.4g\n", fp, square, variance_sum,
                removed);
    CHECK(square <= previous_square);
    if (fp > 0) {
      CHECK(variance_sum > 0);
      CHECK(removed <= 3 * variance_sum);
      CHECK(removed >= variance_sum / 3);
    }
    previous_square = square;
  }
}

TEMPLATE_TEST_CASE("woodd: footprints at the extremes stay finite", "[wood][woodd]", float, double) {
  using T = TestType;
  const WoodParams w = woodDefaults();
  std::mt19937_64 rng(kSeed + 6);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec<3, T> p(T(uniform(rng, -kBox, kBox)), T(uniform(rng, -kBox, kBox)), T(uniform(rng, -kBox, kBox)));
    for (T fp : {T(-0.01), T(1e-40), T(1), T(1e30), std::numeric_limits<T>::max(), std::numeric_limits<T>::infinity(),
                 std::numeric_limits<T>::quiet_NaN()}) {
      glm::vec<3, T> albedo;
      T variance;
      const glm::vec<4, T> got = woodd(p, w, fp, albedo, variance);
      INFO("footprint " << fp);
      REQUIRE(std::isfinite(got.x));
      REQUIRE(std::isfinite(got.y));
      REQUIRE(std::isfinite(got.z));
      REQUIRE(std::isfinite(got.w));
      REQUIRE(std::isfinite(variance));
      REQUIRE(variance >= T(0));
      REQUIRE(albedo == glm::clamp(albedo, T(0), T(1)));
    }
  }
}
