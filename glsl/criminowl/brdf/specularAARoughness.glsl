/*
name: specularAARoughness
description: specular antialiasing: the perceptual roughness widened by the normals a pixel
  averages, so that a highlight is no sharper than supersampling shows it. Two sources of normal
  variance within the footprint, both added to GGX's alpha^2 in slope space, where the variance of
  a Beckmann-like lobe of roughness alpha is alpha^2 / 2 per axis (Kaplanyan et al. 2016, sec. 4;
  Toksvig 2005):
    resolved:  the normal's change across the pixel, n's screen derivatives dndx, dndy (dFdx and
               dFdy of the shading normal in the fragment stage, or given): over a pixel filter of
               variance kSpecularAAPixelVariance per axis the linearised normal n + x dndx + y dndy
               spreads by sigma^2 = kSpecularAAPixelVariance (|dndx|^2 + |dndy|^2) (Tokuyoshi and
               Kaplanyan 2019, Eq. 13 and Listing 1, the isotropic form). 1/12: the box filter of one
               pixel, the filter a supersampled pixel's mean is (their Gaussian's 1/(2 pi) widened
               the highlights at the owl's silhouettes past a 64-sample box reference);
    removed:   detail the footprint has filtered out before shading (footprint-limited bump noise,
               whose normal no longer varies), given as its slope variance per axis,
               slopeVariance (for a bump b h: b^2 E|removed grad h|^2 / 3; woodd's variance output)
               (Toksvig 2005: the variance the averaged normal loses).
    alpha'^2 = clamp(alpha^2 + min(2 (sigma^2 + slopeVariance), kSpecularAAMaxKernel), 0, 1),
    alpha = r^2,  result = sqrt(alpha') = (alpha'^2)^(1/4)
  The kernel is capped at kSpecularAAMaxKernel = 0.18 (Tokuyoshi and Kaplanyan's kappa), so that
  at silhouettes, where the normal's derivatives are large and unreliable, a smooth surface does
  not turn fully rough. Zero derivatives and zero slope variance return the roughness (clamped to
  [0, 1]) to within one rounding of its square roots.
use: float specularAARoughness(float roughness, vec3 dndx, vec3 dndy, float slopeVariance)
reference: Toksvig 2005, "Mipmapping Normal Maps", J. Graphics Tools 10(3); Kaplanyan, Hill,
  Patney and Lefohn 2016, "Filtering Distributions of Normals for Shading Antialiasing", HPG;
  Tokuyoshi and Kaplanyan 2019, "Improved Geometric Specular Antialiasing", I3D, Eq. 13 and
  Listing 1 (the isotropic kernel from the normal's screen derivatives, and kappa = 0.18)
guards:
  - roughness outside [0, 1]: clamped.
  - derivatives of any size (silhouettes, inf): each squared length is clamped to kFltMax, the
    kernel to kSpecularAAMaxKernel.
  - slopeVariance negative: 0 (max with 0), as a negative sigma^2 cannot arise but rounding might.
tolerance: abs 1e-6 (tol::kSpecularAARoughnessAbs): alpha'^2 in [0, 1] carries a few u of
  relative error (r^4 three roundings, the sums two, the products of the kernel two), and the
  fourth root divides a relative error by four and adds its two square roots' (GLSL's sqrt is
  inherited from 1 / inversesqrt: a few u each), so the result, at most 1, is within about 1e-7
  of the double's; 1e-6 leaves room for a GPU whose sqrt is looser.
*/
#ifndef FNC_SPECULARAAROUGHNESS
#define FNC_SPECULARAAROUGHNESS

#include "criminowl/math/constants.glsl"

const float kSpecularAAPixelVariance = 1.0 / 12.0;
const float kSpecularAAMaxKernel = 0.18;

float specularAARoughness(float roughness, vec3 dndx, vec3 dndy, float slopeVariance) {
  float r = clamp(roughness, 0.0, 1.0);
  float a2 = r * r * (r * r);
  float dx = min(dot(dndx, dndx), kFltMax);
  float dy = min(dot(dndy, dndy), kFltMax);
  float sigma2 = kSpecularAAPixelVariance * min(dx + dy, kFltMax);
  float v = min(max(sigma2, 0.0) + max(slopeVariance, 0.0), kFltMax);
  float kernel = min(2.0 * v, kSpecularAAMaxKernel);
  float filtered = clamp(a2 + kernel, 0.0, 1.0);
  return sqrt(sqrt(filtered));
}

#endif
