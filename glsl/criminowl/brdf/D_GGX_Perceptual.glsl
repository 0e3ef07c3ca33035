/*
name: D_GGX_Perceptual
description: the GGX (Trowbridge-Reitz) normal distribution function: the density of microfacet
  normals per unit solid angle around h, for a surface of perceptual roughness r (alpha = r^2).
  Normalised: the integral of D(h) (n.h) over the hemisphere is 1.
  Not Filament's D_GGX, hence the name: Filament's D_GGX(roughness, NoH, h) (shaders/src/brdf.fs)
  takes alpha (its `roughness` is the perceptual roughness squared) first, and an h it reads only
  on mobile. A same-named function here would let code ported from Filament compile and compute D
  at other arguments; instead it stops at D_GGX, and Filament's D_GGX(r * r, NoH, h) is
  D_GGX_Perceptual(NoH, r). This function's arguments are those D_GGX had in criminowl before.
use: float D_GGX_Perceptual(float NoH, float roughness)
reference: Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", Eq. 33:
  D = alpha^2 / (pi cos^4(theta) (alpha^2 + tan^2(theta))^2) = alpha^2 / (pi (NoH^2 (alpha^2 - 1) + 1)^2);
  Karis 2013, "Real Shading in Unreal Engine 4", section "Specular D" (alpha = roughness^2).
  The base of the square is evaluated as (1 - NoH)(1 + NoH) + NoH^2 alpha^2, the same number as a
  sum of two non-negative terms: the textbook NoH^2 (alpha^2 - 1) + 1 cancels near NoH = 1, where
  it is as small as alpha^2, and loses a few u / alpha^2 of it (a few % at the smallest alpha below);
  the sum keeps a few u everywhere. So the code computes
    D = alpha^2 / (pi d^2),  d = (1 - NoH)(1 + NoH) + NoH^2 alpha^2,  alpha = max(r^2, kGGXMinAlpha)
guards:
  - NoH outside [0, 1] (a cosine rounded above 1, a back-facing h): clamped to [0, 1].
  - roughness outside [0, 1]: clamped to [0, 1].
  - roughness 0 (a perfect mirror: D is a delta, alpha^2 / 0^2 at NoH = 1): alpha is clamped to at
    least kGGXMinAlpha = 0.002025 (perceptual roughness 0.045, Filament's clamp). The lobe's half
    maximum spans 1 - NoH <= 0.207 alpha^2: 8.5e-7 there, 14 float steps of NoH below 1 (2^-24
    apart); below alpha = 5e-4 it would fall between 1 and the next float, where no float NoH can
    resolve it. Smoother surfaces render as this lobe; D peaks at 1 / (pi alpha^2) = 77625.
tolerance: 16 ULP. alpha^2 carries 1.5u (u = 2^-24), NoH^2 alpha^2 2.5u, (1 - NoH)(1 + NoH) 1.5u
  (1 - NoH is exact for NoH >= 0.5), their non-negative sum 3u; pi d d 7.5u (pi's own rounding
  included); the quotient 14u with GLSL's 2.5 ULP division (5u). An ULP is at least u of the
  value, so 14 ULP, rounded up.
envelope: D_GGX_Perceptual is tighter than the GLSL 4.60 envelope: the sum above counts u, round to
  nearest's half ULP, per rounding, where GLSL leaves the rounding direction undefined (up to 1 ULP
  each); so it is a claim about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds
  any conforming GPU (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_D_GGX_PERCEPTUAL
#define FNC_D_GGX_PERCEPTUAL

#include "criminowl/math/constants.glsl"

// The smallest alpha D_GGX_Perceptual uses: perceptual roughness 0.045 (see the guards above).
const float kGGXMinAlpha = 0.002025;

float D_GGX_Perceptual(float NoH, float roughness) {
  NoH = clamp(NoH, 0.0, 1.0);
  float r = clamp(roughness, 0.0, 1.0);
  float alpha = max(r * r, kGGXMinAlpha);
  float a2 = alpha * alpha;
  float d = (1.0 - NoH) * (1.0 + NoH) + NoH * NoH * a2;
  return a2 / (kPi * d * d);
}

#endif
