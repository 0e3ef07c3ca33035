// The filtered patterns (glsl/criminowl/pattern/filtered*.glsl): each is the box filter of its
// unfiltered function over a footprint, in closed form. Checked here against a numerical box
// integral of the unfiltered mirror in double (cpu_reference/box_filter.hpp), in the limits (width 0
// is the unfiltered function, a width of many periods is the mean), at the guards, and on the GPU.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "cpu_reference/box_filter.hpp"
#include "criminowl/pattern/concentric.hpp"
#include "criminowl/pattern/eye.hpp"
#include "criminowl/pattern/filteredconcentric.hpp"
#include "criminowl/pattern/filteredeye.hpp"
#include "criminowl/pattern/filteredsmoothpulse.hpp"
#include "criminowl/pattern/filteredsmoothpulsetrain.hpp"
#include "criminowl/pattern/filteredsmoothstep.hpp"
#include "criminowl/pattern/filteredspte.hpp"
#include "criminowl/pattern/smoothpulsetrain.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"
#include "tests/support/pattern_support.hpp"

namespace {

using namespace criminowl;
using namespace criminowl::harness;
using criminowl::reference::box_mean;
using criminowl::test::uniform;
using criminowl::test::wild;

constexpr int kBoxTrials = 20000;
constexpr int kRandomTrials = 100000;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The closed forms against the numerical box integral, in double. The integrator is accurate to
// 1e-13 of the window (its tolerance), but its window ends x -+ w/2 are rounded: each end is off by
// up to 0.5 ULP of |x| + w, which moves the mean by that over w (the integrand is at most 1). So
// the bound per sample is 1e-12 + 2 DBL_EPSILON (|x| + w) / w; the closed forms' own rounding in
// double is a few DBL_EPSILON, far inside it. Footprints below kBoxMinWidth are left to the
// width-0 limit test, where the window ends' rounding would swamp the comparison.
constexpr double kBoxIntegralAbs = 1e-12;
constexpr double kBoxMinWidth = 1e-4;
double box_bound(double x, double w) { return kBoxIntegralAbs + 2 * DBL_EPSILON * (std::fabs(x) + w) / w; }

// A footprint log-uniform in [kBoxMinWidth, widest]: every scale from far below a feature to many
// periods.
double footprint(std::mt19937_64& rng, double widest) {
  return std::exp(uniform(rng, std::log(kBoxMinWidth), std::log(widest)));
}

// The points v + k period inside [x - w, x + w] for each v (or v itself for period 0): the places
// where a pattern jumps or kinks, for the integrator to cut at.
std::vector<double> images(const std::vector<double>& at, double period, double x, double w) {
  std::vector<double> out;
  for (double v : at) {
    if (!(period > 0)) {
      out.push_back(v);
      continue;
    }
    for (double k = std::floor((x - w - v) / period); k <= std::ceil((x + w - v) / period); ++k)
      out.push_back(v + k * period);
  }
  return out;
}

// spte's kinks: the centre, the four ramp ends and the midpoint between centres.
std::vector<double> spte_kinks(double edge0, double edge1, double fuzz, double period) {
  const double c = 0.5 * edge0 + 0.5 * edge1, hw = std::max(0.5 * edge1 - 0.5 * edge0, 0.0),
               hf = 0.5 * std::max(fuzz, 0.0);
  return {c, c - hw - hf, c - hw + hf, c + hw - hf, c + hw + hf, c + 0.5 * period};
}

// A window of width w where the unfiltered function is smooth (no kink inside) is the function
// plus its curvature times w^2 / 24: at width kTinyWidth that is below 1e-12 for every ramp here.
constexpr double kTinyWidth = 1e-9;

}  // namespace

TEST_CASE("filteredsmoothstep: equals the box integral of safesmoothstep", "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed);
  for (int i = 0; i < kBoxTrials; ++i) {
    const double e0 = uniform(rng, -4, 4), e1 = i % 8 == 0 ? e0 : e0 + uniform(rng, 0, 2), x = uniform(rng, -4, 4);
    const double w = footprint(rng, 16);
    const double got = filteredsmoothstep(e0, e1, x, w);
    const double want =
        box_mean([&](double t) { return safesmoothstep(e0, e1, t); }, x, w, std::max(e1 - e0, 1e-3), {e0, e1});
    INFO("edge0=" << e0 << " edge1=" << e1 << " x=" << x << " width=" << w);
    REQUIRE(std::fabs(got - want) <= box_bound(x, w));
  }
}

TEST_CASE("filteredsmoothpulse: equals the box integral of smoothpulse", "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 1);
  for (int i = 0; i < kBoxTrials; ++i) {
    double e[4];
    for (double& v : e) v = uniform(rng, -4, 4);
    std::sort(e, e + 4);
    if (i % 8 == 0) e[1] = e[0];  // a hard rise
    const double x = uniform(rng, -4, 4), w = footprint(rng, 16);
    const double got = filteredsmoothpulse(e[0], e[1], e[2], e[3], x, w);
    const double want = box_mean([&](double t) { return smoothpulse(e[0], e[1], e[2], e[3], t); }, x, w, 1e-3,
                                 {e[0], e[1], e[2], e[3]});
    INFO("e=(" << e[0] << ", " << e[1] << ", " << e[2] << ", " << e[3] << ") x=" << x << " width=" << w);
    REQUIRE(std::fabs(got - want) <= box_bound(x, w));
  }
}

TEST_CASE("filteredsmoothpulsetrain: equals the box integral of smoothpulsetrain", "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 2);
  for (int i = 0; i < kBoxTrials; ++i) {
    // The registry's domain: edges inside the period, ramps of at least period / 16 (or 0).
    const double p = uniform(rng, 0.25, 4);
    const double e0 = p * 0.25 * uniform(rng, 0, 1);
    const double e1 = e0 + (i % 8 == 0 ? 0 : p * (1.0 / 16 + 0.2 * uniform(rng, 0, 1)));
    const double e2 = e1 + p * 0.2 * uniform(rng, 0, 1);
    const double e3 = e2 + p * (1.0 / 16 + 0.2 * uniform(rng, 0, 1));
    const double x = uniform(rng, -8, 8), w = footprint(rng, 8 * p);
    const double got = filteredsmoothpulsetrain(e0, e1, e2, e3, p, x, w);
    const double want = box_mean([&](double t) { return smoothpulsetrain(e0, e1, e2, e3, p, t); }, x, w, p / 64,
                                 images({0, e0, e1, e2, e3}, p, x, w));
    INFO("e=(" << e0 << ", " << e1 << ", " << e2 << ", " << e3 << ") period=" << p << " x=" << x << " width=" << w);
    REQUIRE(std::fabs(got - want) <= box_bound(x, w));
  }
}

TEST_CASE("filteredspte: equals the box integral of spte, periodic and single, overlapping ramps included",
          "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 3);
  for (int i = 0; i < kBoxTrials; ++i) {
    const double p = i % 5 == 0 ? 0 : uniform(rng, 0.25, 4);
    const double edge0 = uniform(rng, -1, 1), edge1 = uniform(rng, -1, 1);
    // Fuzz 0 (hard edges), a fifth of the time; else up to a whole period (ramps that overlap
    // each other and reach past the midpoint).
    const double fuzz = i % 5 == 1 ? 0 : uniform(rng, 1.0 / 64, 1) * (p > 0 ? p : 1);
    const double x = uniform(rng, -4, 4), w = footprint(rng, 8 * (p > 0 ? p : 1));
    const double got = filteredspte(edge0, edge1, fuzz, p, x, w);
    const double want = box_mean([&](double t) { return spte(edge0, edge1, fuzz, p, t); }, x, w, 1.0 / 256,
                                 images(spte_kinks(edge0, edge1, fuzz, p), p, x, w));
    INFO("edge0=" << edge0 << " edge1=" << edge1 << " fuzz=" << fuzz << " period=" << p << " x=" << x
                  << " width=" << w);
    REQUIRE(std::fabs(got - want) <= box_bound(x, w));
  }
}

TEST_CASE("filteredconcentric: equals the box integral of concentric along the radius, through the centre",
          "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 4);
  for (int i = 0; i < kBoxTrials / 4; ++i) {
    const double angle = uniform(rng, 0, 6.283185307179586), r = uniform(rng, 0, 4);
    const glm::dvec2 dir(std::cos(angle), std::sin(angle));
    const glm::dvec2 p = r * dir;
    const double fuzz = uniform(rng, 0.05, 0.5), gap = uniform(rng, 0.05, 1), thickness = uniform(rng, 0.05, 1);
    const double w = footprint(rng, 4);
    const double got = filteredconcentric(p, fuzz, gap, thickness, w);
    // Along the line through p and the centre: the radius is |r + t|, folded at the centre.
    std::vector<double> kinks =
        images(spte_kinks(-0.5 * thickness, 0.5 * thickness, fuzz, gap + thickness), gap + thickness, r, w);
    std::vector<double> at;
    for (double k : kinks) {
      at.push_back(k - r);
      at.push_back(-k - r);
    }
    const double want = box_mean([&](double t) { return concentric(glm::dvec2(p + t * dir), fuzz, gap, thickness); }, 0,
                                 w, 1.0 / 256, at);
    INFO("p=(" << p.x << ", " << p.y << ") fuzz=" << fuzz << " gap=" << gap << " thickness=" << thickness
               << " width=" << w);
    REQUIRE(std::fabs(got - want) <= box_bound(r, w));
  }
}

namespace {

// The eye's ring variable s = r^(1/e) and period P, written here from the doc block (not the
// mirror), with the phase gradient by central differences: what filteredeye's analytic gradients
// must agree with.
struct EyeCase {
  glm::dvec2 p;
  double fuzz, gap, thickness, warp, exponent;
  double s(glm::dvec2 q) const { return std::pow(glm::length(q), 1 / exponent); }
  double period(glm::dvec2 q) const {
    const double sum = (q.x + q.y) / glm::length(q);
    const double factor = (1 - warp) + std::pow(std::max(sum, 0.0), 1 / exponent) * warp;
    return (gap + thickness) * std::max(factor, 1.0 / 256);
  }
  // grad s - (s / P) grad P, by central differences of step h.
  glm::dvec2 phase_gradient(double h) const {
    auto g = [&](glm::dvec2 d) {
      const double sp = s(p + d), sm = s(p - d), pp = period(p + d), pm = period(p - d);
      return (sp - sm) / (2 * h) - s(p) / period(p) * (pp - pm) / (2 * h);
    };
    return {g({h, 0}), g({0, h})};
  }
};

EyeCase random_eye(std::mt19937_64& rng) {
  EyeCase c;
  do {
    c.p = {uniform(rng, -2, 2), uniform(rng, -2, 2)};
  } while (glm::length(c.p) < 0.25);
  c.fuzz = uniform(rng, 0.05, 0.5);
  c.gap = uniform(rng, 0.05, 1);
  c.thickness = uniform(rng, 0.05, 1);
  c.warp = uniform(rng, 0, 1);
  c.exponent = uniform(rng, 0.5, 2);
  return c;
}

// Central differences of step 1e-6 on functions of unit scale: truncation h^2 f''' / 6 ~ 1e-12,
// cancellation DBL_EPSILON / h ~ 2e-10, relative to a gradient of order 1. A box mean moves by at most
// |dw| / w when its width moves by dw (its integrand is in [0, 1]), so the mapped footprint's
// relative error of about 1e-9 moves filteredeye by no more than that; 1e-7 leaves room for
// gradients up to 100 times smaller than the values they come from.
constexpr double kEyeGradientStep = 1e-6;
constexpr double kEyeFootprintAbs = 1e-7;

}  // namespace

TEST_CASE("filteredeye: filteredspte of s over the footprint mapped by the phase gradient (central differences)",
          "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 5);
  for (int i = 0; i < kBoxTrials; ++i) {
    const EyeCase c = random_eye(rng);
    // Away from the line x + y = 0 where the period is floored: there the gradient has a kink.
    const double sum = (c.p.x + c.p.y) / glm::length(c.p);
    if ((1 - c.warp) + std::pow(std::max(sum, 0.0), 1 / c.exponent) * c.warp < 1.0 / 128 || sum < 1e-3) continue;
    const double w = footprint(rng, 1);
    const double mapped = w * glm::length(c.phase_gradient(kEyeGradientStep));
    const double got = filteredeye(c.p, c.fuzz, c.gap, c.thickness, c.warp, c.exponent, w);
    const double want = filteredspte(-0.5 * c.thickness, 0.5 * c.thickness, c.fuzz, c.period(c.p), c.s(c.p), mapped);
    INFO("p=(" << c.p.x << ", " << c.p.y << ") fuzz=" << c.fuzz << " gap=" << c.gap << " thickness=" << c.thickness
               << " warp=" << c.warp << " exponent=" << c.exponent << " width=" << w << " mapped=" << mapped);
    REQUIRE(std::fabs(got - want) <= kEyeFootprintAbs);
  }
}

// filteredeye treats the ring phase as linear over the footprint and the period as constant. Along
// a line the true pattern is 1 - smoothstep of d = P(t) tri(phi(t)) (tri: the distance to the
// nearest integer, at most 1/2), the linearised one of P0 tri(phi0 + |grad phi| t), so the two differ
// by at most the ramp's slope 1.5 / fuzz times sup |P(t) - P0| / 2 + P0 |phi(t) - phi_lin(t)|, and so
// do their box means. The sup is taken over kEyeLineSamples points of the window (the deviations are
// smooth, near quadratic in t, over windows this short); kEyeLineSlack covers the integrator.
constexpr int kEyeLineSamples = 33;
constexpr double kEyeLineSlack = 1e-9;

TEST_CASE("filteredeye: within the linearisation bound of the box integral of eye along the phase gradient",
          "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 6);
  int tested = 0;
  for (int i = 0; i < kBoxTrials / 10; ++i) {
    const EyeCase c = random_eye(rng);
    const glm::dvec2 g = c.phase_gradient(kEyeGradientStep);
    const glm::dvec2 dir = g / glm::length(g);
    const double w = footprint(rng, 0.05);
    // The footprint's image in s: at most a quarter of a ring, and a window short against r.
    const double p0 = c.period(c.p), s0 = c.s(c.p);
    if (w * glm::length(g) > 0.25 * p0 || glm::length(c.p) < 8 * w) continue;
    double deviation = 0;
    for (int k = 0; k < kEyeLineSamples; ++k) {
      const double t = w * (double(k) / (kEyeLineSamples - 1) - 0.5);
      const glm::dvec2 q = c.p + t * dir;
      const double pt = c.period(q);
      const double linear = (s0 + glm::length(g) * t) / p0;
      deviation = std::max(deviation, 0.5 * std::fabs(pt - p0) + p0 * std::fabs(c.s(q) / pt - linear));
    }
    const double bound = 1.5 / c.fuzz * deviation + kEyeLineSlack;
    const double got = filteredeye(c.p, c.fuzz, c.gap, c.thickness, c.warp, c.exponent, w);
    const double want = box_mean(
        [&](double t) { return eye(glm::dvec2(c.p + t * dir), c.fuzz, c.gap, c.thickness, c.warp, c.exponent); }, 0, w,
        w / 64);
    INFO("p=(" << c.p.x << ", " << c.p.y << ") fuzz=" << c.fuzz << " gap=" << c.gap << " thickness=" << c.thickness
               << " warp=" << c.warp << " exponent=" << c.exponent << " width=" << w << " got=" << got
               << " want=" << want << " bound=" << bound);
    REQUIRE(std::fabs(got - want) <= bound);
    ++tested;
  }
  CHECK(tested > kBoxTrials / 40);
}

TEMPLATE_TEST_CASE("filtered patterns: width 0, denormal or NaN is the unfiltered function bit for bit",
                   "[pattern][filtered]", float, double) {
  using T = TestType;
  using V = glm::vec<2, T>;
  std::mt19937_64 rng(criminowl::test::kSeed + 7);
  const T widths[] = {T(0), -T(0), T(1e-40), std::numeric_limits<T>::quiet_NaN()};
  for (int i = 0; i < kRandomTrials / 10; ++i) {
    const T a = T(uniform(rng, -2, 2)), b = T(uniform(rng, -2, 2)), c = T(uniform(rng, -2, 2)),
            d = T(uniform(rng, -2, 2));
    const T p = T(uniform(rng, 0.25, 4)), x = T(uniform(rng, -8, 8)), f = T(uniform(rng, 0, 1));
    const V q(a, b);
    for (T w : widths) {
      INFO("a=" << a << " b=" << b << " c=" << c << " d=" << d << " period=" << p << " x=" << x << " width=" << w);
      CHECK(filteredsmoothstep(a, b, x, w) == safesmoothstep(a, b, x));
      CHECK(filteredsmoothpulse(a, b, c, d, x, w) == smoothpulse(a, b, c, d, x));
      CHECK(filteredsmoothpulsetrain(a, b, c, d, p, x, w) == smoothpulsetrain(a, b, c, d, p, x));
      CHECK(filteredspte(a, b, f, p, x, w) == spte(a, b, f, p, x));
      CHECK(filteredconcentric(q, f, c, d, w) == concentric(q, f, c, d));
      CHECK(filteredeye(q, f, T(0.2), T(0.3), T(0.7), p, w) == eye(q, f, T(0.2), T(0.3), T(0.7), p));
    }
  }
}

TEST_CASE("filtered patterns: a footprint a little wider than 0 moves the value continuously", "[pattern][filtered]") {
  // Where the unfiltered function is smooth, a window of kTinyWidth changes it by its curvature
  // times w^2 / 24 (below 1e-12 here); across a hard edge, by the share of the window past it.
  std::mt19937_64 rng(criminowl::test::kSeed + 8);
  for (int i = 0; i < kRandomTrials / 10; ++i) {
    const double e0 = uniform(rng, -2, 0), e1 = e0 + uniform(rng, 0.1, 2), x = uniform(rng, -3, 3);
    const double p = uniform(rng, 0.5, 4), fuzz = uniform(rng, 0.1, 0.5);
    INFO("edge0=" << e0 << " edge1=" << e1 << " x=" << x << " period=" << p << " fuzz=" << fuzz);
    CHECK(std::fabs(filteredsmoothstep(e0, e1, x, kTinyWidth) - safesmoothstep(e0, e1, x)) <= 1e-12);
    CHECK(std::fabs(filteredspte(e0, e1, fuzz, p, x, kTinyWidth) - spte(e0, e1, fuzz, p, x)) <= 1e-12);
  }
}

TEST_CASE("filtered patterns: a footprint of many periods sees the mean, the duty cycle", "[pattern][filtered]") {
  std::mt19937_64 rng(criminowl::test::kSeed + 9);
  for (int i = 0; i < kRandomTrials / 10; ++i) {
    const double p = uniform(rng, 0.25, 4), x = uniform(rng, -8, 8);
    // spte with ramps inside the period: the mean of a pulse of 50% width edge1 - edge0 over a
    // period is (edge1 - edge0) / period, whatever the fuzz (the ramps are centred on the edges).
    const double width = uniform(rng, 0.05, 0.5) * p, fuzz = uniform(rng, 0, 0.4) * std::min(width, p - width);
    const double edge0 = uniform(rng, -1, 1), edge1 = edge0 + width;
    // With W periods in the window the remainder's share is below 1 / W.
    for (double periods : {1e3, 1e5, 1e7}) {
      const double w = periods * p + uniform(rng, 0, p);
      INFO("edge0=" << edge0 << " edge1=" << edge1 << " fuzz=" << fuzz << " period=" << p << " x=" << x
                    << " width=" << w);
      CHECK(std::fabs(filteredspte(edge0, edge1, fuzz, p, x, w) - width / p) <= 1 / periods);
      CHECK(std::fabs(filteredconcentric(glm::dvec2(x, 0.5), fuzz, p - width, width, w) - width / p) <= 1 / periods);
    }
    // Beyond kFilterMaxPeriods periods: exactly the mean over one period.
    CHECK(filteredspte(edge0, edge1, fuzz, p, x, 1e9 * p) == filteredspte(edge0, edge1, fuzz, p, 0.5 * p, p));
    // The pulse train: smoothpulse's area (e2 + e3 - e0 - e1) / 2 over the period.
    const double e0 = 0.1 * p, e1 = 0.2 * p, e2 = 0.5 * p, e3 = 0.7 * p;
    const double area = 0.5 * (e2 + e3 - e0 - e1);
    CHECK(std::fabs(filteredsmoothpulsetrain(e0, e1, e2, e3, p, x, 1e5 * p + 0.3 * p) - area / p) <= 1e-5);
  }
  // A single step seen through an infinite window: half of it.
  CHECK(filteredsmoothstep(0.2, 0.6, 0.3, kInf) == Approx(0.5).margin(1e-12));
  CHECK(filteredsmoothstep(0.2f, 0.6f, 0.3f, std::numeric_limits<float>::infinity()) == Approx(0.5f).margin(1e-6));
}

TEMPLATE_TEST_CASE("filtered patterns: a negative width is its magnitude, bit for bit", "[pattern][filtered]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 rng(criminowl::test::kSeed + 10);
  for (int i = 0; i < kRandomTrials / 10; ++i) {
    const T a = T(uniform(rng, -2, 2)), b = T(uniform(rng, -2, 2)), p = T(uniform(rng, 0.25, 4)),
            x = T(uniform(rng, -8, 8));
    const T w = T(uniform(rng, 0, 8)), f = T(uniform(rng, 0, 1));
    INFO("a=" << a << " b=" << b << " period=" << p << " x=" << x << " width=" << w);
    CHECK(filteredsmoothstep(a, b, x, -w) == filteredsmoothstep(a, b, x, w));
    CHECK(filteredspte(a, b, f, p, x, -w) == filteredspte(a, b, f, p, x, w));
    CHECK(filteredconcentric(glm::vec<2, T>(a, b), f, p, T(0.2), -w) ==
          filteredconcentric(glm::vec<2, T>(a, b), f, p, T(0.2), w));
  }
}

TEMPLATE_TEST_CASE("filtered patterns: result lies in [0, 1] for random and wild inputs", "[pattern][filtered]", float,
                   double) {
  using T = TestType;
  using V = glm::vec<2, T>;
  std::mt19937_64 rng(criminowl::test::kSeed + 11);
  for (int i = 0; i < kRandomTrials; ++i) {
    T v[8];
    for (T& e : v) e = T(wild(rng));
    const T out[] = {filteredsmoothstep(v[0], v[1], v[2], v[3]),
                     filteredsmoothpulse(v[0], v[1], v[2], v[3], v[4], v[5]),
                     filteredsmoothpulsetrain(v[0], v[1], v[2], v[3], v[4], v[5], v[6]),
                     filteredspte(v[0], v[1], v[2], v[3], v[4], v[5]),
                     filteredconcentric(V(v[0], v[1]), v[2], v[3], v[4], v[5]),
                     filteredeye(V(v[0], v[1]), v[2], v[3], v[4], v[5], v[6], v[7])};
    for (T o : out) {
      INFO("inputs " << v[0] << " " << v[1] << " " << v[2] << " " << v[3] << " " << v[4] << " " << v[5] << " " << v[6]
                     << " " << v[7] << " -> " << o);
      REQUIRE(o >= T(0));
      REQUIRE(o <= T(1));
    }
  }
}

TEST_CASE("filtered patterns: registered extremes give finite results in [0, 1] on gl and gl-frag, and pass check",
          "[pattern][filtered][gpu]") {
  GpuRunner* gpu = criminowl::test::gpu_or_skip();
  if (!gpu) return;
  for (const char* name : {"filteredsmoothstep", "filteredsmoothpulse", "filteredsmoothpulsetrain", "filteredspte",
                           "filteredconcentric", "filteredeye"}) {
    const FunctionSpec& spec = library_registry().get(name);
    std::vector<std::vector<double>> rows;
    for (const auto& e : spec.input_domain.extremes) rows.push_back(e.values);
    for (Backend backend : {Backend::Gl, Backend::GlFrag})
      criminowl::test::require_finite_in_range(spec, backend, rows, 0, 1, gpu);
    criminowl::test::require_check_passes(spec, *gpu);
  }
}
