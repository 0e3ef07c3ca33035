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
  - roughness 0 (a delta lobe): alpha is at least kGGXMinAlpha, D_GGX_Perceptual's own floor, so the samples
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
  pdfGGX relative 1e-5 (D_GGX_Perceptual's and one division); tangentToWorld abs 4e-6 (two safenormalizes
  and a 3-term sum).
envelope: importanceSampleGGX is far tighter than the envelope under the Vulkan environment's 2^-11
  for sin and cos (GLSL itself leaves them open), which is nearly all of its width; so it is a claim
  about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds any conforming GPU
  (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_IMPORTANCESAMPLEGGX
#define FNC_IMPORTANCESAMPLEGGX

#include "criminowl/brdf/D_GGX_Perceptual.glsl"
#include "criminowl/math/constants.glsl"
#include "criminowl/math/safenormalize.glsl"

vec3 importanceSampleGGX(vec2 Xi, float roughness) {
  vec2 xi = clamp(Xi, 0.0, 1.0);
  float r = clamp(roughness, 0.0, 1.0);
  float a = max(r * r, kGGXMinAlpha);
  float a2 = a * a;
  float d = (1.0 - xi.y) + a2 * xi.y;
  if (!(d >= kFltMin)) return vec3(0.0, 0.0, 1.0);
  float cosTheta = sqrt((1.0 - xi.y) / d);
  float sinTheta = sqrt(a2 * xi.y / d);
  float phi = kTwoPi * xi.x;
  return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

float pdfGGX(float NoH, float VoH, float roughness) {
  float nh = clamp(NoH, 0.0, 1.0);
  float vh = max(VoH, kFltMin);
  return min(D_GGX_Perceptual(nh, roughness) * (nh / (4.0 * vh)), kFltMax);
}

vec3 tangentToWorld(vec3 v, vec3 N) {
  vec3 t = safenormalize(v);
  if (t == vec3(0.0)) t = vec3(0.0, 0.0, 1.0);  // no direction: +Z (see guards)
  vec3 n = safenormalize(N);
  if (n == vec3(0.0)) n = vec3(0.0, 0.0, 1.0);  // no direction: +Z (see guards)
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 tangent = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 bitangent = vec3(b, s + n.y * n.y * a, -n.y);
  return safenormalize(t.x * tangent + t.y * bitangent + t.z * n);
}

#endif
