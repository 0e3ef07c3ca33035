// filteredEyeDisplacement: the carved eye with its rings box-filtered over a footprint
// (glsl/criminowl/geometry/filteredEyeDisplacement.glsl).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "criminowl/geometry/eyeCoordinates.hpp"
#include "criminowl/geometry/eyeDisplacement.hpp"
#include "criminowl/geometry/filteredEyeDisplacement.hpp"
#include "criminowl/pattern/filteredeye.hpp"
#include "tests/geometry/geometry_support.hpp"

namespace {
using criminowl::EyeFrame;
using criminowl::test::eye_point;
using criminowl::test::random_eye;
using criminowl::test::uniform;

struct Pattern {
  double fuzz, gap, thickness, warp, exponent, depth;
};

Pattern random_pattern(std::mt19937_64& rng) {
  return {uniform(rng, 0.05, 0.5), uniform(rng, 0.05, 0.5), uniform(rng, 0.05, 0.5),
          uniform(rng, 0, 0.5),    uniform(rng, 0.5, 1),    uniform(rng, 0, 0.1)};
}

// A point within `extent` radii of the eye's centre in its plane, a little above or below it.
glm::dvec3 near_eye(std::mt19937_64& rng, const EyeFrame& e, double extent) {
  return eye_point(e,
                   glm::dvec3(uniform(rng, -extent, extent), uniform(rng, -extent, extent), uniform(rng, -0.05, 0.05)));
}

double plain(const EyeFrame& e, const Pattern& s, const glm::dvec3& p) {
  return criminowl::eyeDisplacement(p, glm::dvec3(e.centre), glm::dvec3(e.axis), glm::dvec3(e.up), double(e.radius),
                                    s.fuzz, s.gap, s.thickness, s.warp, s.exponent, s.depth);
}

double filtered(const EyeFrame& e, const Pattern& s, const glm::dvec3& p, double width) {
  return criminowl::filteredEyeDisplacement(p, glm::dvec3(e.centre), glm::dvec3(e.axis), glm::dvec3(e.up),
                                            double(e.radius), s.fuzz, s.gap, s.thickness, s.warp, s.exponent, s.depth,
                                            width);
}
}  // namespace

TEST_CASE("filteredEyeDisplacement: width 0, -0 or NaN is eyeDisplacement bit for bit",
          "[geometry][filteredEyeDisplacement]") {
  std::mt19937_64 rng(criminowl::test::kSeed);
  for (int i = 0; i < 20000; ++i) {
    const EyeFrame e = random_eye(rng);
    const Pattern s = random_pattern(rng);
    const glm::dvec3 p = near_eye(rng, e, 1.2);
    for (double w : {0.0, -0.0, std::numeric_limits<double>::quiet_NaN()})
      REQUIRE(filtered(e, s, p, w) == plain(e, s, p));
  }
}

TEST_CASE("filteredEyeDisplacement: -depth times filteredeye in the disc's units, times the rim",
          "[geometry][filteredEyeDisplacement]") {
  // The footprint divided by the radius is the pattern's width: the displacement of an eye of
  // radius R at a footprint w equals depth times filteredeye at w / R, up to the rim (checked
  // where the rim is 1, s < kEyeRimStart), and 0 outside the disc whatever the width.
  std::mt19937_64 rng(criminowl::test::kSeed + 1);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const EyeFrame e = random_eye(rng);
    const Pattern s = random_pattern(rng);
    const glm::dvec3 p = near_eye(rng, e, 1.2);
    const double w = std::pow(uniform(rng, 0, 1), 3.0) * 0.05;
    const glm::dvec3 q =
        criminowl::eyeCoordinates(p, glm::dvec3(e.centre), glm::dvec3(e.axis), glm::dvec3(e.up), double(e.radius));
    const double r = std::max(std::hypot(q.x, q.y), std::fabs(q.z));
    const double f = filtered(e, s, p, w);
    if (r >= 1) {
      REQUIRE(f == 0);
    } else if (r < criminowl::kEyeRimStart) {
      ++inside;
      const double expected = -s.depth * criminowl::filteredeye(glm::dvec2(q.x, q.y), s.fuzz, s.gap, s.thickness,
                                                                s.warp, s.exponent, w / double(e.radius));
      INFO("width " << w << " radius " << e.radius);
      REQUIRE(std::fabs(f - expected) <= 1e-15);
    }
  }
  CHECK(inside > 5000);
}

TEST_CASE("filteredEyeDisplacement: a footprint of many rings gives the rings' mean carving",
          "[geometry][filteredEyeDisplacement]") {
  // Averaged over a footprint covering many rings, the carving is depth times the pulse train's
  // duty cycle, nearly the same everywhere in the rim's plateau: its spread across the disc falls
  // far below the unfiltered carving's, which swings over most of the depth.
  std::mt19937_64 rng(criminowl::test::kSeed + 2);
  const EyeFrame e = random_eye(rng);
  const Pattern s{0.1, 0.05, 0.05, 0.0, 1.0, 0.05};
  double lo_f = 1, hi_f = -1, lo_p = 1, hi_p = -1;
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec3 p = near_eye(rng, e, 0.8);
    const glm::dvec3 q =
        criminowl::eyeCoordinates(p, glm::dvec3(e.centre), glm::dvec3(e.axis), glm::dvec3(e.up), double(e.radius));
    if (std::max(std::hypot(q.x, q.y), std::fabs(q.z)) >= criminowl::kEyeRimStart || std::hypot(q.x, q.y) < 0.3)
      continue;
    const double f = filtered(e, s, p, 2.0 * double(e.radius));  // many periods of 0.05 + 0.05
    const double u = plain(e, s, p);
    lo_f = std::min(lo_f, f);
    hi_f = std::max(hi_f, f);
    lo_p = std::min(lo_p, u);
    hi_p = std::max(hi_p, u);
  }
  INFO("filtered in [" << lo_f << ", " << hi_f << "], unfiltered in [" << lo_p << ", " << hi_p << "]");
  REQUIRE(hi_p - lo_p > 0.5 * s.depth);
  REQUIRE(hi_f - lo_f < 0.05 * (hi_p - lo_p));
  REQUIRE(lo_f < -0.1 * s.depth);  // a carving, not nothing
}
