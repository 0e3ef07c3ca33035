/*
name: integrateBRDF
description: one texel of the split-sum BRDF LUT: the scale A and bias B with which F0 turns into
  the directional albedo of the GGX specular lobe, integral of f_spec cos = F0 A + B, for the view
  angle NoV and perceptual roughness, estimated from the first `samples` Hammersley points.
use: vec2 integrateBRDF(float NoV, float roughness, int samples)
reference: Karis 2013, "Real Shading in Unreal Engine 4", SIGGRAPH course notes, Eq. 8 and
  IntegrateBRDF: with H importance-sampled from D (importanceSampleGGX), L = reflect(-V, H),
  G = G_SchlickGGX(NoL, k) G_SchlickGGX(NoV, k) with k = k_SchlickGGXIBL(roughness) = alpha / 2,
  G_Vis = G VoH / (NoH NoV) and Fc = (1 - VoH)^5:
    A = (1 / n) sum over NoL > 0 of (1 - Fc) G_Vis,   B = (1 / n) sum of Fc G_Vis.
  V = (sqrt(1 - NoV^2), 0, NoV) in the tangent frame; (1 - VoH)^5 as x2 x2 x (exact where pow
  would go through exp2(5 log2 x), undefined at x = 0).
guards:
  - NoV clamped to [1e-4, 1] (Filament's floor: at NoV = 0, G_Vis divides G(NoV) = 0 by NoV = 0).
    With NoV >= 1e-4 every counted sample has NoH > NoV / 2 (NoL > 0 needs 2 VoH NoH > NoV), so
    G_Vis < 2 / NoV^2 = 2e8 and the sum of at most 65536 samples stays finite. The LUT's texel
    centres (i + 0.5) / size lie above 1e-4 for size <= 5000.
  - NoH NoV is kept at least FLT_MIN against rounding; roughness clamped to [0, 1]; samples to
    [1, kIblMaxSamples].
  - not a guard but a property: at grazing NoV and roughness near 0, k = alpha / 2 vanishes, G(NoV)
    masks nothing and A + B grows like 1 / NoV (about 10 at NoV = 1e-4); from NoV = 0.05 it is at
    most 1. The estimator's error at grazing NoV falls only like n^-0.55 (G_Vis is largest for the
    rare half vectors near the horizon): at NoV = 1/64 about 9e-3 with 512 samples, 2.8e-3 with
    4096, under 2e-3 with 16384; at NoV = 1/256 (a 128 LUT's first column) 2.1e-3 with 16384,
    1.4e-3 with 32768 (measured against cpu_reference/ibl.hpp).
tolerance: abs 2e-5 on A and B (each term is a few products, a 2.5 ULP division and
  importanceSampleGGX's 2e-6, all relative to terms of about 1; the mean of n such terms keeps
  that relative error; registered for NoV >= 0.05, where G_Vis stays below 10).
envelope: integrateBRDF is tighter than the envelope under sin and cos's 2^-11 (the Vulkan
  environment's, in importanceSampleGGX; GLSL leaves them open), which is nearly all of its width;
  so it is a claim about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds any
  conforming GPU (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_INTEGRATEBRDF
#define FNC_INTEGRATEBRDF

#include "criminowl/brdf/G_SchlickGGX.glsl"
#include "criminowl/ibl/hammersley.glsl"
#include "criminowl/ibl/iblConstants.glsl"
#include "criminowl/ibl/importanceSampleGGX.glsl"
#include "criminowl/math/constants.glsl"

// The smallest NoV the LUT integrates (see guards).
const float kIntegrateBRDFMinNoV = 1e-4;

vec2 integrateBRDF(float NoV, float roughness, int samples) {
  float nv = clamp(NoV, kIntegrateBRDFMinNoV, 1.0);
  float r = clamp(roughness, 0.0, 1.0);
  int n = clamp(samples, 1, kIblMaxSamples);
  vec3 V = vec3(sqrt(max(1.0 - nv * nv, 0.0)), 0.0, nv);
  float k = k_SchlickGGXIBL(r);
  float gv = G_SchlickGGX(nv, k);
  float A = 0.0;
  float B = 0.0;
  for (int i = 0; i < n; ++i) {
    vec3 H = importanceSampleGGX(hammersley(i, n), r);
    float VoH0 = dot(V, H);
    vec3 L = 2.0 * VoH0 * H - V;
    float NoL = clamp(L.z, 0.0, 1.0);
    if (NoL > 0.0) {
      float NoH = clamp(H.z, 0.0, 1.0);
      float VoH = clamp(VoH0, 0.0, 1.0);
      float Gvis = G_SchlickGGX(NoL, k) * gv * VoH / max(NoH * nv, kFltMin);
      float x = 1.0 - VoH;
      float x2 = x * x;
      float Fc = x2 * x2 * x;
      A += (1.0 - Fc) * Gvis;
      B += Fc * Gvis;
    }
  }
  return vec2(A, B) / float(n);
}

#endif
