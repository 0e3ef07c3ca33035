// criminowl::half (include/criminowl/half.hpp), the scalar of the cpu16 backend: rounding to
// binary16 against an independent oracle (every finite half, decoded from its bits, searched for the
// nearest with ties to even), the four operations and sqrt correctly rounded, and the cpu16 backend
// in the engine: display accuracy where half keeps it, and where it cannot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "criminowl/half.hpp"
#include "criminowl/color/tonemapACES.hpp"
#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"

using criminowl::half;
using criminowl::round_to_half;

namespace {

// A half's value from its 16 bits, by the format's definition (IEEE 754-2008, 3.4): independent of
// round_to_half.
double decode(uint16_t bits) {
  const int sign = bits >> 15, exponent = (bits >> 10) & 0x1F, fraction = bits & 0x3FF;
  const double s = sign ? -1.0 : 1.0;
  if (exponent == 0x1F) return fraction ? NAN : s * INFINITY;
  if (exponent == 0) return s * std::ldexp(double(fraction), -24);
  return s * std::ldexp(1.0 + double(fraction) / 1024.0, exponent - 15);
}

// Every finite non-negative half, ascending, with its bits.
struct Halves {
  std::vector<double> values;
  std::vector<uint16_t> bits;
  Halves() {
    for (uint32_t b = 0; b < 0x7C00u; ++b) {
      values.push_back(decode(uint16_t(b)));
      bits.push_back(uint16_t(b));
    }
  }
  // The nearest half to x (ties to the even fraction), infinity past 65504 + half an ULP.
  double nearest(double x) const {
    const double a = std::fabs(x);
    if (a >= 65520.0) return std::copysign(INFINITY, x);
    const size_t hi = size_t(std::lower_bound(values.begin(), values.end(), a) - values.begin());
    if (hi == 0) return std::copysign(0.0, x);
    if (hi == values.size()) return std::copysign(values.back(), x);
    const size_t lo = hi - 1;
    const double dl = a - values[lo], dh = values[hi] - a;
    const size_t pick = dl < dh ? lo : dh < dl ? hi : ((bits[lo] & 1u) ? hi : lo);
    return std::copysign(values[pick], x);
  }
};

const Halves& halves() {
  static const Halves h;
  return h;
}

}  // namespace

TEST_CASE("half: every half is exact, and its bits come back", "[half]") {
  for (uint32_t b = 0; b < 0x10000u; ++b) {
    const double v = decode(uint16_t(b));
    if (std::isnan(v)) {
      CHECK(std::isnan(round_to_half(float(v))));
      continue;
    }
    INFO("bits " << b);
    REQUIRE(double(round_to_half(float(v))) == v);
    REQUIRE(half(float(v)).bits() == uint16_t(b));
  }
}

TEST_CASE("half: rounding matches the nearest-even oracle on a million floats and at the edges", "[half]") {
  const Halves& h = halves();
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint32_t> any;
  for (int i = 0; i < 1000000; ++i) {
    uint32_t w = any(rng);
    // Mostly floats within half's range (exponent 103..142), some of any size.
    if (i % 4) w = (w & 0x807FFFFFu) | ((103u + (w >> 23) % 40u) << 23);
    float f;
    std::memcpy(&f, &w, sizeof f);
    if (std::isnan(f)) continue;
    INFO("float " << f);
    REQUIRE(double(round_to_half(f)) == h.nearest(double(f)));
  }
  // Ties: to the even fraction, in the normal and the subnormal range; overflow at 65520.
  CHECK(round_to_half(1.0f + 0x1p-11f) == 1.0f);
  CHECK(round_to_half(1.0f + 3 * 0x1p-11f) == 1.0f + 0x1p-9f);
  CHECK(round_to_half(0x1p-25f) == 0.0f);
  CHECK(round_to_half(3 * 0x1p-25f) == 0x1p-23f);
  CHECK(round_to_half(65519.99f) == 65504.0f);
  CHECK(std::isinf(round_to_half(65520.0f)));
  CHECK(std::signbit(round_to_half(-0.0f)));
  CHECK(float(half(0.1)) == 0.0999755859375f);
}

TEST_CASE("half: + - * / and sqrt are correctly rounded", "[half]") {
  const Halves& h = halves();
  std::mt19937 rng(11);
  std::uniform_int_distribution<uint32_t> pick(0, uint32_t(h.values.size() - 1));
  for (int i = 0; i < 200000; ++i) {
    const double x = h.values[pick(rng)] * (i & 1 ? -1 : 1), y = h.values[pick(rng)];
    const half a(x), b(y);
    INFO(x << " and " << y);
    // The sum, difference and product of two halves are exact in double; the quotient and the
    // root are rounded once in double (53 bits), which rounding to half cannot be misled by.
    REQUIRE(double(float(a + b)) == h.nearest(x + y));
    REQUIRE(double(float(a - b)) == h.nearest(x - y));
    REQUIRE(double(float(a * b)) == h.nearest(x * y));
    if (y != 0) REQUIRE(double(float(a / b)) == h.nearest(x / y));
    REQUIRE(double(float(glm::sqrt(b))) == h.nearest(std::sqrt(y)));
  }
}

TEST_CASE("cpu16: every library function runs in half, display accuracy where half keeps it, and where not", "[half]") {
  using namespace criminowl::harness;
  CheckOptions options;
  options.inputs.random = 5000;
  options.inputs.grid = 256;
  options.backends = {Backend::Cpu16};
  for (const FunctionSpec* spec : library_registry().all()) {
    REQUIRE(spec->cpu16);
    const auto rows = check({spec}, options, nullptr);
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].backend == Backend::Cpu16);
    CHECK_THAT(rows[0].tolerance, Catch::Matchers::StartsWith("half: "));
  }
  // Display accuracy kept: functions of inputs in [0, 1] whose slope keeps half's arithmetic (a
  // rounding of 2^-12 relative per operation) under 1/255: F_Schlick (slope at most 5 in cos
  // theta), the ACES fit, the sRGB curve, and, with half's own guards, safesmoothstep and
  // smoothpulse (their ramps, and their steps at equal edges) and the Hammersley set (11 bits of
  // the reversal: within 2^-11).
  for (const char* name :
       {"F_Schlick", "tonemapACES", "linearToSrgb", "safesmoothstep", "smoothpulse", "radicalInverse", "hammersley"}) {
    const auto rows = check({library_registry().find(name)}, options, nullptr);
    INFO(name << ": " << rows[0].stats.worst_reason << " at " << rows[0].worst_input);
    CHECK(rows[0].stats.pass);
  }
  // The guards read half's own limits (float's are 0 and infinite in half, which would undo them).
  CHECK(float(half(criminowl::kFltMin)) == 0.0f);
  CHECK(float(criminowl::fltMin<half>()) == 0x1p-14f);
  CHECK(float(criminowl::fltMax<half>()) == 65504.0f);
  CHECK(std::isinf(float(half(criminowl::kFltMax))));
  CHECK(criminowl::fltMin<float>() == criminowl::kFltMin);
  CHECK(criminowl::fltMin<double>() == double(criminowl::kFltMin));
  // Equal edges: safesmoothstep is the step at edge0, in half as in float.
  CHECK(float(criminowl::safesmoothstep(half(-4.0f), half(-4.0f), half(-4.0f))) == 1.0f);
  CHECK(float(criminowl::safesmoothstep(half(-4.0f), half(-4.0f), half(-5.0f))) == 0.0f);
  // exposeEV saturates at 65504 where 2^EV x passes half's range (float: finite up to 2^127).
  const auto exposed = criminowl::exposeEV(glm::vec<3, half>(half(1e4f), half(-1e4f), half(0.0f)), half(16.0f));
  CHECK(float(exposed.x) == 65504.0f);
  CHECK(float(exposed.y) == -65504.0f);
  CHECK(float(exposed.z) == 0.0f);
  // gradientnoise at |p| in [512, 1024) from float inputs: half's spacing there is 0.5, so rounding
  // p to half moves it by up to 0.25 of a lattice cell before any arithmetic, and the noise (a
  // slope of order 1) by far more than 1/255. That is the input's rounding: at the half inputs
  // themselves, the lattice is the float's (tests/harness/vk_half_test.cpp).
  const FunctionSpec& noise = *library_registry().find("gradientnoise");
  InputSet far;
  far.components = 3;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coordinate(512.0f, 1023.0f);
  for (int i = 0; i < 2000; ++i) {
    const double p[3] = {coordinate(rng), coordinate(rng), coordinate(rng)};
    far.add(p, SampleKind::Random);
  }
  const auto in_half = evaluate(noise, Backend::Cpu16, far, nullptr);
  const auto exact = evaluate(noise, Backend::Cpu64, far, nullptr);
  double worst = 0;
  for (size_t i = 0; i < exact.size(); ++i) worst = std::max(worst, std::fabs(in_half[i] - exact[i]));
  CHECK(worst > 10.0 / 255.0);
  const auto at_half = evaluate(noise, Backend::Cpu64, half_inputs(noise, far), nullptr);
  double worst_at_half = 0;
  for (size_t i = 0; i < exact.size(); ++i) worst_at_half = std::max(worst_at_half, std::fabs(in_half[i] - at_half[i]));
  // Past 512 every half is a multiple of 0.5: f is 0 or 0.5, the fade exact, a few roundings left.
  CHECK(worst_at_half < 1.0 / 64.0);
}

TEST_CASE("half: conversions to int and unsigned saturate, NaN to 0", "[half]") {
  CHECK(int(half(-3.75f)) == -3);
  CHECK(int(half(65504.0f)) == 65504);
  CHECK(int(half(INFINITY)) == 2147483647);
  CHECK(int(half(-INFINITY)) == -2147483647 - 1);
  CHECK(int(half(NAN)) == 0);
  CHECK(unsigned(half(-1.0f)) == 0u);
  CHECK(unsigned(half(INFINITY)) == 4294967295u);
  CHECK(unsigned(half(2.5f)) == 2u);
}
