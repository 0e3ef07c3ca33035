// Registers the pattern functions (glsl/criminowl/pattern/): Gritz's pulses, the concentric rings
// and the owl eye. Domains are where the tolerances hold (see each function's doc block); the
// extremes are checked for finiteness and range on every backend.
#include <algorithm>
#include <limits>

#include "criminowl/pattern/concentric.hpp"
#include "criminowl/pattern/eye.hpp"
#include "criminowl/pattern/filteredconcentric.hpp"
#include "criminowl/pattern/filteredeye.hpp"
#include "criminowl/pattern/filteredsmoothpulse.hpp"
#include "criminowl/pattern/filteredsmoothpulsetrain.hpp"
#include "criminowl/pattern/filteredsmoothstep.hpp"
#include "criminowl/pattern/filteredspte.hpp"
#include "criminowl/pattern/smoothpulse.hpp"
#include "criminowl/pattern/smoothpulsetrain.hpp"
#include "criminowl/pattern/spte.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances.hpp"

namespace criminowl::harness {

namespace {
constexpr double kHuge = 1e30;
constexpr double kFltMaxD = 3.4028234663852886e38;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A footprint drawn from [0, 1) of the domain, cubed and scaled: widths from 0 to `widest`, most
// of them small (a third below widest / 27), as the pixels of a pattern seen at a distance are.
void footprint(double& v, double widest) { v = widest * v * v * v; }

void register_filtered_pattern(Registry& registry);
}  // namespace

void register_pattern(Registry& registry) {
  registry.add(define<float(float, float, float, float, float)>(
                   "smoothpulse", "criminowl/pattern/smoothpulse.glsl", {"e0", "e1", "e2", "e3", "x"},
                   [](auto e0, auto e1, auto e2, auto e3, auto x) { return criminowl::smoothpulse(e0, e1, e2, e3, x); })
                   .describe("smoothstep(e0,e1,x) - smoothstep(e2,e3,x), clamped at 0 (Gritz)")
                   .domain({{-4, 4}, {-4, 4}, {-4, 4}, {-4, 4}, {-4, 4}})
                   .canonicalize([](double* v) { std::sort(v, v + 4); })
                   .extreme("reversed edges", {3, 2, 1, 0, 1.5})
                   .extreme("all edges equal", {1, 1, 1, 1, 1})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kSmoothpulseAbs, "two safesmoothstep errors")));

  registry.add(define<float(float, float, float, float, float, float)>(
                   "smoothpulsetrain", "criminowl/pattern/smoothpulsetrain.glsl",
                   {"e0", "e1", "e2", "e3", "period", "x"},
                   [](auto e0, auto e1, auto e2, auto e3, auto period, auto x) {
                     return criminowl::smoothpulsetrain(e0, e1, e2, e3, period, x);
                   })
                   .describe("smoothpulse on x wrapped into [0, period]; period <= 0: one pulse")
                   .domain({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0.25, 4}, {-8, 8}})
                   // Edges inside the period with ramps of at least period/16: where the train is
                   // continuous across the wrap and the tolerance's slope bound holds.
                   .canonicalize([](double* v) {
                     const double p = v[4];
                     v[0] = p * 0.25 * v[0];
                     v[1] = v[0] + p * (1.0 / 16 + 0.2 * v[1]);
                     v[2] = v[1] + p * 0.2 * v[2];
                     v[3] = v[2] + p * (1.0 / 16 + 0.2 * v[3]);
                   })
                   .extreme("period 0", {0.1, 0.2, 0.3, 0.4, 0, 0.25})
                   .extreme("period negative", {0.1, 0.2, 0.3, 0.4, -1, 0.25})
                   .extreme("x huge, period tiny", {0.1, 0.2, 0.3, 0.4, 1e-30, kHuge})
                   .extreme("x -FLT_MAX, period 3", {0.1, 0.2, 0.3, 0.4, 3, -kFltMaxD})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kSmoothpulsetrainAbs,
                                                  "0.5 ULP of |x|<=8 in the wrap times slope <= 96, doubled")));

  registry.add(
      define<float(float, float, float, float, float)>(
          "spte", "criminowl/pattern/spte.glsl", {"edge0", "edge1", "fuzz", "period", "x"},
          [](auto e0, auto e1, auto fuzz, auto period, auto x) { return criminowl::spte(e0, e1, fuzz, period, x); })
          .describe("pulse train, 50% at edge0 and edge1, ramps of width fuzz centred on them")
          .domain({{-1, 1}, {-1, 1}, {0, 1}, {0.25, 4}, {-4, 4}})
          .canonicalize([](double* v) { v[2] = std::max(v[2], v[3] / 16); })
          .extreme("fuzz 0", {0.2, 0.6, 0, 1, 0.6})
          .extreme("reversed edges", {0.6, 0.2, 0.1, 1, 0.4})
          .extreme("period 0", {0.2, 0.6, 0.1, 0, 0.4})
          .extreme("period negative", {0.2, 0.6, 0.1, -2, 0.4})
          .extreme("edges and x at FLT_MAX", {-kFltMaxD, kFltMaxD, kFltMaxD, 1, kFltMaxD})
          .extreme("x - centre overflows", {kFltMaxD, kFltMaxD, 1, 1, -kFltMaxD})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kSpteAbs, "1 ULP of |x - c| <= 5 times slope <= 96")));

  registry.add(
      define<float(glm::vec2, float, float, float)>(
          "concentric", "criminowl/pattern/concentric.glsl", {"p", "fuzz", "gap", "thickness"},
          [](auto p, auto fuzz, auto gap, auto thickness) { return criminowl::concentric(p, fuzz, gap, thickness); })
          .describe("rings of width thickness, gap apart, centred on r = k (gap + thickness)")
          .domain({{-4, 4}, {-4, 4}, {0.05, 0.5}, {0.05, 1}, {0.05, 1}})
          .extreme("centre", {0, 0, 0.1, 0.3, 0.2})
          .extreme("tiny p", {1e-30, -1e-30, 0.1, 0.3, 0.2})
          .extreme("huge p", {kHuge, -kHuge, 0.1, 0.3, 0.2})
          .extreme("p at FLT_MAX", {kFltMaxD, kFltMaxD, 0.1, 0.3, 0.2})
          .extreme("fuzz 0", {0.3, 0.4, 0, 0.3, 0.2})
          .extreme("gap and thickness 0", {0.3, 0.4, 0.1, 0, 0})
          .extreme("gap and thickness negative", {0.3, 0.4, 0.1, -1, -1})
          .extreme("pitch overflows", {1, 1, 0.1, kFltMaxD, kFltMaxD})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kConcentricAbs, "r: 3 ULP of r <= 5.7 times slope <= 30")));

  registry.add(define<float(glm::vec2, float, float, float, float, float)>(
                   "eye", "criminowl/pattern/eye.glsl", {"p", "fuzz", "gap", "thickness", "warp", "exponent"},
                   [](auto p, auto fuzz, auto gap, auto thickness, auto warp, auto exponent) {
                     return criminowl::eye(p, fuzz, gap, thickness, warp, exponent);
                   })
                   .describe("owl-eye rings: period g*mix(1, sum^(1/e), warp) over r^(1/e), sum=(x+y)/r")
                   .domain({{-2, 2}, {-2, 2}, {0.05, 0.5}, {0.05, 1}, {0.05, 1}, {0, 1}, {0.5, 2}})
                   .extreme("centre", {0, 0, 0.1, 0.3, 0.2, 1, 1})
                   .extreme("tiny p", {1e-30, 1e-30, 0.1, 0.3, 0.2, 1, 1})
                   .extreme("huge p", {-kHuge, kHuge, 0.1, 0.3, 0.2, 1, 1})
                   .extreme("x = -y at warp 1", {0.7, -0.7, 0.1, 0.3, 0.2, 1, 1})
                   .extreme("negative quadrant", {-0.5, -0.9, 0.1, 0.3, 0.2, 1, 1})
                   .extreme("exponent 0", {0.5, 0.9, 0.1, 0.3, 0.2, 1, 0})
                   .extreme("exponent tiny", {0.5, 0.9, 0.1, 0.3, 0.2, 1, 1e-30})
                   .extreme("exponent negative", {0.5, 0.9, 0.1, 0.3, 0.2, 1, -2})
                   .extreme("warp above 1", {0.5, -0.45, 0.1, 0.3, 0.2, 3, 1})
                   .extreme("warp below 0", {0.5, 0.9, 0.1, 0.3, 0.2, -2, 1})
                   .extreme("fuzz 0", {0.5, 0.9, 0, 0.3, 0.2, 0.5, 1.5})
                   .extreme("r^(1/e) overflows", {1e20, 1e20, 0.1, 0.3, 0.2, 0.5, 0.0625})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kEyeAbs,
                                                  "pow: 1.6e-6 relative on r^(1/e) <= 8 and the period, slope <= 30")));

  register_filtered_pattern(registry);
}

namespace {

// The filtered patterns: each unfiltered function's domain with a footprint from 0 to a few of its
// features wide (cubed: most footprints small), the footprint's guards as extremes.
void register_filtered_pattern(Registry& registry) {
  registry.add(define<float(float, float, float, float)>(
                   "filteredsmoothstep", "criminowl/pattern/filteredsmoothstep.glsl", {"edge0", "edge1", "x", "width"},
                   [](auto e0, auto e1, auto x, auto w) { return criminowl::filteredsmoothstep(e0, e1, x, w); })
                   .describe("safesmoothstep box-filtered over [x - width/2, x + width/2], closed form")
                   .domain({{-4, 4}, {-4, 4}, {-4, 4}, {0, 1}})
                   .canonicalize([](double* v) { footprint(v[3], 8); })
                   .extreme("width 0", {0.2, 0.6, 0.3, 0})
                   .extreme("width negative", {0.2, 0.6, 0.3, -0.25})
                   .extreme("width infinite", {0.2, 0.6, 0.3, kInf})
                   .extreme("width FLT_MAX", {0.2, 0.6, 0.3, kFltMaxD})
                   .extreme("width denormal", {0.2, 0.6, 0.3, 1e-40})
                   .extreme("equal edges", {0.5, 0.5, 0.45, 0.25})
                   .extreme("reversed edges", {0.6, 0.2, 0.4, 0.1})
                   .extreme("x huge", {0.2, 0.6, kHuge, 0.5})
                   .extreme("edges a float range apart", {-kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kFilteredSmoothstepAbs,
                                                  "safesmoothstep's and the pieces' 8 ULP; filtered slope <= 1.5")));

  registry.add(define<float(float, float, float, float, float, float)>(
                   "filteredsmoothpulse", "criminowl/pattern/filteredsmoothpulse.glsl",
                   {"e0", "e1", "e2", "e3", "x", "width"},
                   [](auto e0, auto e1, auto e2, auto e3, auto x, auto w) {
                     return criminowl::filteredsmoothpulse(e0, e1, e2, e3, x, w);
                   })
                   .describe("smoothpulse box-filtered over [x - width/2, x + width/2]")
                   .domain({{-4, 4}, {-4, 4}, {-4, 4}, {-4, 4}, {-4, 4}, {0, 1}})
                   .canonicalize([](double* v) {
                     std::sort(v, v + 4);
                     footprint(v[5], 8);
                   })
                   .extreme("reversed edges", {3, 2, 1, 0, 1.5, 0.5})
                   .extreme("all edges equal", {1, 1, 1, 1, 1, 0.5})
                   .extreme("width 0", {0, 1, 2, 3, 0.5, 0})
                   .extreme("width infinite", {0, 1, 2, 3, 0.5, kInf})
                   .extreme("width negative", {0, 1, 2, 3, 0.5, -1})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kFilteredSmoothpulseAbs, "two filteredsmoothstep errors")));

  registry.add(define<float(float, float, float, float, float, float, float)>(
                   "filteredsmoothpulsetrain", "criminowl/pattern/filteredsmoothpulsetrain.glsl",
                   {"e0", "e1", "e2", "e3", "period", "x", "width"},
                   [](auto e0, auto e1, auto e2, auto e3, auto period, auto x, auto w) {
                     return criminowl::filteredsmoothpulsetrain(e0, e1, e2, e3, period, x, w);
                   })
                   .describe("smoothpulsetrain box-filtered: whole periods' mean plus the remainder")
                   .domain({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0.25, 4}, {-8, 8}, {0, 1}})
                   // smoothpulsetrain's edges (inside the period, ramps >= period/16), and
                   // footprints up to four periods.
                   .canonicalize([](double* v) {
                     const double p = v[4];
                     v[0] = p * 0.25 * v[0];
                     v[1] = v[0] + p * (1.0 / 16 + 0.2 * v[1]);
                     v[2] = v[1] + p * 0.2 * v[2];
                     v[3] = v[2] + p * (1.0 / 16 + 0.2 * v[3]);
                     footprint(v[6], 4 * p);
                   })
                   .extreme("period 0", {0.1, 0.2, 0.3, 0.4, 0, 0.25, 0.1})
                   .extreme("period negative", {0.1, 0.2, 0.3, 0.4, -1, 0.25, 0.1})
                   .extreme("x huge, period tiny", {0.1, 0.2, 0.3, 0.4, 1e-30, kHuge, 0.1})
                   .extreme("x -FLT_MAX, period 3", {0.1, 0.2, 0.3, 0.4, 3, -kFltMaxD, 0.1})
                   .extreme("width 0", {0.1, 0.2, 0.3, 0.4, 1, 0.25, 0})
                   .extreme("width infinite", {0.1, 0.2, 0.3, 0.4, 1, 0.25, kInf})
                   .extreme("width 2^30 periods", {0.1, 0.2, 0.3, 0.4, 1, 0.25, 1073741824.0})
                   .extreme("width an exact multiple of the period", {0.1, 0.2, 0.3, 0.4, 0.5, 0.25, 1.5})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kFilteredSmoothpulsetrainAbs,
                                                  "smoothpulsetrain's: the filtered slope is at most the unfiltered")));

  registry.add(define<float(float, float, float, float, float, float)>(
                   "filteredspte", "criminowl/pattern/filteredspte.glsl",
                   {"edge0", "edge1", "fuzz", "period", "x", "width"},
                   [](auto e0, auto e1, auto fuzz, auto period, auto x, auto w) {
                     return criminowl::filteredspte(e0, e1, fuzz, period, x, w);
                   })
                   .describe("spte box-filtered: folded at the pulse centres and midpoints")
                   .domain({{-1, 1}, {-1, 1}, {0, 1}, {0.25, 4}, {-4, 4}, {0, 1}})
                   .canonicalize([](double* v) {
                     v[2] = std::max(v[2], v[3] / 16);
                     footprint(v[5], 4 * v[3]);
                   })
                   .extreme("fuzz 0", {0.2, 0.6, 0, 1, 0.6, 0.1})
                   .extreme("reversed edges", {0.6, 0.2, 0.1, 1, 0.4, 0.1})
                   .extreme("period 0", {0.2, 0.6, 0.1, 0, 0.4, 0.3})
                   .extreme("period negative", {0.2, 0.6, 0.1, -2, 0.4, 0.3})
                   .extreme("edges and x at FLT_MAX", {-kFltMaxD, kFltMaxD, kFltMaxD, 1, kFltMaxD, 1})
                   .extreme("x - centre overflows", {kFltMaxD, kFltMaxD, 1, 1, -kFltMaxD, 1})
                   .extreme("width 0", {0.2, 0.6, 0.1, 1, 0.4, 0})
                   .extreme("width infinite", {0.2, 0.6, 0.1, 1, 0.4, kInf})
                   .extreme("width negative", {0.2, 0.6, 0.1, 1, 0.4, -0.5})
                   .extreme("width FLT_MAX, period tiny", {0.2, 0.6, 0.1, 1e-30, 0.4, kFltMaxD})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kFilteredSpteAbs,
                                                  "spte's: the filtered slope is at most the unfiltered")));

  registry.add(define<float(glm::vec2, float, float, float, float)>(
                   "filteredconcentric", "criminowl/pattern/filteredconcentric.glsl",
                   {"p", "fuzz", "gap", "thickness", "width"},
                   [](auto p, auto fuzz, auto gap, auto thickness, auto w) {
                     return criminowl::filteredconcentric(p, fuzz, gap, thickness, w);
                   })
                   .describe("concentric box-filtered along the radius over the footprint width")
                   .domain({{-4, 4}, {-4, 4}, {0.05, 0.5}, {0.05, 1}, {0.05, 1}, {0, 1}})
                   .canonicalize([](double* v) { footprint(v[5], 4); })
                   .extreme("centre", {0, 0, 0.1, 0.3, 0.2, 0.1})
                   .extreme("huge p", {kHuge, -kHuge, 0.1, 0.3, 0.2, 0.1})
                   .extreme("fuzz 0", {0.3, 0.4, 0, 0.3, 0.2, 0.05})
                   .extreme("gap and thickness 0", {0.3, 0.4, 0.1, 0, 0, 0.1})
                   .extreme("width 0", {0.3, 0.4, 0.1, 0.3, 0.2, 0})
                   .extreme("width infinite", {0.3, 0.4, 0.1, 0.3, 0.2, kInf})
                   .extreme("width negative", {0.3, 0.4, 0.1, 0.3, 0.2, -0.1})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kFilteredConcentricAbs,
                                                  "concentric's: the filtered slope is at most the unfiltered")));

  registry.add(
      define<float(glm::vec2, float, float, float, float, float, float)>(
          "filteredeye", "criminowl/pattern/filteredeye.glsl",
          {"p", "fuzz", "gap", "thickness", "warp", "exponent", "width"},
          [](auto p, auto fuzz, auto gap, auto thickness, auto warp, auto exponent, auto w) {
            return criminowl::filteredeye(p, fuzz, gap, thickness, warp, exponent, w);
          })
          .describe("eye box-filtered: the footprint mapped to the ring phase by its gradient")
          .domain({{-2, 2}, {-2, 2}, {0.05, 0.5}, {0.05, 1}, {0.05, 1}, {0, 1}, {0.5, 2}, {0, 1}})
          .canonicalize([](double* v) { footprint(v[7], 1); })
          .extreme("centre", {0, 0, 0.1, 0.3, 0.2, 1, 1, 0.1})
          .extreme("tiny p", {1e-30, 1e-30, 0.1, 0.3, 0.2, 1, 1, 0.1})
          .extreme("huge p", {-kHuge, kHuge, 0.1, 0.3, 0.2, 1, 1, 0.1})
          .extreme("x = -y at warp 1", {0.7, -0.7, 0.1, 0.3, 0.2, 1, 1, 0.01})
          .extreme("exponent tiny", {0.5, 0.9, 0.1, 0.3, 0.2, 1, 1e-30, 0.01})
          .extreme("r^(1/e) overflows", {1e20, 1e20, 0.1, 0.3, 0.2, 0.5, 0.0625, 0.01})
          .extreme("width 0", {0.5, 0.9, 0.1, 0.3, 0.2, 1, 1, 0})
          .extreme("width infinite", {0.5, 0.9, 0.1, 0.3, 0.2, 1, 1, kInf})
          .extreme("width negative", {0.5, 0.9, 0.1, 0.3, 0.2, 1, 1, -0.01})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kFilteredEyeAbs, "eye's: the filtered slope is at most the unfiltered")));
}

}  // namespace

}  // namespace criminowl::harness
