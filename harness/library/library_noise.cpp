// Registers the noise functions (glsl/criminowl/noise/): gradient noise on the pcg3d lattice hash,
// fbm, turbulence, slicednoise and strands. pcg3d itself is not registered: its result is a uvec3
// and the registry's results are float; tests/noise/pcg3d_test.cpp checks it bit for bit instead.
// Domains are where the tolerances hold (see each function's doc block); the extremes are checked
// for finiteness and range on every backend.
#include <algorithm>
#include <cmath>

#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/fbmd.hpp"
#include "criminowl/noise/fbmdfiltered.hpp"
#include "criminowl/noise/fbmfiltered.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "criminowl/noise/turbulenced.hpp"
#include "criminowl/noise/gradientnoise.hpp"
#include "criminowl/noise/slicednoise.hpp"
#include "criminowl/noise/strands.hpp"
#include "criminowl/noise/turbulence.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances_noise.hpp"
#include "harness/library/widening_noise.hpp"

namespace criminowl::harness {

namespace {

constexpr double kHuge = 1e30;
constexpr double kFltMaxD = 3.4028234663852886e38;
// The half-width of the checked box of gradientnoise, fbm and turbulence, in cells.
constexpr double kNoiseBox = 64;
// fbm and turbulence are checked where the finest octave's coordinates stay within this many cells:
// there float resolves 2^-16 of a cell, and the tolerance's derivation holds (see fbm.glsl).
constexpr double kFinestOctaveReach = 256;

// Shrinks p (components 0..2, drawn in [-kNoiseBox, kNoiseBox]) so that |p| lacunarity^(n - 1) <=
// kFinestOctaveReach, n = ceil(octaves) the octaves fbm evaluates (components 3 and 4).
void limit_finest_octave(double* v) {
  const double used = std::ceil(std::clamp(v[3], 0.0, double(criminowl::kNoiseMaxOctaves)));
  if (used < 2) return;
  const double reach = kNoiseBox * std::pow(v[4], used - 1);
  if (reach <= kFinestOctaveReach) return;
  const double shrink = kFinestOctaveReach / reach;
  for (int k = 0; k < 3; ++k) v[k] *= shrink;
}

// The extremes that fbm and turbulence share: octaves, lacunarity and gain at and beyond their
// clamps, and p where p * frequency overflows.
FunctionSpec& octave_extremes(FunctionSpec& spec) {
  return spec.extreme("octaves 0", {0.3, 0.6, 0.9, 0, 2, 0.5})
      .extreme("octaves 12", {0.3, 0.6, 0.9, 12, 2, 0.5})
      .extreme("octaves 1e30", {0.3, 0.6, 0.9, kHuge, 2, 0.5})
      .extreme("octaves negative", {0.3, 0.6, 0.9, -3, 2, 0.5})
      .extreme("octaves fractional", {0.3, 0.6, 0.9, 3.999, 2, 0.5})
      .extreme("lacunarity 1", {0.3, 0.6, 0.9, 12, 1, 1})
      .extreme("lacunarity 0", {0.3, 0.6, 0.9, 12, 0, 1})
      .extreme("lacunarity negative", {0.3, 0.6, 0.9, 12, -2, 1})
      .extreme("lacunarity huge", {0.3, 0.6, 0.9, 12, kHuge, 0.5})
      .extreme("lacunarity FLT_MAX", {0.3, 0.6, 0.9, 12, kFltMaxD, 1})
      .extreme("gain 0", {0.3, 0.6, 0.9, 12, 2, 0})
      .extreme("gain 1", {0.3, 0.6, 0.9, 12, 2, 1})
      .extreme("gain negative", {0.3, 0.6, 0.9, 12, 2, -0.5})
      .extreme("gain huge", {0.3, 0.6, 0.9, 12, 2, kHuge})
      .extreme("p tiny", {1e-30, -1e-30, 1e-30, 12, 2, 0.5})
      .extreme("p huge", {kHuge, -kHuge, kHuge, 12, 2, 0.5})
      .extreme("p * frequency overflows", {kFltMaxD, -kFltMaxD, 1e38, 12, 16, 1})
      .extreme("p at FLT_MAX, lacunarity 1", {kFltMaxD, kFltMaxD, -kFltMaxD, 12, 1, 1});
}

// What fbmfiltered and turbulencefiltered share: fbm's domain with a footprint from 0 to half a
// cell of the first octave, cubed (most small, as the pixels of a surface seen at a distance are),
// and the footprint's extremes (octaves 8, lacunarity 2).
FunctionSpec& footprint_noise(FunctionSpec& spec) {
  return spec
      .domain(
          {{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {0, 12}, {1, 4}, {0, 1}, {0, 1}})
      .canonicalize([](double* v) {
        limit_finest_octave(v);
        v[6] = 0.5 * v[6] * v[6] * v[6];
      })
      .extreme("footprint 0", {0.3, 0.6, 0.9, 8, 2, 0.5, 0})
      .extreme("footprint negative", {0.3, 0.6, 0.9, 8, 2, 0.5, -0.01})
      .extreme("footprint denormal", {0.3, 0.6, 0.9, 8, 2, 0.5, 1e-40})
      .extreme("footprint huge", {0.3, 0.6, 0.9, 8, 2, 0.5, kHuge})
      .extreme("footprint FLT_MAX", {0.3, 0.6, 0.9, 8, 2, 0.5, kFltMaxD})
      .extreme("footprint FLT_MAX, lacunarity 16", {0.3, 0.6, 0.9, 12, 16, 1, kFltMaxD})
      .extreme("p huge", {kHuge, -kHuge, kHuge, 8, 2, 0.5, 0.01})
      .extreme("p * frequency overflows", {kFltMaxD, -kFltMaxD, 1e38, 12, 16, 1, 1e-30});
}

// What fbmdfiltered and turbulencedfiltered share: fbmd's domain (octaves <= 8, lacunarity <= 2,
// where kFbmdAbs holds) with a footprint from 0 to half a cell of the first octave, cubed, and the
// footprint's extremes.
FunctionSpec& footprint_noised(FunctionSpec& spec) {
  return spec
      .domain(
          {{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {0, 8}, {1, 2}, {0, 1}, {0, 1}})
      .canonicalize([](double* v) {
        limit_finest_octave(v);
        v[6] = 0.5 * v[6] * v[6] * v[6];
      })
      .extreme("footprint 0", {0.3, 0.6, 0.9, 8, 2, 0.5, 0})
      .extreme("footprint negative", {0.3, 0.6, 0.9, 8, 2, 0.5, -0.01})
      .extreme("footprint denormal", {0.3, 0.6, 0.9, 8, 2, 0.5, 1e-40})
      .extreme("footprint huge", {0.3, 0.6, 0.9, 8, 2, 0.5, kHuge})
      .extreme("footprint FLT_MAX", {0.3, 0.6, 0.9, 8, 2, 0.5, kFltMaxD})
      .extreme("p huge", {kHuge, -kHuge, kHuge, 8, 2, 0.5, 0.01});
}

}  // namespace

void register_noise(Registry& registry) {
  registry.add(
      define<float(glm::vec3)>("gradientnoise", "criminowl/noise/gradientnoise.glsl", {"p"},
                               [](auto p) { return criminowl::gradientnoise(p); })
          .describe("3D Perlin gradient noise (quintic fade, pcg3d lattice), period 65536 cells, |n| <= 0.99905")
          .domain({{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}})
          .extreme("lattice point", {3, -7, 12})
          .extreme("just below a lattice point (f rounds to 1)", {-1e-30, 5, -1e-30})
          .extreme("one period out", {65536.5, -65535.5, 131072.25})
          .extreme("beyond 2^24: every float an integer", {16777218, -33554436, 1e10})
          .extreme("mixed huge and tiny", {kHuge, -1e-30, 1e-30})
          .extreme("mixed FLT_MAX", {kFltMaxD, -kFltMaxD, 0.5})
          .magnitude_sweep()
          .result_range(-1, 1)
          .tolerance(
              Tolerance::absolute(tol::kGradientnoiseAbs, "3 fades off 1.15e-6 times |b - a| <= 4, lerps and d 34 u")));

  FunctionSpec fbm =
      define<float(glm::vec3, float, float, float)>(
          "fbm", "criminowl/noise/fbm.glsl", {"p", "octaves", "lacunarity", "gain"},
          [](auto p, auto octaves, auto lacunarity, auto gain) { return criminowl::fbm(p, octaves, lacunarity, gain); })
          .describe("fractal sum of gradientnoise octaves, normalised (weighted mean): [-1, 1]")
          .domain({{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {0, 12}, {1, 4}, {0, 1}})
          .canonicalize(limit_finest_octave)
          .magnitude_sweep()
          .result_range(-1, 1)
          .tolerance(Tolerance::absolute(tol::kFbmAbs,
                                         "octave coordinates off 3.47e-4 of a cell (finest within 256), slope 3.615"));
  registry.add(octave_extremes(fbm));

  registry.add(define<glm::vec4(glm::vec3)>("gradientnoised", "criminowl/noise/gradientnoised.glsl", {"p"},
                                            [](auto p) { return criminowl::gradientnoised(p); })
                   .describe("gradientnoise and its analytic gradient: (n, dn/dx, dn/dy, dn/dz)")
                   .domain({{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}})
                   .extreme("lattice point", {3, -7, 12})
                   .extreme("just below a lattice point (f rounds to 1)", {-1e-30, 5, -1e-30})
                   .extreme("one period out", {65536.5, -65535.5, 131072.25})
                   .extreme("mixed FLT_MAX", {kFltMaxD, -kFltMaxD, 0.5})
                   .result_range(-4, 4)
                   .tolerance(Tolerance::absolute(tol::kGradientnoisedAbs,
                                                  "value 2e-5; gradient: three lerps' fades and one fade derivative")));

  FunctionSpec fbmd =
      define<glm::vec4(glm::vec3, float, float, float)>("fbmd", "criminowl/noise/fbmd.glsl",
                                                        {"p", "octaves", "lacunarity", "gain"},
                                                        [](auto p, auto octaves, auto lacunarity, auto gain) {
                                                          return criminowl::fbmd(p, octaves, lacunarity, gain);
                                                        })
          .describe("fbm and its analytic gradient (each octave's times its frequency)")
          .domain({{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {0, 8}, {1, 2}, {0, 1}})
          .canonicalize(limit_finest_octave)
          .tolerance(Tolerance::absolute(tol::kFbmdAbs,
                                         "octave coordinates off (i + 1) 256 u cells, times 3 axes, "
                                         "curvature 40 and frequency <= 128"));
  registry.add(octave_extremes(fbmd));

  FunctionSpec turbulenced =
      define<glm::vec4(glm::vec3, float, float, float)>("turbulenced", "criminowl/noise/turbulenced.glsl",
                                                        {"p", "octaves", "lacunarity", "gain"},
                                                        [](auto p, auto octaves, auto lacunarity, auto gain) {
                                                          return criminowl::turbulenced(p, octaves, lacunarity, gain);
                                                        })
          .describe("turbulence and its analytic gradient (sign(n) dn per octave; 0 on n = 0)")
          .domain({{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {0, 8}, {1, 2}, {0, 1}})
          .canonicalize(limit_finest_octave)
          // A float and a double n of opposite signs near an octave's zero surface flip that
          // octave's gradient: no absolute bound holds there. The widening adds the jump where an
          // octave's double n lies within the float's error of 0 (widening_noise.hpp).
          .tolerance(Tolerance::absolute_each({tol::kTurbulenceAbs, tol::kTurbulencedGradientAbs,
                                               tol::kTurbulencedGradientAbs, tol::kTurbulencedGradientAbs},
                                              "turbulence's value; fbmd's gradient; the jump where a sign may flip")
                         .widened(widening::turbulenced_widening));
  registry.add(octave_extremes(turbulenced));

  FunctionSpec fbmfiltered =
      define<float(glm::vec3, float, float, float, float)>(
          "fbmfiltered", "criminowl/noise/fbmfiltered.glsl", {"p", "octaves", "lacunarity", "gain", "footprint"},
          [](auto p, auto octaves, auto lacunarity, auto gain, auto footprint) {
            return criminowl::fbmfiltered(p, octaves, lacunarity, gain, footprint);
          })
          .describe("fbm with the octaves finer than the footprint faded to their mean (0)")
          .result_range(-1, 1)
          .tolerance(Tolerance::absolute(tol::kFbmAbs, "fbm's: each octave's error weighted by its fade <= 1"));
  registry.add(footprint_noise(fbmfiltered));

  FunctionSpec turbulencefiltered =
      define<float(glm::vec3, float, float, float, float)>(
          "turbulencefiltered", "criminowl/noise/fbmfiltered.glsl", {"p", "octaves", "lacunarity", "gain", "footprint"},
          [](auto p, auto octaves, auto lacunarity, auto gain, auto footprint) {
            return criminowl::turbulencefiltered(p, octaves, lacunarity, gain, footprint);
          })
          .describe("turbulence with the octaves finer than the footprint faded to their mean E|n|")
          .result_range(0, 1)
          .tolerance(
              Tolerance::absolute(tol::kTurbulenceAbs, "turbulence's: each octave's error weighted by its fade"));
  registry.add(footprint_noise(turbulencefiltered));

  FunctionSpec fbmdfiltered =
      define<glm::vec4(glm::vec3, float, float, float, float)>(
          "fbmdfiltered", "criminowl/noise/fbmdfiltered.glsl", {"p", "octaves", "lacunarity", "gain", "footprint"},
          [](auto p, auto octaves, auto lacunarity, auto gain, auto footprint) {
            return criminowl::fbmdfiltered(p, octaves, lacunarity, gain, footprint);
          })
          .describe("fbmd with the octaves finer than the footprint faded (value to 0, gradient with it)")
          .tolerance(Tolerance::absolute(tol::kFbmdAbs, "fbmd's: each octave's error weighted by its fade <= 1"));
  registry.add(footprint_noised(fbmdfiltered));

  FunctionSpec turbulencedfiltered =
      define<glm::vec4(glm::vec3, float, float, float, float)>(
          "turbulencedfiltered", "criminowl/noise/fbmdfiltered.glsl",
          {"p", "octaves", "lacunarity", "gain", "footprint"},
          [](auto p, auto octaves, auto lacunarity, auto gain, auto footprint) {
            return criminowl::turbulencedfiltered(p, octaves, lacunarity, gain, footprint);
          })
          .describe("turbulenced with the octaves finer than the footprint faded (value to E|n|, gradient with it)")
          // turbulenced's: each octave's term weighted by its fade v <= 1, and its widening taken
          // at v = 1 (every octave evaluated), which bounds the faded octaves' jumps v times theirs
          // from above: sound, and a little wider than needed where octaves are faded.
          .tolerance(Tolerance::absolute_each({tol::kTurbulenceAbs, tol::kTurbulencedGradientAbs,
                                               tol::kTurbulencedGradientAbs, tol::kTurbulencedGradientAbs},
                                              "turbulenced's, each octave weighted by its fade <= 1")
                         .widened(widening::turbulenced_widening));
  registry.add(footprint_noised(turbulencedfiltered));

  registry.add(
      define<float(float, float, float, float)>(
          "noiseFadedVariance", "criminowl/noise/fbmdfiltered.glsl", {"octaves", "lacunarity", "gain", "footprint"},
          [](auto octaves, auto lacunarity, auto gain, auto footprint) {
            return criminowl::noiseFadedVariance(octaves, lacunarity, gain, footprint);
          })
          .describe("E|grad|^2 of the octaves a footprint faded out (1.3834 per unit-amplitude octave at f^2)")
          .domain({{0, 12}, {1, 4}, {0, 1}, {0, 1}})
          .canonicalize([](double* v) { v[3] = v[3] * v[3] * v[3]; })
          .extreme("footprint 0", {8, 2, 0.5, 0})
          .extreme("footprint negative", {8, 2, 0.5, -0.1})
          .extreme("footprint FLT_MAX", {8, 2, 0.5, kFltMaxD})
          .extreme("footprint FLT_MAX, lacunarity 16, gain 1", {12, 16, 1, kFltMaxD})
          .extreme("octaves huge", {kHuge, 2, 0.5, 0.01})
          // The fade's smoothstep starts at footprint f = 1/2, where t = (x - 1/2) / 1 cancels:
          // near the start its relative error is unbounded and its absolute one scales with f^2, so
          // no fixed bound fits every octave count and lacunarity; the envelope (cheap here: no
          // noise) follows each sample.
          // Or within the squares a stage may flush (gl-frag's fragment stage flushes denormals).
          .tolerance(Tolerance::derived("the GLSL envelope of the fades' smoothsteps and the squares' sum, or the "
                                        "denormal squares a stage may flush")
                         .or_absolute(tol::kFlushedSquaresAbs)));

  FunctionSpec turbulence =
      define<float(glm::vec3, float, float, float)>("turbulence", "criminowl/noise/turbulence.glsl",
                                                    {"p", "octaves", "lacunarity", "gain"},
                                                    [](auto p, auto octaves, auto lacunarity, auto gain) {
                                                      return criminowl::turbulence(p, octaves, lacunarity, gain);
                                                    })
          .describe("fractal sum of |gradientnoise| octaves, normalised (weighted mean): [0, 1]")
          .domain({{-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {-kNoiseBox, kNoiseBox}, {0, 12}, {1, 4}, {0, 1}})
          .canonicalize(limit_finest_octave)
          .magnitude_sweep()
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kTurbulenceAbs, "fbm's bound: |.| is 1-Lipschitz"));
  registry.add(octave_extremes(turbulence));

  registry.add(
      define<float(glm::vec3, float, float, float)>(
          "slicednoise", "criminowl/noise/slicednoise.glsl", {"p", "octaves", "cap", "fuzz"},
          [](auto p, auto octaves, auto cap, auto fuzz) { return criminowl::slicednoise(p, octaves, cap, fuzz); })
          .describe("safesmoothstep(cap - fuzz, cap, fbm(p, octaves, 2, 0.5)): 1 where fbm >= cap")
          .domain({{-8, 8}, {-8, 8}, {-8, 8}, {0, 12}, {-1, 1}, {0.1, 1}})
          .extreme("fuzz 0: hard slice", {0.3, 0.6, 0.9, 6, 0.1, 0})
          .extreme("fuzz negative", {0.3, 0.6, 0.9, 6, 0.1, -1})
          .extreme("octaves 0, cap 0: fbm = cap", {0.3, 0.6, 0.9, 0, 0, 0.5})
          .extreme("octaves 1e30", {0.3, 0.6, 0.9, kHuge, 0.1, 0.2})
          .extreme("octaves negative", {0.3, 0.6, 0.9, -1, 0.1, 0.2})
          .extreme("cap - fuzz overflows", {0.3, 0.6, 0.9, 6, -kFltMaxD, kFltMaxD})
          .extreme("cap and fuzz at FLT_MAX", {0.3, 0.6, 0.9, 6, kFltMaxD, kFltMaxD})
          .extreme("cap above the range", {0.3, 0.6, 0.9, 6, 2, 0.1})
          .extreme("cap below the range", {0.3, 0.6, 0.9, 6, -2, 0.1})
          .extreme("p * frequency overflows", {kFltMaxD, -kFltMaxD, kFltMaxD, 12, 0.1, 0.2})
          .magnitude_sweep()
          .result_range(0, 1)
          .tolerance(
              Tolerance::absolute(tol::kSlicednoiseAbs, "fbm at lacunarity 2: 1.48e-4, times slope 1.5/fuzz <= 15")));

  registry.add(
      define<float(glm::vec3, float, float, float, float)>("strands", "criminowl/noise/strands.glsl",
                                                           {"p", "yScale", "octaves", "cap", "fuzz"},
                                                           [](auto p, auto yScale, auto octaves, auto cap, auto fuzz) {
                                                             return criminowl::strands(p, yScale, octaves, cap, fuzz);
                                                           })
          .describe("1 - slicednoise(p * (1, yScale, 1), ...): thin lines (0 on the streaks), cracks and veins")
          .domain({{-8, 8}, {-8, 8}, {-8, 8}, {0.125, 4}, {0, 12}, {-1, 1}, {0.1, 1}})
          .extreme("p.y * yScale overflows", {1, kFltMaxD, 1, kFltMaxD, 12, 0.3, 0.1})
          .extreme("p.y * yScale overflows negative", {1, kFltMaxD, 1, -kFltMaxD, 12, 0.3, 0.1})
          .extreme("yScale 0", {0.3, 0.6, 0.9, 0, 6, 0.3, 0.1})
          .extreme("yScale negative", {0.3, 0.6, 0.9, -2, 6, 0.3, 0.1})
          .extreme("fuzz 0", {0.3, 0.6, 0.9, 0.25, 6, 0.3, 0})
          .extreme("fuzz negative", {0.3, 0.6, 0.9, 0.25, 6, 0.3, -1})
          .extreme("cap - fuzz overflows", {0.3, 0.6, 0.9, 0.25, 6, -kFltMaxD, kFltMaxD})
          .extreme("octaves 0", {0.3, 0.6, 0.9, 0.25, 0, 0.3, 0.1})
          .extreme("octaves 1e30", {0.3, 0.6, 0.9, 0.25, kHuge, 0.3, 0.1})
          .magnitude_sweep()
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kStrandsAbs,
                                         "slicednoise's bound with |p.y yScale| <= 32: 2.93e-4 in fbm, times 15")));
}

}  // namespace criminowl::harness
