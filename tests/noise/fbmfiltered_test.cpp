// fbmfiltered and turbulencefiltered: fbm and turbulence limited to a footprint
// (glsl/criminowl/noise/fbmfiltered.glsl).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/fbmfiltered.hpp"
#include "criminowl/noise/gradientnoise.hpp"
#include "criminowl/noise/turbulence.hpp"
#include "tests/support/pattern_support.hpp"

namespace {

using namespace criminowl;
using criminowl::test::kSeed;
using criminowl::test::uniform;
using criminowl::test::wild;

constexpr int kTrials = 20000;

}  // namespace

TEMPLATE_TEST_CASE("fbmfiltered: footprint 0, -0 or NaN is fbm and turbulence bit for bit", "[noise][fbmfiltered]",
                   float, double) {
  using T = TestType;
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < kTrials; ++i) {
    const glm::vec<3, T> p(T(wild(rng)), T(wild(rng)), T(wild(rng)));
    const T o = T(uniform(rng, -1, 13)), l = T(uniform(rng, 0, 5)), g = T(uniform(rng, -0.5, 1.5));
    for (T fp : {T(0), -T(0), std::numeric_limits<T>::quiet_NaN()}) {
      INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") octaves=" << o << " lacunarity=" << l << " gain=" << g
                 << " footprint=" << fp);
      REQUIRE(fbmfiltered(p, o, l, g, fp) == fbm(p, o, l, g));
      REQUIRE(turbulencefiltered(p, o, l, g, fp) == turbulence(p, o, l, g));
    }
  }
}

TEST_CASE("fbmfiltered: kTurbulenceMean is E|gradientnoise|", "[noise][fbmfiltered]") {
  // Over 2^20 other points than the doc block's: |n| has a standard deviation near 0.16, so the
  // sample mean is within 3 * 0.16 / 2^10 = 4.7e-4 of E|n| but for one run in 370; 1e-3.
  std::mt19937_64 rng(kSeed + 1);
  double sum = 0;
  const int n = 1 << 20;
  for (int i = 0; i < n; ++i)
    sum += std::fabs(
        gradientnoise(glm::dvec3(uniform(rng, -5000, 5000), uniform(rng, -5000, 5000), uniform(rng, -5000, 5000))));
  CHECK(std::fabs(sum / n - double(kTurbulenceMean)) <= 1e-3);
}

TEST_CASE("fbmfiltered: a footprint wider than every octave's cell gives the mean", "[noise][fbmfiltered]") {
  std::mt19937_64 rng(kSeed + 2);
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    const double o = uniform(rng, 1, 12), l = uniform(rng, 1, 4), g = uniform(rng, 0, 1);
    for (double fp : {1.5, 10.0, 1e30, std::numeric_limits<double>::infinity()}) {
      INFO("octaves=" << o << " lacunarity=" << l << " gain=" << g << " footprint=" << fp);
      CHECK(fbmfiltered(p, o, l, g, fp) == 0);
      CHECK(turbulencefiltered(p, o, l, g, fp) == Approx(double(kTurbulenceMean)).margin(1e-12));
    }
  }
}

TEST_CASE("fbmfiltered: the fade does not pop: a 0.1% wider footprint moves the value by at most 0.45%",
          "[noise][fbmfiltered]") {
  // dv_i / dfootprint is at most the smoothstep's slope 1.5 / (3/2 - 1/2) = 1.5 times f_i, and only
  // where footprint f_i <= 3/2, so footprint |dF/dfootprint| <= 1.5 * 3/2 * |n_i - mean| <= 2: 4.5
  // (the weights' mean of these is at most their largest); a relative step of 1e-3 moves F by
  // at most 4.5e-3.
  std::mt19937_64 rng(kSeed + 3);
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    const double o = uniform(rng, 1, 12), l = uniform(rng, 1.5, 4), g = uniform(rng, 0, 1);
    const double fp = std::exp(uniform(rng, std::log(1e-4), std::log(0.5)));
    INFO("octaves=" << o << " lacunarity=" << l << " gain=" << g << " footprint=" << fp);
    CHECK(std::fabs(fbmfiltered(p, o, l, g, fp * 1.001) - fbmfiltered(p, o, l, g, fp)) <= 4.5e-3);
    CHECK(std::fabs(turbulencefiltered(p, o, l, g, fp * 1.001) - turbulencefiltered(p, o, l, g, fp)) <= 4.5e-3);
  }
}

TEST_CASE("fbmfiltered: closer to fbm's box mean over the footprint than a point sample is", "[noise][fbmfiltered]") {
  // The claim of a band limit: over a cube of side w around p (the footprint), the mean of fbm
  // (Monte Carlo, kBoxSamples points: its own error is about 0.1 / 45 = 2e-3) is what a pixel
  // should show. With 8 octaves at lacunarity 2, gain 0.8 and w = 1/16, octaves 4 to 7 have cells
  // under two footprints: the point sample keeps their full contrast, the filtered value fades
  // them. Measured: 0.26 of the point sample's RMS error (0.5 asserted).
  constexpr int kPoints = 200, kBoxSamples = 2048;
  const double w = 1.0 / 16, o = 8, l = 2, g = 0.8;
  std::mt19937_64 rng(kSeed + 4);
  double point_sq = 0, filtered_sq = 0;
  for (int i = 0; i < kPoints; ++i) {
    const glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    double box = 0;
    for (int k = 0; k < kBoxSamples; ++k)
      box +=
          fbm(p + w * glm::dvec3(uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5)), o, l, g);
    box /= kBoxSamples;
    point_sq += std::pow(fbm(p, o, l, g) - box, 2);
    filtered_sq += std::pow(fbmfiltered(p, o, l, g, w) - box, 2);
  }
  const double point = std::sqrt(point_sq / kPoints), filtered = std::sqrt(filtered_sq / kPoints);
  INFO("RMS against the box mean: point sample " << point << ", filtered " << filtered);
  CHECK(filtered < 0.5 * point);
}
