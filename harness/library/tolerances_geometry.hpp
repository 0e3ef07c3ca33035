// criminowl harness: the named tolerances of the geometry functions (glsl/criminowl/geometry/),
// over the domains registered in harness/library/library_geometry.cpp. The derivations are in each
// function's doc block; GLSL 4.50 section 4.7.1: + - * correctly rounded, / 2.5 ULP,
// inversesqrt 2 ULP. u = 2^-24, float's unit roundoff.
#pragma once

#include "harness/library/tolerances.hpp"

namespace criminowl::harness::tol {

// Two products and two sums of terms <= 2 (|p_i| <= 2), each rounded by 0.5 ULP(4) = 2.4e-7.
constexpr double kFlatTessellationAbs = 2e-6;
// safenormalize's 1e-6 (kSafenormalizeAbs) on each m_i enters the projection twice with lever
// |p - q_i| <= 2 sqrt 3 (|p_i| <= 1), plus the roundings of the dot products and of the two weighted sums.
constexpr double kPhongTessellationAbs = 1e-5;
// phongTessellation's bound (the blend's weight is <= 1) plus a few roundings of terms <= 2.
constexpr double kBlendTessellationAbs = 1e-5;
// The frame's normalisations (1e-6 each) with lever |d| / radius <= 12, the dot products and
// GLSL's 2.5 ULP division of results <= 12.
constexpr double kEyeCoordinatesAbs = 2e-5;
// s carries eyeCoordinates' error and safelength's 4 ULP; the ramp's slope is 1.5 / (0.25 k) <= 6: 1.3e-4.
constexpr double kEyeMaskAbs = 2e-4;
// The largest of three eyeMask values: the same bound.
constexpr double kEyeEdgeMaskAbs = 2e-4;
// depth <= 0.1 times (eye's kEyeAbs 1e-3 plus eyeCoordinates' 2e-5 on q times the pattern's
// slope <= 60 and the rim's slope 15): 0.1 * 2.5e-3.
constexpr double kEyeDisplacementAbs = 2.5e-4;
// Two products and one sum of terms <= 64 (mix): 0.5 ULP(64) = 3.8e-6 each.
constexpr double kTessLevelAbs = 2e-5;
// The indices are exact; t^2 (3 - 2t) for t in [0, 1) takes four roundings of values <= 3.
constexpr double kMorphWeightsAbs = 1e-6;
// Two products and a sum of terms <= 2: 0.5 ULP(2) + 0.5 ULP(2) + 0.5 ULP(4) = 5e-7.
constexpr double kMorphBlendAbs = 1e-6;
// gl_TessCoord's three components sum to 1 up to the tessellator's float roundings of u, v and
// 1 - u - v (one or two ULP of 1 each): 2e-6 is generous and still catches a wrong component.
constexpr double kTessCoordSumAbs = 2e-6;

// The double mirror against an independent long-double evaluation of the same formula: double's
// unit roundoff 1.1e-16 times a few dozen operations on values <= 4, with a wide margin.
constexpr double kDoubleMirrorAbs = 1e-12;

// The transform-feedback comparisons (tests/geometry/): a GPU vertex against the double CPU
// mirror of the stages. The vertex stage is morphBlend and safenormalize: their bounds.
constexpr double kVertexStageAbs = kMorphBlendAbs + kSafenormalizeAbs;
// The evaluation stage: the tessellation bound (the test mesh has |p| <= 1), its interpolated
// normal (safenormalize) times the carving depth (<= 0.1), plus the displacement's bound.
constexpr double kEvaluationStageAbs = kBlendTessellationAbs + kEyeDisplacementAbs + 0.1 * kSafenormalizeAbs;

// The evaluation stage's normals: flatTessellation of unit normals (its bound) over an
// interpolated length of at least 1/2 on a mesh as fine as the tests' (doubling the relative
// error), then safenormalize's own bound.
constexpr double kEvaluationNormalAbs = 2 * kFlatTessellationAbs + kSafenormalizeAbs;

// The draw test's depth at the sphere's nearest point: the 2-level icosphere's chords stand at
// most 1 - cos(0.16 rad) = 0.013 inside the unit sphere at a vertex-free point, scaled by 0.5 and
// halved by the depth range; Phong tessellation only reduces it.
constexpr double kDrawDepthAbs = 0.004;

// The draw test's interpolated normal at the sphere's nearest point: within the angle from a
// triangle's centroid to its corners on the 2-level icosphere, 0.16 rad, of the sphere's normal.
constexpr double kDrawNormalAngle = 0.16;

}  // namespace criminowl::harness::tol
