// criminowl::bound::Interval (include/criminowl/bound.hpp): each operation's envelope is what the
// GLSL 4.60 precision table allows, no less (every conforming result inside) and no more (exact
// operations stay exact); decisions on straddling intervals are enumerated by enclose().
#include "criminowl/bound.hpp"

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <random>

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/noise/fbm.hpp"
#include "criminowl/pattern/eye.hpp"

namespace {

using criminowl::bound::enclose;
using criminowl::bound::Enclosure;
using criminowl::bound::Interval;

// The float spacing at x (x a normal float): the distance to the next float away from 0.
double ulp(float x) { return double(std::nextafter(std::fabs(x), INFINITY)) - double(std::fabs(x)); }

}  // namespace

TEST_CASE("bound: exact operations stay points, inexact ones span their two neighbours", "[bound]") {
  const Interval p = Interval(0.5f) * Interval(3.0f) + Interval(0.25f);
  CHECK(p.is_point());
  CHECK(p.lo() == 1.75);
  // 1 + 2^-30 lies between 1 and the next float: the rounding mode is undefined, so both.
  const Interval s = Interval(1.0f) + Interval(0x1p-30f);
  CHECK(s.lo() == 1.0);
  CHECK(s.hi() == double(std::nextafter(1.0f, 2.0f)));
  // A product of floats that is not a float: its two neighbours.
  const float a = 1.1f, b = 1.3f;
  const Interval m = Interval(a) * Interval(b);
  const double exact = double(a) * double(b);
  CHECK(m.lo() < exact);
  CHECK(m.hi() > exact);
  CHECK(float(m.hi()) == std::nextafter(float(m.lo()), 2.0f));
}

TEST_CASE("bound: division, exp2, log2, inversesqrt and sqrt get the GLSL table's allowance", "[bound]") {
  // 1 / 3: every float within 2.5 ULP of the exact quotient.
  const Interval q = Interval(1.0f) / Interval(3.0f);
  const double third = 1.0 / 3.0, u = ulp(float(third));
  CHECK(q.contains(third));
  CHECK(q.lo() >= third - 2.5 * u);
  CHECK(q.lo() < third - 1.5 * u);  // the smallest float at or above third - 2.5 ULP
  CHECK(q.hi() <= third + 2.5 * u);
  CHECK(q.hi() > third + 1.5 * u);
  // exp2(10) = 1024 is exact, but GLSL allows 3 + 2 |x| = 23 ULP.
  const Interval e = criminowl::bound::exp2(Interval(10.0f));
  // An ULP at 1024 is 2^-13 above it and 2^-14 below: the envelope takes the larger below too.
  CHECK(e.lo() >= 1024.0 - 23 * 0x1p-13);
  CHECK(e.lo() <= 1024.0 - 23 * 0x1p-14);
  CHECK(e.hi() == 1024.0 + 23 * 0x1p-13);
  // log2 inside [0.5, 2]: 2^-21 absolute, around log2(1.5).
  const Interval l = criminowl::bound::log2(Interval(1.5f));
  CHECK(l.contains(std::log2(1.5)));
  CHECK(l.width() <= 2 * 0x1p-21 + 2 * ulp(0.585f));
  CHECK(l.width() >= 2 * 0x1p-21 - 2 * ulp(0.585f));
  // log2 outside: 3 ULP.
  const Interval l8 = criminowl::bound::log2(Interval(8.0f));
  CHECK(l8.lo() == 3.0 - 3 * ulp(2.99f));
  CHECK(l8.hi() == 3.0 + 3 * ulp(3.0f));
  // sqrt inherits from 1 / inversesqrt: wider than either alone, holding the exact root.
  const Interval r = criminowl::bound::sqrt(Interval(2.0f));
  CHECK(r.contains(std::sqrt(2.0)));
  CHECK(r.width() > 4 * ulp(1.41f));
  CHECK(r.width() < 12 * ulp(1.41f));
  // pow(0, y > 0) is 0 (GLSL defines it), and an x reaching 0 reaches 0 at the bottom.
  CHECK(criminowl::bound::pow(Interval(0.0f), Interval(0.5f)).is_point());
  CHECK(criminowl::bound::pow(Interval(0.0f), Interval(0.5f)).lo() == 0.0);
  const Interval p0 = criminowl::bound::pow(Interval::hull(0.0, 0.25), Interval(0.5f));
  CHECK(p0.lo() == 0.0);
  CHECK(p0.contains(0.5));
  // exp2's allowance is taken at the largest |exponent| of the interval, 74.5 (at x = 2^-149):
  // 152 ULP of 0.5, plus log2's 3 ULP carried through.
  CHECK(p0.hi() < 0.5 + 160 * 0x1p-24);
  CHECK(criminowl::bound::pow(Interval(0.0f), Interval(-1.0f)).is_everything());
  // log of 0 and inversesqrt of a negative are undefined: anything.
  CHECK(criminowl::bound::log2(Interval(0.0f)).is_everything());
  CHECK(criminowl::bound::inversesqrt(Interval(-1.0f)).is_everything());
  CHECK((Interval(1.0f) / Interval(0.0f)).is_everything());
}

TEST_CASE("bound: sin and cos get 2^-11 absolute in [-pi, pi], more outside", "[bound]") {
  const Interval s = criminowl::bound::sin(Interval(1.0f));
  CHECK(s.contains(std::sin(double(1.0f))));
  CHECK(s.width() == Approx(2 * 0x1p-11).epsilon(1e-3));
  const Interval c = criminowl::bound::cos(Interval(100.0f));
  CHECK(c.contains(std::cos(100.0)));
  CHECK(c.width() > 2 * 0x1p-11 + 2 * 100 * 0x1p-22 - 1e-6);
  // A crest inside the interval: the top is 1 (plus the allowance), not the ends' values.
  const Interval wide = criminowl::bound::sin(Interval::hull(1.5, 1.7));
  CHECK(wide.hi() >= 1.0 + 0x1p-11 - 1e-9);
}

TEST_CASE("bound: an ExactScope takes its classes' allowance away, and only while it lives", "[bound]") {
  using criminowl::bound::ExactScope;
  const Interval x(0.1f), y(0.3f);
  const double product = double(0.1f) * double(0.3f);
  {
    const ExactScope exact(criminowl::bound::kRounding);
    const Interval p = x * y;
    CHECK(p.is_point());
    CHECK(p.lo() == product);
    // The other classes keep theirs.
    CHECK(criminowl::bound::sin(x).width() == Approx(2 * 0x1p-11).epsilon(1e-3));
  }
  CHECK_FALSE((x * y).is_point());
  {
    const ExactScope exact(criminowl::bound::kSine);
    // Left: the exact value rounded to a float, either way.
    CHECK(criminowl::bound::sin(Interval(1.0f)).width() <= 0x1p-24);
    CHECK(criminowl::bound::sin(Interval(1.0f)).contains(std::sin(double(1.0f))));
  }
  {
    const ExactScope exact(criminowl::bound::kDivision | criminowl::bound::kSqrt);
    // 1 / inversesqrt(2): each made exact, only the results' rounding to floats is left (1 ULP each end).
    CHECK(criminowl::bound::sqrt(Interval(2.0f)).width() <= 2 * 0x1p-23);
  }
  CHECK(criminowl::bound::sqrt(Interval(2.0f)).width() > 4 * 0x1p-23);
  // The affine form takes the same scope.
  {
    const ExactScope exact(criminowl::bound::kRounding);
    using criminowl::bound::Affine;
    const Affine a = Affine(0.1f) * Affine(0.3f) + Affine(0.7f);
    CHECK(a.width() < 1e-12);
  }
}

TEST_CASE("bound: an affine value times itself is a square, never negative", "[bound]") {
  using criminowl::bound::Affine;
  // A value that straddles 0, on a symbol of its own, and the same difference formed from it.
  const Affine d = Affine(Interval::hull(-0x1p-24, 0x1p-23)) + Affine(0.0f);
  REQUIRE(d.lo() < 0);
  REQUIRE(d.hi() > 0);
  const Affine squared = d * d;
  CHECK(squared.lo() == 0);
  CHECK(squared.hi() >= std::max(d.lo() * d.lo(), d.hi() * d.hi()));
  // So its length is defined (and small), where plain intervals give [-inf, inf].
  const glm::vec<2, Affine> v(d, d);
  const Affine length = criminowl::bound::sqrt(glm::dot(v, v));
  CHECK(std::isfinite(length.lo()));
  CHECK(length.hi() < 1e-6);
  CHECK(criminowl::bound::sqrt(d.range() * d.range()).is_everything());
  // Two different values with equal ranges are not a square.
  const Affine e = Affine(Interval::hull(-0x1p-24, 0x1p-23)) + Affine(0.0f);
  CHECK((d * e).lo() < 0);
}

TEST_CASE("bound: denormals may flush to zero", "[bound]") {
  const Interval d(1e-40f);
  CHECK(d.lo() == 0.0);
  CHECK(d.hi() == double(1e-40f));
  // FLT_MIN / 4 is a denormal result: 0 is allowed as well.
  const Interval q = Interval(FLT_MIN) * Interval(0.25f);
  CHECK(q.lo() == 0.0);
  CHECK(q.hi() == double(FLT_MIN) * 0.25);
  CHECK(Interval(FLT_MIN).is_point());
}

TEST_CASE("bound: min, max, clamp and abs are hulls, not decisions", "[bound]") {
  const Interval x = Interval::hull(-1.0, 2.0);
  Enclosure e;
  double lo = 0, hi = 0;
  e = enclose(
      1,
      [&](Interval* out) {
        out[0] = criminowl::bound::clamp(x, Interval(0.0f), Interval(1.0f)) + criminowl::bound::abs(x);
      },
      &lo, &hi);
  CHECK(e.paths == 1);
  CHECK_FALSE(e.undecided);
  CHECK(lo == 0.0);
  CHECK(hi == 3.0);
}

TEST_CASE("bound: a straddled comparison runs both branches and hulls them", "[bound]") {
  const float one_up = std::nextafter(1.0f, 2.0f), one_down = std::nextafter(1.0f, 0.0f);
  const Interval x = Interval::hull(one_down, one_up);
  double lo = 0, hi = 0;
  const Enclosure e = enclose(
      1, [&](Interval* out) { out[0] = x < Interval(1.0f) ? Interval(-5.0f) : Interval(7.0f); }, &lo, &hi);
  CHECK(e.paths == 2);
  CHECK(e.undecided);
  CHECK_FALSE(e.lost);
  CHECK(lo == -5.0);
  CHECK(hi == 7.0);
  // Two independent straddles: four paths.
  const Enclosure four = enclose(
      1,
      [&](Interval* out) {
        const Interval a = x < Interval(1.0f) ? Interval(1.0f) : Interval(2.0f);
        const Interval b = x >= Interval(1.0f) ? Interval(10.0f) : Interval(20.0f);
        out[0] = a + b;
      },
      &lo, &hi);
  CHECK(four.paths == 4);
  CHECK(lo == 11.0);
  CHECK(hi == 22.0);
  // floor across an integer is one decision; the fraction follows each branch.
  const Enclosure f = enclose(
      1, [&](Interval* out) { out[0] = criminowl::bound::fract(x); }, &lo, &hi);
  CHECK(f.paths == 2);
  CHECK(lo == double(one_down) - 1.0);  // x - 1 on the floor-1 path: the path keeps all of x
  CHECK(hi == double(one_up));          // x - 0 on the floor-0 path
}

TEST_CASE("bound: an int conversion across three integers is lost, not guessed", "[bound]") {
  double lo = 0, hi = 0;
  const Interval x = Interval::hull(0.5, 3.5);
  const Enclosure e = enclose(
      1, [&](Interval* out) { out[0] = Interval(int(x)); }, &lo, &hi);
  CHECK(e.lost);
  CHECK(std::isinf(lo));
  CHECK(std::isinf(hi));
}

TEST_CASE("bound: the envelope of a mirror holds its float and double results", "[bound]") {
  // The float mirror is one conforming implementation (correctly rounded arithmetic, libm within
  // an ULP); the double mirror is the exact value to 1e-16. Both must lie inside, sample by sample.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 20000; ++i) {
    const float e0 = float(u(rng)), x = float(u(rng)), px = float(u(rng) * 10), py = float(u(rng) * 10),
                pz = float(u(rng) * 10);
    const float e1 = e0 + std::fabs(float(u(rng)));
    double lo = 0, hi = 0;
    enclose(
        1, [&](Interval* out) { out[0] = criminowl::safesmoothstep(Interval(e0), Interval(e1), Interval(x)); }, &lo,
        &hi);
    INFO("safesmoothstep(" << e0 << ", " << e1 << ", " << x << ")");
    REQUIRE(lo <= double(criminowl::safesmoothstep(e0, e1, x)));
    REQUIRE(hi >= double(criminowl::safesmoothstep(e0, e1, x)));
    REQUIRE(lo <= criminowl::safesmoothstep(double(e0), double(e1), double(x)));
    REQUIRE(hi >= criminowl::safesmoothstep(double(e0), double(e1), double(x)));

    const glm::vec3 p(px, py, pz);
    enclose(
        1,
        [&](Interval* out) {
          out[0] = criminowl::fbm(glm::vec<3, Interval>(p), Interval(5.0f), Interval(2.0f), Interval(0.5f));
        },
        &lo, &hi);
    const double f32 = criminowl::fbm(p, 5.0f, 2.0f, 0.5f), f64 = criminowl::fbm(glm::dvec3(p), 5.0, 2.0, 0.5);
    INFO("fbm at " << px << ", " << py << ", " << pz);
    REQUIRE(lo <= f32);
    REQUIRE(hi >= f32);
    REQUIRE(lo <= f64);
    REQUIRE(hi >= f64);
  }
}
