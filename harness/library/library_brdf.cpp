// Registers the BRDF terms (glsl/criminowl/brdf/): GGX's D, the Schlick-GGX and Smith G terms with
// Karis's k remappings, the exact height-correlated visibility, Schlick's and the exact dielectric
// Fresnel, the safe direction they need and the Cook-Torrance BRDF. Domains are where the
// tolerances hold (see each function's doc block); the extremes are the brdf tests' grid of
// cosines {0, 1e-7, 0.5, 1 - 1e-7, 1, 1 + 1e-6} and roughnesses {0, 1e-4, 0.045, 0.5, 1}, checked
// for finiteness and the documented range on every backend, with the generic extreme set (docs/design.md).
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "criminowl/brdf/D_GGX_Perceptual.hpp"
#include "criminowl/brdf/F_Dielectric.hpp"
#include "criminowl/brdf/F_Schlick.hpp"
#include "criminowl/brdf/G_SchlickGGX.hpp"
#include "criminowl/brdf/G_Smith.hpp"
#include "criminowl/brdf/V_SmithGGXCorrelated_Perceptual.hpp"
#include "criminowl/brdf/cookTorrance.hpp"
#include "criminowl/brdf/specularAARoughness.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances_brdf.hpp"

namespace criminowl::harness {

namespace {

using tol::kBrdfGridCosines;
using tol::kBrdfGridRoughnesses;

// Random vectors shorter than this are left as drawn by cookTorrance's canonicalizer (they have
// no reliable direction in double either; drawn with probability about 1e-18).
constexpr double kNoDirection = 1e-6;
// F_Dielectric's canonicalizer moves a cosine this much (relative) past the band's edge, so that
// rounding it to float (2^-24 relative) cannot bring it back in.
constexpr double kBandNudge = 1e-6;
// FLT_MAX as a double: the largest finite input.
constexpr double kFltMax = 3.4028234663852886e38;

std::string label(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

// Adds the grid of cosines (one or two of them) times roughnesses (or k) as named extremes.
FunctionSpec& cosine_grid(FunctionSpec& spec, int cosines, const std::vector<double>& seconds, const char* second) {
  for (double a : kBrdfGridCosines) {
    if (cosines == 1) {
      for (double s : seconds) spec.extreme("cos " + label(a) + ", " + second + " " + label(s), {a, s});
      continue;
    }
    for (double b : kBrdfGridCosines)
      for (double s : seconds)
        spec.extreme("cos " + label(a) + " and " + label(b) + ", " + second + " " + label(s), {a, b, s});
  }
  return spec;
}

std::vector<double> grid_roughnesses() { return {std::begin(kBrdfGridRoughnesses), std::end(kBrdfGridRoughnesses)}; }

// n, v, l in [-1, 1]^3 (then canonicalized), albedo, roughness and metallic where the tolerance holds.
std::vector<Range> cook_torrance_domain() {
  std::vector<Range> ranges(9, Range{-1, 1});
  ranges.insert(ranges.end(), 3, Range{tol::kCookTorranceMinAlbedo, 1});
  ranges.push_back({tol::kCookTorranceMinRoughness, 1});
  ranges.push_back({0, 1});
  return ranges;
}

// The k of each grid roughness, under both remappings.
std::vector<double> grid_ks() {
  std::vector<double> ks = {0, 1};
  for (double r : kBrdfGridRoughnesses) {
    ks.push_back(criminowl::k_SchlickGGXDirect(r));
    ks.push_back(criminowl::k_SchlickGGXIBL(r));
  }
  return ks;
}

// cookTorrance's random samples: v and l mirrored into n's hemisphere, then tilted towards n
// until their cosine is at least tol::kCookTorranceMinCos (where the tolerance holds; the
// extremes probe the horizon). Tilting x by t n with t = 2 kCookTorranceMinCos gives a cosine of
// (c + t) / |x + t n| >= t / (1 + t) >= kCookTorranceMinCos for unit x and c >= 0.
void into_upper_hemisphere(double* x) {
  const double nn = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  if (!(nn > kNoDirection)) return;
  const double n[3] = {x[0] / nn, x[1] / nn, x[2] / nn};
  for (int d = 3; d <= 6; d += 3) {
    const double len = std::sqrt(x[d] * x[d] + x[d + 1] * x[d + 1] + x[d + 2] * x[d + 2]);
    if (!(len > kNoDirection)) continue;
    double c = (n[0] * x[d] + n[1] * x[d + 1] + n[2] * x[d + 2]) / len;
    const double sign = c < 0 ? -1 : 1;
    c *= sign;
    for (int k = 0; k < 3; ++k) x[d + k] = sign * x[d + k] / len;
    if (c >= tol::kCookTorranceMinCos) continue;
    for (int k = 0; k < 3; ++k) x[d + k] += 2 * tol::kCookTorranceMinCos * n[k];
  }
}

}  // namespace

void register_brdf(Registry& registry) {
  const double inf_cos = 1 + 1e-6;  // a cosine rounded above 1

  FunctionSpec d =
      define<float(float, float)>("D_GGX_Perceptual", "criminowl/brdf/D_GGX_Perceptual.glsl", {"NoH", "roughness"},
                                  [](auto NoH, auto r) { return criminowl::D_GGX_Perceptual(NoH, r); })
          .describe("GGX normal distribution alpha^2 / (pi d^2), alpha = max(r^2, 0.002025)")
          .domain({{0, 1}, {0, 1}})
          // NoH drawn as 1 - (1 - x)^3: a third of the samples within 0.03 of the peak,
          // 1% within 1e-6 of it, where D is large and the formula cancels.
          .canonicalize([](double* v) { v[0] = 1 - std::pow(1 - v[0], 3.0); })
          .extreme("NoH -1", {-1, 0.5})
          .extreme("NoH above 1, roughness 0", {inf_cos, 0})
          .result_range(0, tol::kDGGXPerceptualPeak * tol::kBoundRoom)
          .tolerance(Tolerance::ulps(tol::kDGGXPerceptualUlp, "d without cancellation 3u, pi d d 7.5u, GLSL's / 5u"));
  registry.add(cosine_grid(d, 1, grid_roughnesses(), "roughness"));

  registry.add(
      define<float(float, glm::vec3, glm::vec3, float)>(
          "specularAARoughness", "criminowl/brdf/specularAARoughness.glsl",
          {"roughness", "dndx", "dndy", "slopeVariance"},
          [](auto r, auto dndx, auto dndy, auto v) { return criminowl::specularAARoughness(r, dndx, dndy, v); })
          .describe("roughness widened by the pixel's normal variance: (r^4 + min(2 (sigma^2 + v), 0.18))^(1/4)")
          // Normal derivatives up to 0.5 per pixel per axis (a sphere of 4 pixels' radius), slope
          // variances up to 0.1 (the kernel's cap at 0.18 is reached inside the domain).
          .domain({{0, 1}, {-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {0, 0.1}})
          .extreme("no variance, roughness 0", {0, 0, 0, 0, 0, 0, 0, 0})
          .extreme("roughness negative", {-1, 0.01, 0, 0, 0, 0.01, 0, 0})
          .extreme("roughness above 1", {3, 0.01, 0, 0, 0, 0.01, 0, 0})
          .extreme("derivatives huge (a silhouette)", {0.2, 1e30, -1e30, 1e30, 1e30, 0, 0, 0})
          .extreme("derivatives FLT_MAX", {0.2, kFltMax, kFltMax, kFltMax, -kFltMax, -kFltMax, -kFltMax, 0})
          .extreme("slope variance negative", {0.4, 0, 0, 0, 0, 0, 0, -1})
          .extreme("slope variance FLT_MAX", {0.4, 0, 0, 0, 0, 0, 0, kFltMax})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kSpecularAARoughnessAbs,
                                         "a few roundings on alpha'^2 in [0, 1], divided by 4 by the fourth root")));

  FunctionSpec g1 = define<float(float, float)>("G_SchlickGGX", "criminowl/brdf/G_SchlickGGX.glsl", {"NoX", "k"},
                                                [](auto NoX, auto k) { return criminowl::G_SchlickGGX(NoX, k); })
                        .describe("Schlick-GGX masking G1 = NoX / (NoX (1 - k) + k), in [0, 1]")
                        .domain({{0, 1}, {0, 1}})
                        .extreme("NoX -1", {-1, 0.5})
                        .extreme("k above 1", {0.5, 3})
                        .extreme("k negative", {0.5, -1})
                        .result_range(0, 1)
                        .tolerance(Tolerance::ulps(tol::kGSchlickGGXUlp, "the denominator 1.5u, GLSL's / 5u"));
  registry.add(cosine_grid(g1, 1, grid_ks(), "k"));

  FunctionSpec kd = define<float(float)>("k_SchlickGGXDirect", "criminowl/brdf/G_SchlickGGX.glsl", {"roughness"},
                                         [](auto r) { return criminowl::k_SchlickGGXDirect(r); })
                        .describe("Karis's k for analytic lights, (r + 1)^2 / 8, in [0.125, 0.5]")
                        .domain({{0, 1}})
                        .result_range(0.125, 0.5)
                        .tolerance(Tolerance::ulps(tol::kKSchlickGGXDirectUlp, "r + 1 and its square; * 0.125 exact"));
  for (double r : kBrdfGridRoughnesses) kd.extreme("roughness " + label(r), {r});
  registry.add(kd);

  FunctionSpec ki = define<float(float)>("k_SchlickGGXIBL", "criminowl/brdf/G_SchlickGGX.glsl", {"roughness"},
                                         [](auto r) { return criminowl::k_SchlickGGXIBL(r); })
                        .describe("Karis's k for image-based lighting, r^2 / 2, in [0, 0.5]")
                        .domain({{0, 1}})
                        .result_range(0, 0.5)
                        .tolerance(Tolerance::ulps(tol::kKSchlickGGXIBLUlp, "one product; * 0.5 exact"));
  for (double r : kBrdfGridRoughnesses) ki.extreme("roughness " + label(r), {r});
  registry.add(ki);

  FunctionSpec gs =
      define<float(float, float, float)>("G_Smith", "criminowl/brdf/G_Smith.glsl", {"NoV", "NoL", "k"},
                                         [](auto NoV, auto NoL, auto k) { return criminowl::G_Smith(NoV, NoL, k); })
          .describe("separable Smith G = G_SchlickGGX(NoV, k) G_SchlickGGX(NoL, k), in [0, 1]")
          .domain({{0, 1}, {0, 1}, {0, 1}})
          .result_range(0, 1)
          .tolerance(Tolerance::ulps(tol::kGSmithUlp, "two G_SchlickGGX (6.5u each) and a product"));
  registry.add(cosine_grid(gs, 2, grid_ks(), "k"));

  FunctionSpec vis =
      define<float(float, float, float)>(
          "V_SmithGGXCorrelated_Perceptual", "criminowl/brdf/V_SmithGGXCorrelated_Perceptual.glsl",
          {"NoV", "NoL", "roughness"},
          [](auto NoV, auto NoL, auto r) { return criminowl::V_SmithGGXCorrelated_Perceptual(NoV, NoL, r); })
          .describe("height-correlated Smith visibility G2 / (4 NoV NoL) of GGX, at most 2^19")
          .domain({{0, 1}, {0, 1}, {0, 1}})
          .result_range(0, tol::kVisibilityBound * tol::kBoundRoom)
          .tolerance(Tolerance::ulps(tol::kVSmithGGXCorrelatedPerceptualUlp,
                                     "radicands 3.5u, GLSL's sqrt 9u, products, sum and / 5u"));
  registry.add(cosine_grid(vis, 2, grid_roughnesses(), "roughness"));

  FunctionSpec fs = define<glm::vec3(glm::vec3, float)>("F_Schlick", "criminowl/brdf/F_Schlick.glsl", {"F0", "VoH"},
                                                        [](auto F0, auto VoH) { return criminowl::F_Schlick(F0, VoH); })
                        .describe("Schlick's Fresnel F0 + (1 - F0)(1 - VoH)^5, each channel in [F0, 1]")
                        .domain({{0, 1}, {0, 1}, {0, 1}, {0, 1}})
                        .result_range(0, 1)
                        .tolerance(Tolerance::ulps(tol::kFSchlickUlp, "the fifth power 4u, the blend 1.5u"));
  for (double c : kBrdfGridCosines) {
    fs.extreme("F0 0, VoH " + label(c), {0, 0, 0, c});
    fs.extreme("F0 1, VoH " + label(c), {1, 1, 1, c});
    fs.extreme("F0 (0.04, 0.5, 0.95), VoH " + label(c), {0.04, 0.5, 0.95, c});
  }
  registry.add(fs);

  FunctionSpec fd = define<float(float, float)>("F_Dielectric", "criminowl/brdf/F_Dielectric.glsl", {"VoH", "eta"},
                                                [](auto VoH, auto eta) { return criminowl::F_Dielectric(VoH, eta); })
                        .describe("exact unpolarised dielectric Fresnel (Walter 2007 Eq. 22), 1 under TIR")
                        .domain({{0, 1}, {0.5, 4}})
                        // Leaving a denser medium (eta < 1), samples within g^2 < 2^-10 of the critical
                        // angle move out of that band (to its nearer edge), where float cannot
                        // resolve F (see the doc block); the extremes probe the band itself.
                        .canonicalize([](double* v) {
                          const double e = (v[1] - 1) * (v[1] + 1);
                          const double g2 = e + v[0] * v[0];
                          if (e >= 0 || std::fabs(g2) >= tol::kFDielectricMinG2) return;
                          const double edge = g2 >= 0 ? tol::kFDielectricMinG2 : -tol::kFDielectricMinG2;
                          v[0] = std::sqrt(std::fmax(edge - e, 0.0));
                          // Rounding v[0] to float must not bring it back into the band.
                          v[0] = g2 >= 0 ? std::fmin(1.0, v[0] * (1 + kBandNudge)) : v[0] * (1 - kBandNudge);
                        })
                        .extreme("eta 1 at grazing", {0, 1})
                        .extreme("eta 1 at normal incidence", {1, 1})
                        .extreme("eta 1.5 at grazing", {0, 1.5})
                        .extreme("eta 0.5 at the critical angle", {std::sqrt(0.75), 0.5})
                        .extreme("eta 0.5 under TIR", {0.3, 0.5})
                        .extreme("eta just below 1 at grazing", {0, 1 - 1e-7})
                        .extreme("eta 1e-30", {0.5, 1e-30})
                        .extreme("eta negative", {0.5, -1.5})
                        .extreme("VoH above 1", {inf_cos, 1.5})
                        .result_range(0, 1)
                        .tolerance(Tolerance::absolute(tol::kFDielectricAbs,
                                                       "near the critical angle: g^2's rounding over 2g, times dF/dg")
                                       .or_ulps(tol::kFDielectricUlp));
  for (double c : kBrdfGridCosines)
    for (double eta : {0.25, 0.75, 1.0, 1.5, 3.0}) fd.extreme("VoH " + label(c) + ", eta " + label(eta), {c, eta});
  registry.add(fd);

  FunctionSpec ct =
      define<glm::vec3(glm::vec3, glm::vec3, glm::vec3, glm::vec3, float, float)>(
          "cookTorrance", "criminowl/brdf/cookTorrance.glsl", {"n", "v", "l", "albedo", "roughness", "metallic"},
          [](auto n, auto v, auto l, auto albedo, auto roughness, auto metallic) {
            return criminowl::cookTorrance(n, v, l, albedo, roughness, metallic);
          })
          .describe("(kd albedo / pi + D G F / (4 NoV NoL)) NoL for a unit light from l; 0 below the horizon")
          .domain(cook_torrance_domain())
          .canonicalize(into_upper_hemisphere)
          .extreme("zero normal", {0, 0, 0, 0, 0, 1, 0, 0, 1, 0.5, 0.5, 0.5, 0.5, 0})
          .extreme("zero view", {0, 0, 1, 0, 0, 0, 0, 0, 1, 0.5, 0.5, 0.5, 0.5, 0})
          .extreme("zero light", {0, 0, 1, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0})
          .extreme("v opposite l", {0, 0, 1, 1, 0, 0, -1, 0, 0, 0.5, 0.5, 0.5, 0.5, 0})
          .extreme("mirror peak at roughness 0", {0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1})
          .extreme("grazing view and light", {0, 0, 1, 1, 0, 1e-7, -1, 0, 1e-7, 1, 1, 1, 0, 1})
          .extreme("grazing view, roughness 0", {0, 0, 1, 1, 0, 1e-7, 0, 0, 1, 1, 1, 1, 0, 1})
          .extreme("light below the horizon", {0, 0, 1, 0, 0, 1, 1, 0, -1e-7, 0.5, 0.5, 0.5, 0.5, 0})
          .extreme("unnormalised huge vectors", {0, 0, 1e30, 0, 1e30, 1e30, 1e-30, 0, 1e-30, 0.5, 0.5, 0.5, 0.3, 0.5})
          .extreme("denormal normal", {0, 0, 1e-40, 0, 0, 1, 0, 0, 1, 0.5, 0.5, 0.5, 0.5, 0})
          .result_range(0, tol::kCookTorranceBound * tol::kBoundRoom)
          .tolerance(Tolerance{0, 0, tol::kCookTorranceRel,
                               "D's slope 4 / alpha^2 times NoH's 12u, NoV and NoL 8u over 1/64, the terms' own"});
  registry.add(ct);
}

}  // namespace criminowl::harness
