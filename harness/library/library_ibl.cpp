// Registers the image-based-lighting functions (glsl/criminowl/ibl/): Hammersley points, GGX
// importance sampling and its pdf, the tangent frame, the equirect and cube map conventions, the
// SH9 basis and irradiance, the split-sum LUT integrand, filtered importance sampling's mip
// level and the prefilter's multiple-importance-sampling weight. Domains are where the tolerances
// hold (see each function's doc block); the extremes are checked for finiteness and range on every
// backend. The pipeline that uses them is harness/gpu/ibl.hpp, checked against cpu_reference/ibl.hpp
// by tests/ibl/.
#include <cmath>

#include "criminowl/ibl/balanceHeuristic.hpp"
#include "criminowl/ibl/cubeFaceToDir.hpp"
#include "criminowl/ibl/dirToEquirect.hpp"
#include "criminowl/ibl/hammersley.hpp"
#include "criminowl/ibl/importanceSampleGGX.hpp"
#include "criminowl/ibl/integrateBRDF.hpp"
#include "criminowl/ibl/prefilterLod.hpp"
#include "criminowl/ibl/shIrradiance.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances_ibl.hpp"

namespace criminowl::harness {

namespace {

constexpr double kHuge = 1e30;
constexpr double kFltMaxD = 3.4028234663852886e38;
// The cpu32 evaluator receives its inputs as floats, which hold every integer up to 2^24 exactly:
// int arguments are drawn and probed within +-2^24 (the GPU and cpu64 take any int; the bit
// reversal itself is tested over all 32 bits by tests/ibl/hammersley_test.cpp).
constexpr double kIntMin = -16777216.0;
constexpr double kIntMax = 16777216.0;

// The direction extremes of the functions of one vec3 direction.
FunctionSpec& direction_extremes(FunctionSpec& spec) {
  return spec.extreme("zero", {0, 0, 0})
      .extreme("+Y pole", {0, 1, 0})
      .extreme("-Y pole", {0, -1, 0})
      .extreme("tiny", {1e-30, -1e-30, 1e-30})
      .extreme("denormal", {1e-40, 0, -1e-40})
      .extreme("huge", {kHuge, -kHuge, kHuge})
      .extreme("FLT_MAX corner", {kFltMaxD, kFltMaxD, -kFltMaxD})
      .extreme("cube edge tie", {1, 1, 0.5})
      .extreme("cube corner tie", {-1, -1, -1});
}

}  // namespace

void register_ibl(Registry& registry) {
  // T cannot be deduced from an int argument: the float, double and half evaluators are set
  // explicitly (define<>'s own would all run the double lambda).
  FunctionSpec radical =
      define<float(int)>("radicalInverse", "criminowl/ibl/hammersley.glsl", {"i"},
                         [](int i) { return criminowl::radicalInverse<double>(i); })
          .describe("base-2 Van der Corput radical inverse of i by bit reversal, in [0, 1)")
          .domain({{kIntMin, kIntMax}})
          .extreme("0", {0})
          .extreme("-1 (all bits set)", {-1})
          .extreme("2^24", {kIntMax})
          .extreme("-2^24", {kIntMin})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kRadicalInverseAbs, "float(bits) rounds by 2^-25, doubled"));
  radical.cpu32 = [](const float* in, float* out) { out[0] = criminowl::radicalInverse<float>(int(in[0])); };
  radical.cpu64 = [](const double* in, double* out) { out[0] = criminowl::radicalInverse<double>(int(in[0])); };
  radical.cpu16 = [](const float* in, float* out) { out[0] = criminowl::radicalInverse<criminowl::half>(int(in[0])); };
  radical.cpu_bound = detail::make_bound_evaluator<float, int>(
      [](int i) { return criminowl::radicalInverse<criminowl::bound::Derived>(i); });
  registry.add(std::move(radical));

  FunctionSpec points =
      define<glm::vec2(int, int)>("hammersley", "criminowl/ibl/hammersley.glsl", {"i", "n"},
                                  [](int i, int n) { return criminowl::hammersley<double>(i, n); })
          .describe("point i of the n-point Hammersley set: (i / n, radicalInverse(i))")
          .domain({{0, 65535}, {1, 65536}})
          // i uniform in [0, n): the point set's own index range.
          .canonicalize([](double* v) {
            v[1] = std::round(v[1]);
            v[0] = std::floor(v[0] / 65536.0 * v[1]);
          })
          .extreme("n 0", {3, 0})
          .extreme("n negative", {3, -5})
          .extreme("i negative", {-7, 16})
          .extreme("i beyond n", {40, 16})
          .extreme("2^24 of 2^24", {kIntMax, kIntMax})
          .extreme("-2^24 of 2^24", {kIntMin, kIntMax})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kHammersleyAbs, "int-to-float and a 2.5 ULP division below 1, doubled"));
  points.cpu32 = [](const float* in, float* out) {
    const glm::vec2 p = criminowl::hammersley<float>(int(in[0]), int(in[1]));
    out[0] = p.x;
    out[1] = p.y;
  };
  points.cpu64 = [](const double* in, double* out) {
    const glm::dvec2 p = criminowl::hammersley<double>(int(in[0]), int(in[1]));
    out[0] = p.x;
    out[1] = p.y;
  };
  points.cpu16 = [](const float* in, float* out) {
    const glm::vec<2, criminowl::half> p = criminowl::hammersley<criminowl::half>(int(in[0]), int(in[1]));
    out[0] = p.x;
    out[1] = p.y;
  };
  points.cpu_bound = detail::make_bound_evaluator<glm::vec2, int, int>(
      [](int i, int n) { return criminowl::hammersley<criminowl::bound::Derived>(i, n); });
  registry.add(std::move(points));

  registry.add(
      define<glm::vec3(glm::vec2, float)>(
          "importanceSampleGGX", "criminowl/ibl/importanceSampleGGX.glsl", {"Xi", "roughness"},
          [](auto Xi, auto roughness) { return criminowl::importanceSampleGGX(Xi, roughness); })
          .describe("GGX half vector in the tangent frame (z = N) for a point Xi of the unit square")
          .domain({{0, 1}, {0, 1}, {0, 1}})
          .extreme("roughness 0 at Xi.y 1", {0.3, 1, 0})
          .extreme("roughness 1 at Xi.y 1", {0.3, 1, 1})
          .extreme("Xi outside the square", {-3, 7, 0.5})
          .extreme("roughness huge", {0.5, 0.5, kHuge})
          .extreme("roughness negative", {0.5, 0.5, -2})
          .result_range(-1, 1)
          .tolerance(Tolerance::absolute(tol::kImportanceSampleGGXAbs, "sqrt of a ratio, sin and cos of 2 pi x")));

  registry.add(
      define<float(float, float, float)>(
          "pdfGGX", "criminowl/ibl/importanceSampleGGX.glsl", {"NoH", "VoH", "roughness"},
          [](auto NoH, auto VoH, auto roughness) { return criminowl::pdfGGX(NoH, VoH, roughness); })
          .describe("density of the reflected direction of a GGX-sampled half vector: D NoH / (4 VoH)")
          .domain({{0, 1}, {0.05, 1}, {0, 1}})
          .extreme("VoH 0", {1, 0, 0.5})
          .extreme("roughness 0 at NoH 1, VoH tiny", {1, 1e-30, 0})
          .extreme("NoH above 1", {1.5, 0.5, 0.3})
          .result_range(0, kFltMaxD)
          .tolerance(Tolerance::ulps(tol::kPdfGGXUlp, "D_GGX_Perceptual's 16 ULP and a 2.5 ULP quotient, doubled")));

  registry.add(define<glm::vec3(glm::vec3, glm::vec3)>("tangentToWorld", "criminowl/ibl/importanceSampleGGX.glsl",
                                                       {"v", "N"},
                                                       [](auto v, auto N) { return criminowl::tangentToWorld(v, N); })
                   .describe("tangent-frame direction v in the frame of the normal N (Duff et al. 2017), unit")
                   .domain({{-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}})
                   .extreme("N = -Z (the frame's singular branch)", {0.3, 0.4, 0.5, 0, 0, -1})
                   .extreme("N = +Z", {0.3, 0.4, 0.5, 0, 0, 1})
                   .extreme("N zero", {0.3, 0.4, 0.5, 0, 0, 0})
                   .extreme("v zero", {0, 0, 0, 1, 2, 3})
                   .extreme("N just below the equator", {0, 0, 1, 1, 0, -1e-30})
                   .result_range(-1, 1)
                   .tolerance(Tolerance::absolute(tol::kTangentToWorldAbs, "two safenormalizes and a 3-term sum")));

  registry.add(direction_extremes(
      define<glm::vec2(glm::vec3)>("dirToEquirect", "criminowl/ibl/dirToEquirect.glsl", {"dir"},
                                   [](auto dir) { return criminowl::dirToEquirect(dir); })
          .describe("equirect (u, v) of a direction: u = 0.5 + atan(z, x) / 2 pi, v = angle from +Y / pi")
          .domain({{-1, 1}, {-1, 1}, {-1, 1}})
          .result_range(0, 1)
          .tolerance(Tolerance::absolute(tol::kDirToEquirectAbs, "atan of a unit vector, over 2 pi and pi"))));

  registry.add(define<glm::vec3(glm::vec2)>("equirectToDir", "criminowl/ibl/dirToEquirect.glsl", {"uv"},
                                            [](auto uv) { return criminowl::equirectToDir(uv); })
                   .describe("unit direction of equirect (u, v), the inverse of dirToEquirect")
                   .domain({{0, 1}, {0, 1}})
                   .extreme("u wraps", {-2.25, 0.5})
                   .extreme("v below 0", {0.5, -3})
                   .extreme("v above 1", {0.5, 9})
                   .result_range(-1, 1)
                   .tolerance(Tolerance::absolute(tol::kEquirectToDirAbs, "sin and cos within [-pi, pi]")));

  registry.add(define<glm::vec3(int, glm::vec2)>("cubeFaceToDir", "criminowl/ibl/cubeFaceToDir.glsl", {"face", "uv"},
                                                 [](int face, auto uv) { return criminowl::cubeFaceToDir(face, uv); })
                   .describe("unit direction through (s, t) of cube face 0..5 (GL 4.5 section 8.13, Table 8.19)")
                   .domain({{-0.49, 5.49}, {0, 1}, {0, 1}})
                   .extreme("face negative", {-3, 0.5, 0.5})
                   .extreme("face 6", {6, 0.5, 0.5})
                   .extreme("face 2^24", {kIntMax, 0.2, 0.7})
                   .extreme("uv outside", {2, -4, 9})
                   .result_range(-1, 1)
                   .tolerance(Tolerance::absolute(tol::kCubeFaceToDirAbs, "one normalisation of components <= 1")));

  registry.add(direction_extremes(
      define<glm::vec3(glm::vec3)>("dirToCubeFace", "criminowl/ibl/cubeFaceToDir.glsl", {"dir"},
                                   [](auto dir) { return criminowl::dirToCubeFace(dir); })
          .describe("(face, s, t) GL's cube map lookup picks for a direction (Table 8.19)")
          .domain({{-1, 1}, {-1, 1}, {-1, 1}})
          .result_range(0, 5)
          .tolerance(Tolerance::absolute(tol::kDirToCubeFaceAbs, "a 2.5 ULP division; the face exact"))));

  registry.add(
      define<float(glm::vec2, float)>("cubeTexelSolidAngle", "criminowl/ibl/cubeFaceToDir.glsl", {"uv", "size"},
                                      [](auto uv, auto size) { return criminowl::cubeTexelSolidAngle(uv, size); })
          .describe("exact solid angle of the size x size cube texel centred at uv")
          .domain({{0, 1}, {0, 1}, {1, 64}})
          .extreme("size 0", {0.5, 0.5, 0})
          .extreme("size negative", {0.5, 0.5, -8})
          .extreme("size huge", {0.1, 0.9, kHuge})
          .extreme("uv outside", {-1, 3, 4})
          .result_range(0, 4.2)
          .tolerance(Tolerance::absolute(tol::kCubeTexelSolidAngleAbs, "four atan terms cancel: absolute")));

  registry.add(define<float(int, glm::vec3)>("shBasis", "criminowl/ibl/shIrradiance.glsl", {"index", "dir"},
                                             [](int index, auto dir) { return criminowl::shBasis(index, dir); })
                   .describe("real spherical harmonic Y_index, index 0..8 (Ramamoorthi & Hanrahan 2001, Eq. 3)")
                   .domain({{-0.49, 8.49}, {-1, 1}, {-1, 1}, {-1, 1}})
                   .extreme("index negative", {-2, 0.3, 0.4, 0.5})
                   .extreme("index 9", {9, 0.3, 0.4, 0.5})
                   .extreme("dir zero", {6, 0, 0, 0})
                   .extreme("dir huge", {8, kHuge, -kHuge, 1})
                   .result_range(-0.64, 0.64)
                   .tolerance(Tolerance::absolute(tol::kShBasisAbs, "products of unit components")));

  registry.add(define<float(glm::vec3, glm::vec4, glm::vec4, float)>(
                   "shIrradiance", "criminowl/ibl/shIrradiance.glsl", {"n", "c0", "c1", "c8"},
                   [](auto n, auto c0, auto c1, auto c8) { return criminowl::shIrradiance(n, c0, c1, c8); })
                   .describe("irradiance / pi at n from one channel's 9 SH coefficients (R&H 2001, Eq. 13)")
                   .domain({{-1, 1},
                            {-1, 1},
                            {-1, 1},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4},
                            {-4, 4}})
                   .extreme("uniform 1", {0, 1, 0, 3.5449077, 0, 0, 0, 0, 0, 0, 0, 0})
                   .extreme("opposite huge coefficients", {0.6, 0.8, 0, kFltMaxD, -kFltMaxD, kFltMaxD, -kFltMaxD,
                                                           kFltMaxD, -kFltMaxD, kFltMaxD, -kFltMaxD, kFltMaxD})
                   .extreme("n zero", {0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1})
                   .result_range(0, 1e31)
                   .tolerance(Tolerance::absolute(tol::kShIrradianceAbs, "ten products of coefficients within +-4")));

  registry.add(
      define<glm::vec2(float, float, int)>(
          "integrateBRDF", "criminowl/ibl/integrateBRDF.glsl", {"NoV", "roughness", "samples"},
          [](auto NoV, auto roughness, int samples) { return criminowl::integrateBRDF(NoV, roughness, samples); })
          .describe("split-sum LUT texel (scale, bias) for NoV and roughness from n Hammersley samples")
          .domain({{0.05, 1}, {0, 1}, {1, 64}})
          .extreme("NoV 0", {0, 0.5, 32})
          .extreme("NoV 0 at roughness 1", {0, 1, 64})
          .extreme("NoV 1e-4 at roughness 1", {1e-4, 1, 64})
          .extreme("roughness 0", {0.5, 0, 16})
          .extreme("samples 0", {0.5, 0.5, 0})
          .extreme("samples negative", {0.5, 0.5, -100})
          // G_Vis < 2 / NoV^2 = 2e8 for NoV >= 1e-4 (see guards); about 10 at NoV 0 and roughness 0.
          .result_range(0, 2e8)
          .tolerance(Tolerance::absolute(tol::kIntegrateBRDFAbs, "a mean of terms of about 1, each a few roundings")));

  registry.add(
      define<float(float, float, float)>(
          "prefilterLod", "criminowl/ibl/prefilterLod.glsl", {"pdf", "faceSize", "samples"},
          [](auto pdf, auto faceSize, auto samples) { return criminowl::prefilterLod(pdf, faceSize, samples); })
          .describe("filtered importance sampling's source mip for a sample (Krivanek & Colbert 2008, Eq. 13)")
          .domain({{0, 1000}, {1, 2048}, {1, 4096}})
          .extreme("pdf 0", {0, 256, 64})
          .extreme("pdf huge", {kFltMaxD, 256, 4096})
          .extreme("face 0", {1, 0, 64})
          .extreme("samples 0", {1, 256, 0})
          .result_range(0, 80)
          .tolerance(Tolerance::absolute(tol::kPrefilterLodAbs, "two log2 of 3 ULP of values up to 126")));

  registry.add(
      define<float(float, float, float, float)>(
          "balanceHeuristic", "criminowl/ibl/balanceHeuristic.glsl", {"nf", "fPdf", "ng", "gPdf"},
          [](auto nf, auto fPdf, auto ng, auto gPdf) { return criminowl::balanceHeuristic(nf, fPdf, ng, gPdf); })
          .describe("Veach's balance heuristic: the MIS weight nf fPdf / (nf fPdf + ng gPdf)")
          // Sample counts of one prefilter texel and densities from a dark texel's to a sharp lobe's.
          .domain({{1, 4096}, {1e-3, 1e6}, {0, 4096}, {1e-3, 1e6}})
          .extreme("both densities 0", {32, 0, 32, 0})
          .extreme("no g samples", {64, 0.5, 0, 1e6})
          .extreme("f density 0", {32, 0, 32, 2})
          .extreme("negative density", {32, -1, 32, 2})
          .extreme("products overflow", {4096, kFltMaxD, 4096, kFltMaxD})
          .extreme("f overflows alone", {4096, kFltMaxD, 32, 1})
          .result_range(0, 1)
          .tolerance(
              Tolerance::ulps(tol::kBalanceHeuristicUlp, "two products, two 2.5 ULP divisions and a sum, doubled")));
}

}  // namespace criminowl::harness
