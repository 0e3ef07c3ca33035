// specularAARoughness: the roughness widened by the normals a pixel averages
// (glsl/criminowl/brdf/specularAARoughness.glsl).
#include "criminowl/brdf/specularAARoughness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "tests/support/pattern_support.hpp"

namespace {
using criminowl::kSpecularAAMaxKernel;
using criminowl::kSpecularAAPixelVariance;
using criminowl::specularAARoughness;
using criminowl::test::kSeed;
using criminowl::test::uniform;

glm::dvec3 random_vector(std::mt19937_64& rng, double scale) {
  return scale * glm::dvec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
}
}  // namespace

TEST_CASE("specularAARoughness: no variance leaves the roughness", "[brdf][specularAARoughness]") {
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < 20000; ++i) {
    const double r = uniform(rng, 0, 1);
    // sqrt(sqrt(r^4)) = r up to the two roots' and r^4's roundings.
    REQUIRE(std::fabs(specularAARoughness(r, glm::dvec3(0), glm::dvec3(0), 0.0) - r) <= 4e-16);
    const float rf = float(r);
    REQUIRE(std::fabs(specularAARoughness(rf, glm::vec3(0), glm::vec3(0), 0.0f) - rf) <= 3e-7f);
  }
  REQUIRE(specularAARoughness(-0.5, glm::dvec3(0), glm::dvec3(0), 0.0) == 0.0);
  REQUIRE(specularAARoughness(1.5, glm::dvec3(0), glm::dvec3(0), 0.0) == 1.0);
}

TEST_CASE("specularAARoughness: alpha'^2 = alpha^2 + min(2 (sigma^2 + slope variance), kappa)",
          "[brdf][specularAARoughness]") {
  // The formula of Tokuyoshi and Kaplanyan 2019 (Listing 1) with Toksvig's removed variance added
  // in slope space, written out independently here in double.
  std::mt19937_64 rng(kSeed + 1);
  for (int i = 0; i < 20000; ++i) {
    const double r = uniform(rng, 0, 1);
    const glm::dvec3 dx = random_vector(rng, std::pow(10.0, uniform(rng, -4, 0)));
    const glm::dvec3 dy = random_vector(rng, std::pow(10.0, uniform(rng, -4, 0)));
    const double slope = std::pow(10.0, uniform(rng, -6, -1));
    const double sigma2 = double(kSpecularAAPixelVariance) * (glm::dot(dx, dx) + glm::dot(dy, dy));
    const double kernel = std::min(2 * (sigma2 + slope), double(kSpecularAAMaxKernel));
    const double expected = std::pow(std::min(std::pow(r, 4) + kernel, 1.0), 0.25);
    REQUIRE(std::fabs(specularAARoughness(r, dx, dy, slope) - expected) <= 1e-14);
  }
}

TEST_CASE("specularAARoughness: widening only, capped at kappa, monotone in the variance",
          "[brdf][specularAARoughness]") {
  std::mt19937_64 rng(kSeed + 2);
  for (int i = 0; i < 20000; ++i) {
    const double r = uniform(rng, 0, 1);
    const glm::dvec3 dx = random_vector(rng, uniform(rng, 0, 2)), dy = random_vector(rng, uniform(rng, 0, 2));
    const double v = uniform(rng, 0, 0.2);
    const double a = specularAARoughness(r, dx, dy, v);
    REQUIRE(a >= r);
    REQUIRE(a <= std::pow(std::min(std::pow(r, 4) + double(kSpecularAAMaxKernel), 1.0), 0.25) + 1e-15);
    REQUIRE(specularAARoughness(r, 2.0 * dx, dy, v) >= a);
    REQUIRE(specularAARoughness(r, dx, dy, 2 * v) >= a);
  }
  // A smooth mirror at a silhouette (huge derivatives) turns only as rough as kappa allows.
  const double inf = std::numeric_limits<double>::infinity();
  const double capped = std::pow(double(kSpecularAAMaxKernel), 0.25);
  REQUIRE(specularAARoughness(0.0, glm::dvec3(1e30), glm::dvec3(1e30), 0.0) == capped);
  REQUIRE(specularAARoughness(0.0, glm::dvec3(inf), glm::dvec3(-inf), 0.0) == capped);
  REQUIRE(specularAARoughness(0.0, glm::dvec3(0), glm::dvec3(0), inf) == capped);
  REQUIRE(specularAARoughness(0.3, glm::dvec3(0), glm::dvec3(0), -1.0) == Approx(0.3).epsilon(1e-15));
  const float f = specularAARoughness(0.0f, glm::vec3(3e38f), glm::vec3(3e38f), 3e38f);
  REQUIRE(std::isfinite(f));
  REQUIRE(f == Approx(std::pow(double(kSpecularAAMaxKernel), 0.25)).epsilon(1e-6));
}
