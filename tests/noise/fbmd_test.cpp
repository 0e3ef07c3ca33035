// fbmd and turbulenced: fbm and turbulence with their analytic gradients
// (glsl/criminowl/noise/fbmd.glsl, glsl/criminowl/noise/turbulenced.glsl).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/fbmd.hpp"
#include "criminowl/noise/gradientnoise.hpp"
#include "criminowl/noise/turbulence.hpp"
#include "criminowl/noise/turbulenced.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"
#include "tests/support/pattern_support.hpp"

namespace {

using namespace criminowl;
using criminowl::test::kSeed;
using criminowl::test::uniform;
using criminowl::test::wild;
using namespace criminowl::harness;

constexpr int kTrials = 20000;

struct Octaves {
  double octaves, lacunarity, gain;
  // The largest frequency the sum reaches: lacunarity^(ceil(octaves) - 1).
  double finest() const { return std::pow(lacunarity, std::max(std::ceil(octaves) - 1, 0.0)); }
};

Octaves random_octaves(std::mt19937_64& rng) { return {uniform(rng, 0, 8), uniform(rng, 1, 2.5), uniform(rng, 0, 1)}; }

// Central differences of the double value with a step of kStepCells of the finest octave's cell:
// octave i contributes w_i f_i dn to the gradient, and its truncation is w_i f_i (h f_i)^2 / 6 times
// the noise's third derivative (< 400, tests/noise/gradientnoised_test.cpp), at most 6.7e-9 of the
// finest frequency for h f_finest = 1e-5; the cancellation adds 2 DBL_EPSILON / h of it.
constexpr double kStepCells = 1e-5;
constexpr double kCentralPerFrequency = 1e-8;

template <class F>
glm::dvec3 central(F f, glm::dvec3 p, double h) {
  glm::dvec3 g;
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 d(0.0);
    d[k] = h;
    g[k] = (f(p + d) - f(p - d)) / (2 * h);
  }
  return g;
}

}  // namespace

TEMPLATE_TEST_CASE("fbmd and turbulenced: the values are fbm's and turbulence's bit for bit", "[noise][fbmd]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < kTrials; ++i) {
    const glm::vec<3, T> p(T(wild(rng)), T(wild(rng)), T(wild(rng)));
    const T o = T(uniform(rng, -1, 13)), l = T(uniform(rng, 0, 5)), g = T(uniform(rng, -0.5, 1.5));
    INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") octaves=" << o << " lacunarity=" << l << " gain=" << g);
    REQUIRE(fbmd(p, o, l, g).x == fbm(p, o, l, g));
    REQUIRE(turbulenced(p, o, l, g).x == turbulence(p, o, l, g));
  }
}

TEST_CASE("fbmd: the gradient matches central differences of fbm in double", "[noise][fbmd]") {
  std::mt19937_64 rng(kSeed + 1);
  for (int i = 0; i < kTrials; ++i) {
    const Octaves o = random_octaves(rng);
    const glm::dvec3 p(uniform(rng, -8, 8), uniform(rng, -8, 8), uniform(rng, -8, 8));
    const glm::dvec4 got = fbmd(p, o.octaves, o.lacunarity, o.gain);
    const glm::dvec3 want =
        central([&](glm::dvec3 q) { return fbm(q, o.octaves, o.lacunarity, o.gain); }, p, kStepCells / o.finest());
    INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") octaves=" << o.octaves << " lacunarity=" << o.lacunarity
               << " gain=" << o.gain);
    for (int k = 0; k < 3; ++k) REQUIRE(std::fabs(got[k + 1] - want[k]) <= kCentralPerFrequency * o.finest());
  }
}

TEST_CASE("turbulenced: the gradient matches central differences of turbulence off the zero surfaces",
          "[noise][fbmd]") {
  // A central difference across an octave's zero surface sees |n|'s kink: those points are left
  // out, as the doc block says (each octave's n is read from gradientnoise here, independently).
  std::mt19937_64 rng(kSeed + 2);
  int tested = 0;
  for (int i = 0; i < kTrials; ++i) {
    const Octaves o = random_octaves(rng);
    const glm::dvec3 p(uniform(rng, -8, 8), uniform(rng, -8, 8), uniform(rng, -8, 8));
    const double h = kStepCells / o.finest();
    bool near_kink = false;
    double frequency = 1;
    for (int k = 0; k < int(std::ceil(o.octaves)); ++k) {
      const double n = gradientnoise(p * frequency + double(k) * noiseOctaveOffset<double>());
      // The noise moves by at most 3.615 |d|_1 per cell: within 3 * 3.615 h f of 0 it can cross.
      near_kink = near_kink || std::fabs(n) <= 11 * h * frequency;
      frequency *= o.lacunarity;
    }
    if (near_kink) continue;
    ++tested;
    const glm::dvec4 got = turbulenced(p, o.octaves, o.lacunarity, o.gain);
    const glm::dvec3 want = central([&](glm::dvec3 q) { return turbulence(q, o.octaves, o.lacunarity, o.gain); }, p, h);
    INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") octaves=" << o.octaves << " lacunarity=" << o.lacunarity
               << " gain=" << o.gain);
    for (int k = 0; k < 3; ++k) REQUIRE(std::fabs(got[k + 1] - want[k]) <= kCentralPerFrequency * o.finest());
  }
  CHECK(tested > kTrials * 9 / 10);
}

TEST_CASE("turbulenced: on a zero surface the octave's gradient is 0, the mean of the two sides", "[noise][fbmd]") {
  // One octave at a lattice point: n = 0 exactly, so the gradient is 0; just off it, +-dn.
  const glm::dvec3 p(3, -7, 12);
  const glm::dvec4 at = turbulenced(p, 1.0, 2.0, 0.5);
  CHECK(at.x == 0);
  CHECK(at.y == 0);
  CHECK(at.z == 0);
  CHECK(at.w == 0);
  const glm::dvec4 n = gradientnoised(p);
  const glm::dvec3 g(n.y, n.z, n.w);
  const double step = 1e-6;
  const glm::dvec4 ahead = turbulenced(p + step * g, 1.0, 2.0, 0.5), behind = turbulenced(p - step * g, 1.0, 2.0, 0.5);
  CHECK(glm::dot(glm::dvec3(ahead.y, ahead.z, ahead.w), g) > 0);
  CHECK(glm::dot(glm::dvec3(behind.y, behind.z, behind.w), g) < 0);
  const glm::dvec3 mean = 0.5 * (glm::dvec3(ahead.y, ahead.z, ahead.w) + glm::dvec3(behind.y, behind.z, behind.w));
  CHECK(glm::length(mean) <= 1e-4 * glm::length(g));
}

TEST_CASE("fbmd and turbulenced pass check on gl and gl-frag", "[noise][fbmd][gpu]") {
  GpuRunner* gpu = criminowl::test::gpu_or_skip();
  if (!gpu) return;
  criminowl::test::require_check_passes(library_registry().get("fbmd"), *gpu);
  // turbulenced's tolerance widens the samples next to an octave's zero surface
  // (harness/library/widening_noise.hpp): under 1% of them (0.7% measured).
  CheckOptions options;
  options.inputs.random = criminowl::test::kScaleSamples;
  options.inputs.seed = kSeed;
  options.backends = {Backend::Cpu32, Backend::Gl, Backend::GlFrag};
  const std::vector<CheckRow> rows = check({&library_registry().get("turbulenced")}, options, gpu);
  INFO(format_table(rows));
  REQUIRE(rows.size() == 3);
  for (const auto& row : rows) {
    CHECK(row.stats.pass);
    CHECK(row.stats.widening);
    CHECK(row.stats.widened < row.stats.checked / 100);
  }
}
