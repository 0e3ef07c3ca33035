// Registers the geometry functions (glsl/criminowl/geometry/): the flat, Phong and blended
// tessellation of a triangle, the eye frame's coordinates, mask and carving, the tessellation
// level, and the morph-target blend. Positions are drawn where the owl lives (|p| <= 2 or 1), the
// barycentrics on the simplex, the eye inputs around a random orthonormal eye frame; the extremes
// (degenerate triangles, zero normals, FLT_MAX everywhere) are checked for finiteness and range.
#include <cmath>

#include "criminowl/geometry/blendTessellation.hpp"
#include "criminowl/geometry/eyeCoordinates.hpp"
#include "criminowl/geometry/eyeDisplacement.hpp"
#include "criminowl/geometry/filteredEyeDisplacement.hpp"
#include "criminowl/geometry/eyeMask.hpp"
#include "criminowl/geometry/flatTessellation.hpp"
#include "criminowl/geometry/morphBlend.hpp"
#include "criminowl/geometry/phongTessellation.hpp"
#include "criminowl/geometry/tessLevel.hpp"
#include "criminowl/math/safenormalize.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances_geometry.hpp"

namespace criminowl::harness {

namespace {

using Vec3 = glm::vec3;
constexpr double kFltMaxD = 3.4028234663852886e38;
constexpr double kHuge = 1e30;

// Barycentrics drawn in [0, 1]^3, moved onto the simplex (their sum made 1).
void to_simplex(double* b) {
  const double sum = b[0] + b[1] + b[2];
  if (!(sum > 0)) {
    b[0] = 1;
    b[1] = b[2] = 0;
    return;
  }
  for (int i = 0; i < 3; ++i) b[i] /= sum;
}

// An eye frame drawn at random: axis and up in [-1, 1]^3 made orthonormal (Gram-Schmidt); then each
// point, drawn as eye-local coordinates (right, up, axis) in radii, moved into object space.
void to_eye_frame(double* points[], int point_count, double* centre, double* axis, double* up, double radius) {
  double a[3] = {axis[0], axis[1], axis[2]};
  double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (la < 1e-3) {
    a[0] = 0;
    a[1] = 0;
    a[2] = 1;
    la = 1;
  }
  for (double& c : a) c /= la;
  double u[3] = {up[0], up[1], up[2]};
  const double ua = u[0] * a[0] + u[1] * a[1] + u[2] * a[2];
  for (int i = 0; i < 3; ++i) u[i] -= ua * a[i];
  double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  if (lu < 1e-3) {  // up parallel to the axis: any perpendicular
    u[0] = -a[1];
    u[1] = a[0];
    u[2] = 0;
    if (std::fabs(a[2]) > 0.9) {
      u[0] = 0;
      u[1] = -a[2];
      u[2] = a[1];
    }
    lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
  for (double& c : u) c /= lu;
  const double r[3] = {u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2], u[0] * a[1] - u[1] * a[0]};  // up x axis
  for (int i = 0; i < 3; ++i) {
    axis[i] = a[i];
    up[i] = u[i];
  }
  for (int k = 0; k < point_count; ++k) {
    double* p = points[k];
    const double local[3] = {p[0], p[1], p[2]};
    for (int i = 0; i < 3; ++i) p[i] = centre[i] + radius * (local[0] * r[i] + local[1] * u[i] + local[2] * a[i]);
  }
}

// The frame's extremes shared by the eye functions: `head` are the arguments before the frame.
FunctionSpec& frame_extremes(FunctionSpec& spec, const std::vector<double>& head, const std::vector<double>& tail) {
  auto row = [&](std::vector<double> frame) {
    std::vector<double> v = head;
    v.insert(v.end(), frame.begin(), frame.end());
    v.insert(v.end(), tail.begin(), tail.end());
    return v;
  };
  return spec.extreme("radius 0", row({0, 0, 0, 0, 0, 1, 0, 1, 0, 0}))
      .extreme("radius negative", row({0, 0, 0, 0, 0, 1, 0, 1, 0, -1}))
      .extreme("radius tiny", row({0, 0, 0, 0, 0, 1, 0, 1, 0, 1e-30}))
      .extreme("radius FLT_MAX", row({0, 0, 0, 0, 0, 1, 0, 1, 0, kFltMaxD}))
      .extreme("axis 0", row({0, 0, 0, 0, 0, 0, 0, 1, 0, 0.5}))
      .extreme("up 0", row({0, 0, 0, 0, 0, 1, 0, 0, 0, 0.5}))
      .extreme("up parallel to the axis", row({0, 0, 0, 0, 0, 1, 0, 0, -3, 0.5}))
      .extreme("axis and up not unit", row({0.1, 0.2, 0.3, 0, 0, 7, 0, 0.01, 0, 0.5}))
      .extreme("centre FLT_MAX", row({kFltMaxD, -kFltMaxD, kFltMaxD, 0, 0, 1, 0, 1, 0, 0.5}))
      .extreme("axis and up huge", row({0, 0, 0, kHuge, 0, kFltMaxD, -kFltMaxD, kHuge, 0, 0.5}));
}

}  // namespace

void register_geometry(Registry& registry) {
  registry.add(
      define<Vec3(Vec3, Vec3, Vec3, Vec3)>(
          "flatTessellation", "criminowl/geometry/flatTessellation.glsl", {"p0", "p1", "p2", "barycentric"},
          [](auto p0, auto p1, auto p2, auto b) { return criminowl::flatTessellation(p0, p1, p2, b); })
          .describe("the flat triangle's point (b.x p0 + b.y p1) + b.z p2, b clamped to [0, 1]")
          .domain(
              {{-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {0, 1}, {0, 1}, {0, 1}})
          .canonicalize([](double* v) { to_simplex(v + 9); })
          .extreme("corner 0", {0.1, 0.2, 0.3, 1, 2, 3, -1, -2, -3, 1, 0, 0})
          .extreme("degenerate: all corners equal", {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.2, 0.3, 0.5})
          .extreme("barycentric outside [0, 1]", {0, 0, 0, 1, 0, 0, 0, 1, 0, -5, 7, kFltMaxD})
          .extreme("corners at FLT_MAX",
                   {kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD, kFltMaxD, 1, 1, 1})
          .tolerance(Tolerance::absolute(tol::kFlatTessellationAbs, "two products and two sums of terms <= 2")));

  const std::vector<Range> phong_domain = {{-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1},
                                           {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1}, {-1, 1},
                                           {-1, 1}, {-1, 1}, {0, 1},  {0, 1},  {0, 1},  {0, 1}};
  FunctionSpec phong =
      define<Vec3(Vec3, Vec3, Vec3, Vec3, Vec3, Vec3, Vec3, float)>(
          "phongTessellation", "criminowl/geometry/phongTessellation.glsl",
          {"p0", "p1", "p2", "n0", "n1", "n2", "barycentric", "alpha"},
          [](auto p0, auto p1, auto p2, auto n0, auto n1, auto n2, auto b, auto alpha) {
            return criminowl::phongTessellation(p0, p1, p2, n0, n1, n2, b, alpha);
          })
          .describe("Phong tessellation (Boubekeur and Alexa 2008): the flat point projected onto the corners' planes")
          .domain(phong_domain)
          .canonicalize([](double* v) { to_simplex(v + 18); })
          .extreme("zero normals", {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.2, 0.3, 0.5, 0.75})
          .extreme("degenerate: collinear corners",
                   {0, 0, 0, 1, 1, 1, 2, 2, 2, 0, 0, 1, 0, 1, 0, 1, 0, 0, 0.2, 0.3, 0.5, 0.75})
          .extreme("degenerate: all corners equal",
                   {1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0.2, 0.3, 0.5, 1})
          .extreme("alpha huge", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0.2, 0.3, 0.5, kFltMaxD})
          .extreme("alpha negative", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0.2, 0.3, 0.5, -kFltMaxD})
          .extreme("corners at FLT_MAX, unit normals",
                   {kFltMaxD, kFltMaxD, kFltMaxD, -kFltMaxD, -kFltMaxD, -kFltMaxD, kFltMaxD, -kFltMaxD, 0,   0,   0,
                    1,        0,        1,        0,         1,         0,         0,        0.2,       0.3, 0.5, 1})
          .extreme("normals at FLT_MAX",
                   {0,        0,         0, 1,        0, 0, 0,        1,   0,   kFltMaxD, kFltMaxD,
                    kFltMaxD, -kFltMaxD, 0, kFltMaxD, 0, 0, kFltMaxD, 0.2, 0.3, 0.5,      1})
          .tolerance(Tolerance::absolute(tol::kPhongTessellationAbs,
                                         "the normals' 1e-6 times the lever |p - q_i| <= 2 sqrt 3, twice"));
  registry.add(phong);

  std::vector<Range> blend_domain = phong_domain;
  blend_domain.push_back({-0.5, 1.5});
  registry.add(
      define<Vec3(Vec3, Vec3, Vec3, Vec3, Vec3, Vec3, Vec3, float, float)>(
          "blendTessellation", "criminowl/geometry/blendTessellation.glsl",
          {"p0", "p1", "p2", "n0", "n1", "n2", "barycentric", "alpha", "blend"},
          [](auto p0, auto p1, auto p2, auto n0, auto n1, auto n2, auto b, auto alpha, auto blend) {
            return criminowl::blendTessellation(p0, p1, p2, n0, n1, n2, b, alpha, blend);
          })
          .describe("flat + blend (Phong - flat), blend clamped to [0, 1]")
          .domain(blend_domain)
          .canonicalize([](double* v) { to_simplex(v + 18); })
          .extreme("zero normals", {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.2, 0.3, 0.5, 0.75, 0.5})
          .extreme("blend huge", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0.2, 0.3, 0.5, 1, kFltMaxD})
          .extreme("everything at FLT_MAX", {kFltMaxD, kFltMaxD, kFltMaxD, -kFltMaxD, -kFltMaxD, -kFltMaxD, kFltMaxD, 0,
                                             0,        kFltMaxD, 0,        0,         0,         kFltMaxD,  0,        0,
                                             0,        kFltMaxD, kFltMaxD, kFltMaxD,  kFltMaxD,  kFltMaxD,  kFltMaxD})
          .tolerance(
              Tolerance::absolute(tol::kBlendTessellationAbs, "phongTessellation's bound and the blend's roundings")));

  // Eye functions: p (or a, b) drawn in eye-local radii, then moved through a random frame.
  registry.add(
      frame_extremes(
          define<Vec3(Vec3, Vec3, Vec3, Vec3, float)>("eyeCoordinates", "criminowl/geometry/eyeCoordinates.glsl",
                                                      {"p", "centre", "axis", "up", "radius"},
                                                      [](auto p, auto centre, auto axis, auto up, auto radius) {
                                                        return criminowl::eyeCoordinates(p, centre, axis, up, radius);
                                                      })
              .describe("(q.x, q.y, height) of p in the eye frame, in radii; far away for a degenerate frame")
              .domain({{-1.5, 1.5},
                       {-1.5, 1.5},
                       {-1.5, 1.5},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {0.25, 1}})
              .canonicalize([](double* v) {
                double* points[] = {v};
                to_eye_frame(points, 1, v + 3, v + 6, v + 9, v[12]);
              }),
          {0.3, -0.2, 0.1}, {})
          .tolerance(
              Tolerance::absolute(tol::kEyeCoordinatesAbs, "the frame's normalisations with lever 12, the division")));

  registry.add(frame_extremes(
                   define<float(Vec3, Vec3, Vec3, Vec3, float, float)>(
                       "eyeMask", "criminowl/geometry/eyeMask.glsl", {"p", "centre", "axis", "up", "radius", "expand"},
                       [](auto p, auto centre, auto axis, auto up, auto radius, auto expand) {
                         return criminowl::eyeMask(p, centre, axis, up, radius, expand);
                       })
                       .describe("1 within (1 + expand) radii of the eye disc, 0 beyond 1.25 (1 + expand)")
                       .domain({{-3, 3},
                                {-3, 3},
                                {-3, 3},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {-1, 1},
                                {0.25, 1},
                                {0, 1}})
                       .canonicalize([](double* v) {
                         double* points[] = {v};
                         to_eye_frame(points, 1, v + 3, v + 6, v + 9, v[12]);
                       }),
                   {0.3, -0.2, 0.1}, {0.25})
                   .extreme("expand huge", {0.3, -0.2, 0.1, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, kFltMaxD})
                   .extreme("expand negative", {0.3, -0.2, 0.1, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, -kFltMaxD})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kEyeMaskAbs, "s's error times the ramp's slope <= 6")));

  registry.add(frame_extremes(define<float(Vec3, Vec3, Vec3, Vec3, Vec3, float, float)>(
                                  "eyeEdgeMask", "criminowl/geometry/eyeMask.glsl",
                                  {"a", "b", "centre", "axis", "up", "radius", "expand"},
                                  [](auto a, auto b, auto centre, auto axis, auto up, auto radius, auto expand) {
                                    return criminowl::eyeEdgeMask(a, b, centre, axis, up, radius, expand);
                                  })
                                  .describe("the largest eyeMask of an edge's ends and midpoint, symmetric in a and b")
                                  .domain({{-3, 3},
                                           {-3, 3},
                                           {-3, 3},
                                           {-3, 3},
                                           {-3, 3},
                                           {-3, 3},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {-1, 1},
                                           {0.25, 1},
                                           {0, 1}})
                                  .canonicalize([](double* v) {
                                    double* points[] = {v, v + 3};
                                    to_eye_frame(points, 2, v + 6, v + 9, v + 12, v[15]);
                                  }),
                              {0.3, -0.2, 0.1, -2, 0.5, 0}, {0.25})
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(tol::kEyeEdgeMaskAbs, "the largest of three eyeMask values")));

  registry.add(
      frame_extremes(
          define<float(Vec3, Vec3, Vec3, Vec3, float, float, float, float, float, float, float)>(
              "eyeDisplacement", "criminowl/geometry/eyeDisplacement.glsl",
              {"p", "centre", "axis", "up", "radius", "fuzz", "gap", "thickness", "warp", "exponent", "depth"},
              [](auto p, auto centre, auto axis, auto up, auto radius, auto fuzz, auto gap, auto thickness, auto warp,
                 auto exponent, auto depth) {
                return criminowl::eyeDisplacement(p, centre, axis, up, radius, fuzz, gap, thickness, warp, exponent,
                                                  depth);
              })
              .describe("-depth * eye(q) with a rim fade: the carving along the normal, 0 outside the disc")
              // warp <= 0.5: nearer 1 the rings crowd without bound along x = -y (the
              // period's floor is 1/256 of the pitch), where q's float error is amplified.
              .domain({{-1.1, 1.1},
                       {-1.1, 1.1},
                       {-1.1, 1.1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {-1, 1},
                       {0.25, 1},
                       {0.05, 0.5},
                       {0.05, 0.5},
                       {0.05, 0.5},
                       {0, 0.5},
                       {0.5, 1},
                       {0, 0.1}})
              .canonicalize([](double* v) {
                double* points[] = {v};
                to_eye_frame(points, 1, v + 3, v + 6, v + 9, v[12]);
              }),
          {0.3, -0.2, 0.1}, {0.05, 0.06, 0.04, 0.6, 0.8, 0.02})
          .extreme("depth FLT_MAX", {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 0.6, 0.8, kFltMaxD})
          .extreme("depth -FLT_MAX",
                   {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 0.6, 0.8, -kFltMaxD})
          .extreme("pattern degenerate", {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0, 0, 0, 3, 0, 0.02})
          .extreme("centre of the eye", {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 1, 1, 0.02})
          .tolerance(Tolerance::absolute(tol::kEyeDisplacementAbs,
                                         "depth 0.1 times eye's 1e-3 and q's error times the slopes")));

  registry.add(
      frame_extremes(
          define<float(Vec3, Vec3, Vec3, Vec3, float, float, float, float, float, float, float, float)>(
              "filteredEyeDisplacement", "criminowl/geometry/filteredEyeDisplacement.glsl",
              {"p", "centre", "axis", "up", "radius", "fuzz", "gap", "thickness", "warp", "exponent", "depth", "width"},
              [](auto p, auto centre, auto axis, auto up, auto radius, auto fuzz, auto gap, auto thickness, auto warp,
                 auto exponent, auto depth, auto width) {
                return criminowl::filteredEyeDisplacement(p, centre, axis, up, radius, fuzz, gap, thickness, warp,
                                                          exponent, depth, width);
              })
              .describe("eyeDisplacement with its rings box-filtered over a footprint (object units)")
              // eyeDisplacement's domain, and footprints from 0 to 0.05 object units (a pixel of
              // the default camera is about 0.003), cubed: most small.
              .domain({{-1.1, 1.1}, {-1.1, 1.1}, {-1.1, 1.1}, {-1, 1},  {-1, 1},  {-1, 1},   {-1, 1},
                       {-1, 1},     {-1, 1},     {-1, 1},     {-1, 1},  {-1, 1},  {0.25, 1}, {0.05, 0.5},
                       {0.05, 0.5}, {0.05, 0.5}, {0, 0.5},    {0.5, 1}, {0, 0.1}, {0, 1}})
              .canonicalize([](double* v) {
                double* points[] = {v};
                to_eye_frame(points, 1, v + 3, v + 6, v + 9, v[12]);
                v[19] = 0.05 * v[19] * v[19] * v[19];
              }),
          {0.3, -0.2, 0.1}, {0.05, 0.06, 0.04, 0.6, 0.8, 0.02, 0.003})
          .extreme("width 0", {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 0.6, 0.8, 0.02, 0})
          .extreme("width negative",
                   {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 0.6, 0.8, 0.02, -0.003})
          .extreme("width FLT_MAX",
                   {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 0.6, 0.8, 0.02, kFltMaxD})
          .extreme("width over a tiny radius",
                   {1e-31, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 1e-30, 0.05, 0.06, 0.04, 0.6, 0.8, 0.02, 0.01})
          .extreme("depth FLT_MAX",
                   {0.1, 0.1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 0.6, 0.8, kFltMaxD, 0.003})
          .extreme("centre of the eye", {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0.5, 0.05, 0.06, 0.04, 1, 1, 0.02, 0.003})
          .tolerance(Tolerance::absolute(tol::kEyeDisplacementAbs,
                                         "eyeDisplacement's: depth 0.1 times filteredeye's error, its slope at most "
                                         "eye's")));

  registry.add(
      define<float(float, float)>("tessLevel", "criminowl/geometry/tessLevel.glsl", {"mask", "maxLevel"},
                                  [](auto mask, auto max_level) { return criminowl::tessLevel(mask, max_level); })
          .describe("1 + (maxLevel - 1) mask: exactly 1 where the mask is 0")
          .domain({{-0.5, 1.5}, {0, 70}})
          .result_range(1, 64)
          .tolerance(Tolerance::absolute(tol::kTessLevelAbs, "two products and one sum of terms <= 64")));

  registry.add(
      define<Vec3(float, int)>("morphWeights", "criminowl/geometry/morphBlend.glsl", {"blend", "count"},
                               [](auto blend, int count) { return criminowl::morphWeights(blend, count); })
          .describe("(floor target, ceil target, smoothstep weight) of a blend in [0, count - 1], clamped")
          .domain({{-3, 300}, {-2, 260}})
          .extreme("one target", {0.7, 1})
          .extreme("no targets", {2.5, 0})
          .extreme("negative count", {2.5, -100})
          .extreme("the largest count", {1e9, 2147483647})
          .extreme("blend at the last target", {199, 200})
          .extreme("blend past the last target", {199.3, 200})
          .result_range(0, 16777216)
          .tolerance(Tolerance::absolute(tol::kMorphWeightsAbs, "exact indices; four roundings of the polynomial")));

  registry.add(define<Vec3(Vec3, Vec3, float)>("morphBlend", "criminowl/geometry/morphBlend.glsl", {"a", "b", "weight"},
                                               [](auto a, auto b, auto w) { return criminowl::morphBlend(a, b, w); })
                   .describe("a (1 - w) + b w, w clamped to [0, 1]: exact at 0 and 1")
                   .domain({{-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-2, 2}, {-0.5, 1.5}})
                   .extreme("opposite FLT_MAX", {kFltMaxD, kFltMaxD, kFltMaxD, -kFltMaxD, -kFltMaxD, -kFltMaxD, 0.5})
                   .extreme("weight huge", {1, 2, 3, 4, 5, 6, kFltMaxD})
                   .tolerance(Tolerance::absolute(tol::kMorphBlendAbs, "two products and a sum of terms <= 2")));
}

}  // namespace criminowl::harness
