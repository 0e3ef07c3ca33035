/*
name: importanceSampleGGX
description: GGX (Trowbridge-Reitz) importance sampling of the half vector. importanceSampleGGX maps
  a point Xi of the unit square to a half vector H in the tangent frame (z = the normal N) with
  density D(H) (N.H) over solid angle; pdfGGX is the density of the reflected direction
  L = reflect(-V, H) that such an H produces: D (N.H) / (4 V.H). tangentToWorld rotates a tangent-
  frame direction into the frame of the unit normal N.
use: vec3 importanceSampleGGX(vec2 Xi, float roughness); float pdfGGX(float NoH, float VoH,
  float roughness); vec3 tangentToWorld(vec3 v, vec3 N)
reference: Walter, Marschner, Li & Torrance 2007, "Microfacet Models for Refraction through Rough
  Surfaces", Eq. 35 (theta_m = atan(alpha sqrt(xi1) / sqrt(1 - xi1)), phi = 2 pi xi2) and Eq. 14
  (the Jacobian 1 / (4 |o.m|)); Karis 2013, "Real Shading in Unreal Engine 4", ImportanceSampleGGX
  (alpha = roughness^2; cos^2 theta = (1 - xi) / (1 + (alpha^2 - 1) xi)); Duff et al. 2017,
  "Building an Orthonormal Basis, Revisited", JCGT 6(1), Listing 3 (the frame of N).
  What the code computes, with d = (1 - Xi.y) + alpha^2 Xi.y (Karis's 1 + (alpha^2 - 1) Xi.y as a sum
  of two non-negative terms: the textbook form cancels at Xi.y near 1, where d is as small as
  alpha^2 and float's rounding of alpha^2 - 1 is 1e-2 of it at the smallest alpha):
    cosTheta = sqrt((1 - Xi.y) / d), sinTheta = sqrt(alpha^2 Xi.y / d),
    H = (sinTheta cos(2 pi Xi.x), sinTheta sin(2 pi Xi.x), cosTheta).
  sinTheta comes from its own closed form rather than sqrt(1 - cosTheta^2), which cancels
  catastrophically at low roughness (cosTheta near 1: 1e-7 absolute error in cos^2 becomes 5e-4 in
  a sinTheta of 1e-4).
guards:
  - Xi outside [0, 1]^2 and roughness outside [0, 1] are clamped (alpha^2 of a huge roughness
    overflows, and inf * 0 at Xi.y = 0 is NaN).
  - roughness 0 (a delta lobe): alpha is at least kGGXMinAlpha, D_GGX's own floor, so the samples
    follow the lobe pdfGGX describes; d >= alpha^2 > 0 then, and the d < FLT_MIN branch (H = +Z)
    only catches a GPU that flushes alpha^2 to 0.
  - pdfGGX: NoH clamped to [0, 1], VoH to at least FLT_MIN (a grazing half vector divides by 0), the
    result capped at FLT_MAX (D is finite but large at roughness 0).
  - tangentToWorld: v and N go through safenormalize, and one without a direction (zero or
    denormal: safenormalize gives 0) is taken as +Z; the frame divides by sign(N.z) + N.z, at least
    1 in magnitude; the result, safenormalize of a unit vector in that orthonormal frame (never
    zero), is a unit vector.
tolerance: abs 2e-6 per component of H (sqrt of a ratio: 2.5 ULP division and sqrt 3 ULP; sin and
  cos of 2 pi Xi.x are not bounded by GLSL 4.50 section 4.7.1, llvmpipe measures under 1 ULP);
  pdfGGX relative 1e-5 (D_GGX's and one division); tangentToWorld abs 4e-6 (two safenormalizes
  and a 3-term sum).
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/brdf/D_GGX.hpp"
#include "criminowl/math/constants.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> importanceSampleGGX(glm::vec<2, T> Xi, T roughness) {
  const glm::vec<2, T> xi = glm::clamp(Xi, T(0), T(1));
  const T r = glm::clamp(roughness, T(0), T(1));
  const T a = glm::max(r * r, T(kGGXMinAlpha));
  const T a2 = a * a;
  const T d = (T(1) - xi.y) + a2 * xi.y;
  if (!(d >= T(kFltMin))) return glm::vec<3, T>(T(0), T(0), T(1));
  const T cosTheta = glm::sqrt((T(1) - xi.y) / d);
  const T sinTheta = glm::sqrt(a2 * xi.y / d);
  const T phi = T(kTwoPi) * xi.x;
  return glm::vec<3, T>(sinTheta * glm::cos(phi), sinTheta * glm::sin(phi), cosTheta);
}

template <class T>
T pdfGGX(T NoH, T VoH, T roughness) {
  const T nh = glm::clamp(NoH, T(0), T(1));
  const T vh = glm::max(VoH, T(kFltMin));
  return glm::min(D_GGX(nh, roughness) * (nh / (T(4) * vh)), T(kFltMax));
}

template <class T>
glm::vec<3, T> tangentToWorld(glm::vec<3, T> v, glm::vec<3, T> N) {
  glm::vec<3, T> t = safenormalize(v);
  if (t == glm::vec<3, T>(0)) t = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  glm::vec<3, T> n = safenormalize(N);
  if (n == glm::vec<3, T>(0)) n = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  const T s = n.z >= T(0) ? T(1) : T(-1);
  const T a = T(-1) / (s + n.z);
  const T b = n.x * n.y * a;
  const glm::vec<3, T> tangent(T(1) + s * n.x * n.x * a, s * b, -s * n.x);
  const glm::vec<3, T> bitangent(b, s + n.y * n.y * a, -n.y);
  return safenormalize(t.x * tangent + t.y * bitangent + t.z * n);
}

}  // namespace criminowl
