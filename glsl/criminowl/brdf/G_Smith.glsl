/*
name: G_Smith
description: the Smith shadowing-masking term as the separable product of the view's and the
  light's Schlick-GGX G1: the fraction of microfacets lit and seen, in [0, 1].
use: float G_Smith(float NoV, float NoL, float k)
reference: Smith 1967, "Geometrical Shadowing of a Random Rough Surface" (the separable form);
  Karis 2013, "Real Shading in Unreal Engine 4", section "Specular G":
    G_Smith = G_SchlickGGX(NoV, k) G_SchlickGGX(NoL, k)
  with k from k_SchlickGGXDirect (analytic lights) or k_SchlickGGXIBL (image-based lighting).
guards: those of G_SchlickGGX (NoV, NoL and k clamped; k = 0 at a zero cosine gives 0); the
  product of two values in [0, 1] stays in [0, 1].
tolerance: 16 ULP: two G_SchlickGGX errors (6.5u each, u = 2^-24) and the product's 0.5u, an ULP
  being at least u of the value.
*/
#ifndef FNC_G_SMITH
#define FNC_G_SMITH

#include "criminowl/brdf/G_SchlickGGX.glsl"

float G_Smith(float NoV, float NoL, float k) {
  return G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k);
}

#endif
