// prefilterLod: filtered importance sampling's mip level (glsl/criminowl/ibl/prefilterLod.glsl).
#include "criminowl/ibl/prefilterLod.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "criminowl/math/constants.hpp"
#include "tests/ibl/ibl_support.hpp"

namespace {
// The mirror's pi (criminowl/math/constants): pi itself in double, the nearest float in float.
using criminowl::kPi;
// The float mirror against Eq. 13 in double: the registered bound.
constexpr double kEq13Float = criminowl::harness::tol::kPrefilterLodAbs;
// double: the rewrite as a difference of logs, a few ULP of values up to 80.
constexpr double kEq13Double = 1e-12;
}  // namespace

TEST_CASE("prefilterLod: equals Krivanek and Colbert's Eq. 13", "[ibl][prefilterLod]") {
  std::mt19937_64 rng(criminowl::test::kSeed);
  for (int k = 0; k < 100000; ++k) {
    const double pdf = float(std::exp(criminowl::test::uniform(rng, std::log(1e-3), std::log(1e5))));
    const double w = float(std::round(criminowl::test::uniform(rng, 1, 1024)));
    const double n = float(std::round(criminowl::test::uniform(rng, 1, 4096)));
    const double omega_s = 1 / (n * pdf), omega_p = 4 * kPi / (6 * w * w);
    const double eq13 = std::max(0.5 * std::log2(omega_s / omega_p) + 1, 0.0);
    INFO("pdf " << pdf << ", face " << w << ", samples " << n);
    CHECK(std::abs(criminowl::prefilterLod(pdf, w, n) - eq13) <= kEq13Double);
    CHECK(std::abs(double(criminowl::prefilterLod(float(pdf), float(w), float(n))) - eq13) <= kEq13Float);
  }
}

TEST_CASE("prefilterLod: a likelier sample or more samples read a finer level", "[ibl][prefilterLod]") {
  float previous = criminowl::prefilterLod(1e-3f, 256.0f, 64.0f);
  for (float pdf = 2e-3f; pdf < 1e6f; pdf *= 2) {
    const float lod = criminowl::prefilterLod(pdf, 256.0f, 64.0f);
    CHECK(lod <= previous);
    previous = lod;
  }
  CHECK(criminowl::prefilterLod(0.1f, 256.0f, 1024.0f) < criminowl::prefilterLod(0.1f, 256.0f, 16.0f));
  CHECK(criminowl::prefilterLod(0.0f, 256.0f, 16.0f) <= 80.0f);
  CHECK(criminowl::prefilterLod(FLT_MAX, 256.0f, 4096.0f) == 0.0f);
}

TEST_CASE("prefilterLod: passes check on every backend", "[ibl][prefilterLod][gpu]") {
  criminowl::test::require_ibl_check_passes("prefilterLod");
}
