// hammersley, radicalInverse: the Hammersley point set (glsl/criminowl/ibl/hammersley.glsl).
#include "criminowl/ibl/hammersley.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

#include "tests/ibl/ibl_support.hpp"

namespace {

// The radical inverse from its definition, digit by digit: sum of bit k of i times 2^-(k+1).
double radical_inverse_by_digits(uint32_t i) {
  double r = 0, w = 0.5;
  for (int k = 0; k < 32; ++k, w *= 0.5)
    if (i & (uint32_t(1) << k)) r += w;
  return r;
}

}  // namespace

TEST_CASE("radicalInverse: equals the digit-by-digit Van der Corput sum", "[ibl][hammersley]") {
  std::mt19937_64 rng(criminowl::test::kSeed);
  std::vector<uint32_t> values = {0, 1, 2, 3, 5, 0x80000000u, 0xffffffffu, 0x12345678u};
  for (int k = 0; k < 10000; ++k) values.push_back(uint32_t(rng()));
  for (uint32_t v : values) {
    const int i = int(v);
    const double exact = radical_inverse_by_digits(v);
    INFO("i = " << i);
    // double holds 32 bits exactly; both are clamped to the largest float below 1 (the mirror of
    // float's guard); float also rounds once (2^-25).
    CHECK(criminowl::radicalInverse<double>(i) == std::min(exact, double(criminowl::kHammersleyBelowOne)));
    const float f = criminowl::radicalInverse<float>(i);
    CHECK(f < 1.0f);
    CHECK(std::abs(double(f) - exact) <= criminowl::harness::tol::kRadicalInverseAbs);
  }
}

TEST_CASE("hammersley: the first n points stratify both coordinates for n a power of two", "[ibl][hammersley]") {
  for (int n : {1, 2, 16, 256, 4096}) {
    std::vector<int> x_bins(size_t(n), 0), y_bins(size_t(n), 0);
    for (int i = 0; i < n; ++i) {
      const glm::vec2 p = criminowl::hammersley<float>(i, n);
      REQUIRE(p.x >= 0.0f);
      REQUIRE(p.x < 1.0f);
      REQUIRE(p.y >= 0.0f);
      REQUIRE(p.y < 1.0f);
      ++x_bins[size_t(p.x * float(n))];
      ++y_bins[size_t(p.y * float(n))];
    }
    for (int b = 0; b < n; ++b) {
      INFO("n = " << n << ", bin " << b);
      CHECK(x_bins[size_t(b)] == 1);
      CHECK(y_bins[size_t(b)] == 1);
    }
  }
}

TEST_CASE("hammersley: bad counts and indices stay in the unit square", "[ibl][hammersley]") {
  for (int n : {0, -1, -1000, 1, 7, 2147483647})
    for (int i : {-2147483647 - 1, -5, 0, 3, 6, 1000, 2147483647}) {
      const glm::vec2 p = criminowl::hammersley<float>(i, n);
      INFO("i = " << i << ", n = " << n);
      CHECK(p.x >= 0.0f);
      CHECK(p.x < 1.0f);
      CHECK(p.y >= 0.0f);
      CHECK(p.y < 1.0f);
    }
}

TEST_CASE("radicalInverse: passes check on every backend", "[ibl][hammersley][gpu]") {
  criminowl::test::require_ibl_check_passes("radicalInverse");
}

TEST_CASE("hammersley: passes check on every backend", "[ibl][hammersley][gpu]") {
  criminowl::test::require_ibl_check_passes("hammersley");
}
