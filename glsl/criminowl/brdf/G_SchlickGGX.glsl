/*
name: G_SchlickGGX
description: Schlick's approximation of the Smith masking term G1 of one direction (view or light)
  for GGX, with the remapping k of alpha that Karis 2013 gives for direct and for image-based
  lighting. G1 = NoX / (NoX (1 - k) + k) lies in [0, 1]: 0 at the horizon, 1 at the normal.
use: float G_SchlickGGX(float NoX, float k); float k_SchlickGGXDirect(float roughness);
  float k_SchlickGGXIBL(float roughness)
reference: Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", its rational
  approximation of Smith's G1, v / (v - k v + k);
  Karis 2013, "Real Shading in Unreal Engine 4", section "Specular G": k = alpha / 2 matches
  Schlick's G to Smith's GGX G1; for analytic lights the roughness is remapped to (r + 1) / 2
  first (to tame grazing hot spots), so k = (r + 1)^2 / 8; for image-based lighting k = r^2 / 2.
    G_SchlickGGX = min(NoX / max(NoX (1 - k) + k, kFltMin), 1)
    k_SchlickGGXDirect = (r + 1)^2 * 0.125,  k_SchlickGGXIBL = r * r * 0.5
guards:
  - NoX outside [0, 1] (a cosine rounded above 1, a direction below the horizon): clamped; below
    the horizon G1 is 0.
  - k outside [0, 1]: clamped (every k of the two remappings lies in [0, 0.5]).
  - k = 0 and NoX = 0 (0 / 0; k_SchlickGGXIBL gives k = 0 at roughness 0): the denominator is at
    least kFltMin, so G1 = 0 there. Elsewhere the denominator is at least NoX, so the guard changes
    nothing: it is exactly the limit of the formula for every other input.
  - the denominator is >= NoX in exact arithmetic, but its roundings and GLSL's 2.5 ULP division
    can put the quotient an ULP above 1 where k (1 - NoX) is below an ULP of it: clamped to 1.
  - roughness outside [0, 1] (the k helpers): clamped, so k_SchlickGGXDirect lies in [0.125, 0.5]
    and k_SchlickGGXIBL in [0, 0.5]. Multiplying by 0.125 and 0.5 is exact (no division).
tolerance: G_SchlickGGX 8 ULP: 1 - k 0.5u (u = 2^-24), the product 1u, the non-negative sum 1.5u,
  GLSL's 2.5 ULP division (5u): 6.5u, an ULP being at least u of the value. k_SchlickGGXDirect
  2 ULP: r + 1 0.5u, its square 1.5u, the scaling exact. k_SchlickGGXIBL 1 ULP: one product (0.5u)
  and an exact scaling.
envelope: k_SchlickGGXDirect is tighter than the GLSL 4.60 envelope: its 2 ULP count round to
  nearest, where GLSL leaves the rounding direction undefined and r + 1 and its square may each be 1
  ULP off; so it is a claim about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds
  any conforming GPU (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_G_SCHLICKGGX
#define FNC_G_SCHLICKGGX

#include "criminowl/math/constants.glsl"

float G_SchlickGGX(float NoX, float k) {
  NoX = clamp(NoX, 0.0, 1.0);
  k = clamp(k, 0.0, 1.0);
  return min(NoX / max(NoX * (1.0 - k) + k, kFltMin), 1.0);
}

float k_SchlickGGXDirect(float roughness) {
  float r = clamp(roughness, 0.0, 1.0);
  float s = r + 1.0;
  return s * s * 0.125;
}

float k_SchlickGGXIBL(float roughness) {
  float r = clamp(roughness, 0.0, 1.0);
  return r * r * 0.5;
}

#endif
