/*
name: cookTorrance
description: the light reflected towards v by a surface with normal n, lit by a unit-radiance
  light from l: the Cook-Torrance specular microfacet BRDF with GGX's D, Schlick-GGX's G matched
  to Smith and Schlick's F, plus a Lambertian diffuse term for what the specular does not
  reflect, times the cosine NoL. Metals (metallic 1) have no diffuse term and albedo as F0;
  dielectrics (metallic 0) F0 = 0.04 and a diffuse albedo. Every channel is >= 0.
use: vec3 cookTorrance(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metallic)
reference: Cook & Torrance 1982, "A Reflectance Model for Computer Graphics" (the microfacet
  BRDF D G F / (4 NoV NoL)); Walter et al. 2007, Eq. 33 (D_GGX_Perceptual); Karis 2013, "Real Shading in
  Unreal Engine 4" (k_SchlickGGXDirect, F_Schlick, the metallic parameterisation):
    F0 = 0.04 (1 - metallic) + albedo metallic,  F = F_Schlick(F0, VoH),  kd = (1 - F)(1 - metallic),
    result = (kd albedo / pi + F (D G / max(4 NoV NoL, kFltMin))) NoL,
    D = D_GGX_Perceptual(NoH, r),  G = G_Smith(NoV, NoL, k_SchlickGGXDirect(r)),  h = (v + l) / |v + l|
guards:
  - n, v, l need not be unit length: each goes through safenormalize (any finite length); a
    zero vector has no direction and gives vec3(0).
  - l or v below (or on) the horizon, NoL <= 0 or NoV <= 0: vec3(0). So v = -l never reaches
    safenormalize(v + l) = 0 (with both cosines > 0, |v + l| > 0).
  - NoV, NoL, NoH, VoH rounded above 1: clamped to 1 (D_GGX_Perceptual, G_Smith and F_Schlick clamp too).
  - roughness, metallic and albedo outside [0, 1]: clamped. Roughness 0 is D_GGX_Perceptual's smallest
    lobe (alpha 0.002025).
  - 4 NoV NoL underflowing to 0 for tiny positive cosines: the denominator is at least kFltMin.
    G / (4 NoV NoL) = 1 / (4 (NoV (1 - k) + k)(NoL (1 - k) + k)) <= 1 / (4 k^2) <= 16 (k >= 1/8),
    and the guard keeps that bound, so the result is at most 16 D_GGX_Perceptual's peak (77625) plus the
    diffuse 1 / pi: below 1.25e6.
tolerance: relative 7.9e-4 per channel (harness/library/tolerances_brdf.hpp), from the conditioning of
  the inputs: NoH is a float dot product of float unit vectors, off by about 12u (u = 2^-24) of 1
  wherever it is computed, and D's relative sensitivity |dD/dNoH| / D = 4 NoH (1 - a2) / d peaks at
  4 (1 - a2) / a2 at NoH = 1: 1020 at roughness 0.25, 7.3e-4; NoV and NoL are off by 8u, relative
  to cosines >= 1/64 that is 6.1e-5 through the factor NoL and G / (4 NoV NoL); the terms' own
  roundings add 2.6e-6. The registered check holds roughness >= 0.25, NoV, NoL >= 1/64 and albedo
  >= 1/256 to it (measured 1.1e-4 on cpu32). Outside: for smoother surfaces the error of any float
  evaluation grows as 1 / alpha^2 (the highlight moves with a rounding of the normal); at the
  view's horizon the result jumps to 0 (G / (4 NoV NoL) has a finite limit as NoV -> 0), so float
  and double may disagree by the whole value; an F0 = 0 channel is exactly 0 at VoH = 1 and
  (12u)^5 times D G / (4 NoV NoL) after rounding.
envelope: cookTorrance is tighter than the GLSL 4.60 envelope at its widest: the conditioning above
  takes NoH, NoV and NoL as a round-to-nearest float computes them, where GLSL allows D's divisions
  2.5 ULP, the normalisations' inversesqrt 2 ULP and either rounding direction; so it is a claim
  about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds any conforming GPU
  (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_COOKTORRANCE
#define FNC_COOKTORRANCE

#include "criminowl/brdf/D_GGX_Perceptual.glsl"
#include "criminowl/brdf/F_Schlick.glsl"
#include "criminowl/brdf/G_Smith.glsl"
#include "criminowl/math/constants.glsl"
#include "criminowl/math/safenormalize.glsl"

vec3 cookTorrance(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metallic) {
  n = safenormalize(n);
  v = safenormalize(v);
  l = safenormalize(l);
  float NoV = dot(n, v);
  float NoL = dot(n, l);
  if (!(NoV > 0.0) || !(NoL > 0.0)) return vec3(0.0);
  vec3 h = safenormalize(v + l);
  float NoH = dot(n, h);
  float VoH = dot(v, h);
  NoV = min(NoV, 1.0);
  NoL = min(NoL, 1.0);
  float r = clamp(roughness, 0.0, 1.0);
  float m = clamp(metallic, 0.0, 1.0);
  vec3 a = clamp(albedo, vec3(0.0), vec3(1.0));
  vec3 F0 = vec3(0.04) * (1.0 - m) + a * m;
  float D = D_GGX_Perceptual(NoH, r);
  float G = G_Smith(NoV, NoL, k_SchlickGGXDirect(r));
  vec3 F = F_Schlick(F0, VoH);
  vec3 kd = (1.0 - F) * (1.0 - m);
  vec3 specular = F * (D * G / max(4.0 * NoV * NoL, kFltMin));
  return (kd * a / kPi + specular) * NoL;
}

#endif
