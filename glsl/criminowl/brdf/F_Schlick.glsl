/*
name: F_Schlick
description: Schlick's approximation of the Fresnel reflectance at the angle VoH between the view
  and the microfacet normal, from the reflectance F0 at normal incidence: F0 at VoH = 1, rising to
  1 at grazing, per colour channel. Each channel lies in [F0, 1].
  Matches Filament's F_Schlick(f0, VoH) (shaders/src/brdf.fs): same arguments, same order, same
  meaning, so code ported from Filament gives the same numbers (Filament computes f + f0 (1 - f),
  the same value up to rounding; the order below keeps [F0, 1] exact). The order was (VoH, F0)
  before; such a call no longer compiles (a float and a vec3 do not convert into each other), so
  no caller changes its numbers silently.
use: vec3 F_Schlick(vec3 F0, float VoH)
reference: Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", the Fresnel
  approximation F = F0 + (1 - F0) (1 - cos)^5; Karis 2013, "Real Shading in Unreal Engine 4",
  section "Specular F" (with VoH as the cosine). The fifth power is two squarings and a product
  (no pow: exp2(5 log2 x) is undefined at x = 0 and costs 3 ULP of exp2 more):
    F = F0 + (1 - F0) f,  f = x^2 x^2 x,  x = 1 - VoH
guards:
  - VoH outside [0, 1] (a cosine rounded above 1 makes x < 0; back-facing): clamped to [0, 1].
  - F0 outside [0, 1] (a reflectance): clamped per channel. F0 = 0 gives f, F0 = 1 gives 1.
  - the order F0 + (1 - F0) f keeps every channel in [F0, 1] after rounding too: the sum of F0
    and a non-negative product is >= F0, and F0 + fl(1 - F0) rounds to exactly 1, an upper bound
    of the sum (rounding is monotone). So F_Schlick(F0, 1) = F0 and F_Schlick(F0, 0) = 1 exactly.
tolerance: 8 ULP per channel: x is exact for VoH >= 0.5 (0.5u, u = 2^-24, below), its fifth
  power 5 times that plus three products: 4u; 1 - F0 0.5u, the product 5u, the non-negative sum
  5.5u; an ULP is at least u of the value.
envelope: F_Schlick is tighter than the GLSL 4.60 envelope: the sum above counts u, round to
  nearest's half ULP, per rounding, where GLSL leaves the rounding direction undefined (up to 1 ULP
  each); so it is a claim about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds
  any conforming GPU (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_F_SCHLICK
#define FNC_F_SCHLICK

vec3 F_Schlick(vec3 F0, float VoH) {
  VoH = clamp(VoH, 0.0, 1.0);
  F0 = clamp(F0, vec3(0.0), vec3(1.0));
  float x = 1.0 - VoH;
  float x2 = x * x;
  float f = x2 * x2 * x;
  return F0 + (1.0 - F0) * f;
}

#endif
