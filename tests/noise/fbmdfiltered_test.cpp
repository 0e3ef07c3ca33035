// fbmdfiltered, turbulencedfiltered and noiseFadedVariance: fbmd and turbulenced limited to a
// footprint, and the gradient variance the fade removed (glsl/criminowl/noise/fbmdfiltered.glsl).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "criminowl/noise/fbmd.hpp"
#include "criminowl/noise/fbmdfiltered.hpp"
#include "criminowl/noise/fbmfiltered.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "criminowl/noise/turbulenced.hpp"
#include "tests/support/pattern_support.hpp"

namespace {

using namespace criminowl;
using criminowl::test::kSeed;
using criminowl::test::uniform;
using criminowl::test::wild;

constexpr int kTrials = 20000;

template <class T>
bool same(const glm::vec<4, T>& a, const glm::vec<4, T>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

}  // namespace

TEMPLATE_TEST_CASE("fbmdfiltered: footprint 0, -0 or NaN is fbmd and turbulenced bit for bit", "[noise][fbmdfiltered]",
                   float, double) {
  using T = TestType;
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < kTrials; ++i) {
    const glm::vec<3, T> p(T(wild(rng)), T(wild(rng)), T(wild(rng)));
    const T o = T(uniform(rng, -1, 13)), l = T(uniform(rng, 0, 5)), g = T(uniform(rng, -0.5, 1.5));
    for (T fp : {T(0), -T(0), std::numeric_limits<T>::quiet_NaN()}) {
      INFO("p=(" << p.x << ", " << p.y << ", " << p.z << ") octaves=" << o << " lacunarity=" << l << " gain=" << g
                 << " footprint=" << fp);
      REQUIRE(same(fbmdfiltered(p, o, l, g, fp), fbmd(p, o, l, g)));
      REQUIRE(same(turbulencedfiltered(p, o, l, g, fp), turbulenced(p, o, l, g)));
      REQUIRE(noiseFadedVariance(o, l, g, fp) == T(0));
    }
  }
}

TEST_CASE("fbmdfiltered: the value is fbmfiltered's and turbulencefiltered's", "[noise][fbmdfiltered]") {
  // The same octaves, fades and sums; the value differs from fbmfiltered's only where
  // gradientnoised's value and gradientnoise's do (never: bit for bit, gradientnoised_test).
  std::mt19937_64 rng(kSeed + 1);
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    const double o = uniform(rng, 0, 12), l = uniform(rng, 1, 4), g = uniform(rng, 0, 1);
    const double fp = std::pow(uniform(rng, 0, 1), 3.0);
    INFO("octaves=" << o << " lacunarity=" << l << " gain=" << g << " footprint=" << fp);
    REQUIRE(fbmdfiltered(p, o, l, g, fp).x == fbmfiltered(p, o, l, g, fp));
    REQUIRE(turbulencedfiltered(p, o, l, g, fp).x == turbulencefiltered(p, o, l, g, fp));
  }
}

TEST_CASE("fbmdfiltered: the gradient is the value's, by central differences", "[noise][fbmdfiltered]") {
  // The fade is a function of the footprint, not of p, so at a fixed footprint the filtered sum is
  // a smooth function of p (fbm's; turbulence's off its octaves' zero surfaces, not drawn here: fbm
  // only) and its gradient is the faded octaves' sum. Step h = 1e-5 of the finest cell: the
  // central difference's error is h^2 / 6 times the third derivative (<= 40 f^2 per unit
  // frequency, fbmd_test) times f^3: below 1e-6 relative to the gradient's scale f.
  std::mt19937_64 rng(kSeed + 2);
  int faded = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p(uniform(rng, -16, 16), uniform(rng, -16, 16), uniform(rng, -16, 16));
    const double o = uniform(rng, 1, 8), l = uniform(rng, 1.5, 2.5), g = uniform(rng, 0.3, 0.9);
    const double fp = std::pow(uniform(rng, 0, 1), 2.0);
    const double finest = std::pow(l, std::ceil(o) - 1);
    const double h = 1e-5 / finest;
    const glm::dvec4 d = fbmdfiltered(p, o, l, g, fp);
    if (noiseFade(fp, finest) < 1) ++faded;
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 e(0);
      e[axis] = h;
      const double numeric = (fbmdfiltered(p + e, o, l, g, fp).x - fbmdfiltered(p - e, o, l, g, fp).x) / (2 * h);
      INFO("axis " << axis << " octaves=" << o << " lacunarity=" << l << " gain=" << g << " footprint=" << fp);
      REQUIRE(std::fabs(numeric - d[axis + 1]) <= 1e-6 * finest + 1e-8);
    }
  }
  CHECK(faded > 1000);  // most samples fade some octave: the test is of the faded sum
}

TEST_CASE("fbmdfiltered: a footprint wider than every octave's cell: the mean and no gradient",
          "[noise][fbmdfiltered]") {
  std::mt19937_64 rng(kSeed + 3);
  for (int i = 0; i < kTrials; ++i) {
    const glm::dvec3 p(uniform(rng, -64, 64), uniform(rng, -64, 64), uniform(rng, -64, 64));
    const double o = uniform(rng, 1, 12), l = uniform(rng, 1, 4), g = uniform(rng, 0, 1);
    for (double fp : {1.5, 10.0, 1e30, std::numeric_limits<double>::infinity()}) {
      const glm::dvec4 f = fbmdfiltered(p, o, l, g, fp), t = turbulencedfiltered(p, o, l, g, fp);
      REQUIRE(f == glm::dvec4(0));
      REQUIRE(t.y == 0);
      REQUIRE(t.z == 0);
      REQUIRE(t.w == 0);
      // The mean E|n| with every weight kept in the divisor: kTurbulenceMean when the weights sum
      // to at least 1, less for a fractional first octave.
      REQUIRE(t.x <= double(kTurbulenceMean) * (1 + 1e-12));
      REQUIRE(t.x >= 0);
    }
  }
}

TEST_CASE("fbmdfiltered: kNoiseGradientSquareMean is E|grad gradientnoise|^2", "[noise][fbmdfiltered]") {
  // Over 2^20 other points than the doc block's: |grad n|^2 has a standard deviation near 1.1, so
  // the mean is within 3 * 1.1 / 2^10 = 3.2e-3 of its expectation but for one run in 370; 5e-3.
  std::mt19937_64 rng(kSeed + 4);
  double sum = 0;
  const int n = 1 << 20;
  for (int i = 0; i < n; ++i) {
    const glm::dvec4 d =
        gradientnoised(glm::dvec3(uniform(rng, -5000, 5000), uniform(rng, -5000, 5000), uniform(rng, -5000, 5000)));
    sum += d.y * d.y + d.z * d.z + d.w * d.w;
  }
  CHECK(std::fabs(sum / n - double(kNoiseGradientSquareMean)) <= 5e-3);
}

TEST_CASE("fbmdfiltered: noiseFadedVariance is the mean square of the gradient the fade removed",
          "[noise][fbmdfiltered]") {
  // E|grad fbmd(p) - grad fbmdfiltered(p, fp)|^2 over many p, against the closed form: the
  // removed parts of different octaves are uncorrelated (their offsets decorrelate the lattices),
  // so the cross terms average out. 2^14 points per case; the sample mean of a square whose
  // standard deviation is about its mean is within 3 / 2^7 = 2.3% of it but rarely: 6%.
  struct Case {
    double octaves, lacunarity, gain, footprint;
  };
  for (const Case c : {Case{8, 2, 0.5, 1.0 / 64}, Case{8, 2, 0.8, 1.0 / 16}, Case{6, 2.5, 0.6, 0.1},
                       Case{10, 2, 0.5, 1.0 / 256}, Case{4.5, 2, 0.7, 0.3}}) {
    std::mt19937_64 rng(kSeed + 5);
    double sum = 0;
    const int n = 1 << 14;
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 p(uniform(rng, -500, 500), uniform(rng, -500, 500), uniform(rng, -500, 500));
      const glm::dvec4 removed =
          fbmd(p, c.octaves, c.lacunarity, c.gain) - fbmdfiltered(p, c.octaves, c.lacunarity, c.gain, c.footprint);
      sum += removed.y * removed.y + removed.z * removed.z + removed.w * removed.w;
    }
    const double expected = noiseFadedVariance(c.octaves, c.lacunarity, c.gain, c.footprint);
    INFO("octaves=" << c.octaves << " lacunarity=" << c.lacunarity << " gain=" << c.gain << " footprint=" << c.footprint
                    << ": measured " << sum / n << ", closed form " << expected);
    REQUIRE(expected > 0);
    CHECK(std::fabs(sum / n - expected) <= 0.06 * expected);
  }
}

TEST_CASE("fbmdfiltered: noiseFadedVariance grows with the footprint and stays finite", "[noise][fbmdfiltered]") {
  double previous = 0;
  for (double fp = 1e-6; fp < 1e6; fp *= 1.25) {
    const double v = noiseFadedVariance(8.0, 2.0, 0.5, fp);
    REQUIRE(v >= previous);
    previous = v;
  }
  REQUIRE(previous > 0);
  for (float fp : {std::numeric_limits<float>::max(), std::numeric_limits<float>::infinity(), 1e30f}) {
    const float v = noiseFadedVariance(12.0f, 16.0f, 1.0f, fp);
    INFO("footprint " << fp);
    REQUIRE(std::isfinite(v));
    REQUIRE(v >= 0);
  }
}
