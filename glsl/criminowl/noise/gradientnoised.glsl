/*
name: gradientnoised
description: gradientnoise with its analytic gradient: vec4(n, dn/dx, dn/dy, dn/dz). The value is
  gradientnoise's, the same operations in the same order (bit for bit on the CPU mirrors). Within a
  cell n = K sum_c W_c(s) (g_c . d_c), with g_c the corner's cube-edge gradient (constant in the
  cell) and d_c = f - corner, so the derivative is taken through the three lerps:
    d lerp(a, b, s) = da + s (db - da) + (b - a) ds,   ds/df = 30 f^2 (f - 1)^2
  (the quintic fade's derivative). The fade's derivative is 0 at the faces, so the gradient is
  continuous across cells (the noise is C2). One evaluation gives what central differences need
  seven for, exactly rather than to O(h^2).
use: vec4 gradientnoised(vec3 p)
reference: Perlin 2002, "Improving Noise" (the noise); Quilez, "Value noise derivatives" and
  "Gradient noise derivatives" (iquilezles.org, 2008 and 2017: the derivative of the fade-weighted
  trilinear blend)
guards: gradientnoise's. Past kNoiseMaxCoord (where p is clamped) the value is constant and the
  gradient is that of the clamped point, not 0: a footprint that large has no detail left to show.
tolerance: abs 4e-5 (tol::kGradientnoisedAbs) per component: the value's 2e-5; each gradient
  component goes through three lerps whose fades are off by up to 1.15e-6 on differences of at
  most 2 (the corner gradients' components are 0 or +-1), 7e-6 for three, and one term of the
  fade's derivative (at most 1.875, off by 8 ULP: 9e-7) times a corner difference of at most 4:
  3.6e-6; 1.1e-5 in all, times the scale, doubled for the GPU's contraction freedom.
*/
#ifndef FNC_GRADIENTNOISED
#define FNC_GRADIENTNOISED

#include "criminowl/noise/gradientnoise.glsl"

// The cube-edge gradient of gradientnoiseGrad as a vector: su on axis iu, sv on axis iv.
vec3 gradientnoiseGradVector(uint h) {
  uint g = h >> 28u;
  uint iu = g < 8u ? 0u : 1u;
  uint iv = g < 4u ? 1u : (g == 12u || g == 14u ? 0u : 2u);
  vec3 v = vec3(0.0);
  v[iu] = 1.0 - 2.0 * float(g & 1u);
  v[iv] = 1.0 - float(g & 2u);
  return v;
}

vec4 gradientnoised(vec3 p) {
  vec3 q = clamp(p, -kNoiseMaxCoord, kNoiseMaxCoord);
  vec3 c = floor(q);
  vec3 f = q - c;
#ifdef CRIMINOWL_HALF
  uvec3 i0 = uvec3(ivec3(c)) & kNoiseCellMask;
#else
  vec3 cw = c - kNoisePeriod * floor(c * kNoiseInversePeriod);
  uvec3 i0 = uvec3(cw);
#endif
  uvec3 i1 = (i0 + 1u) & kNoiseCellMask;
  vec3 g = f - 1.0;
  uint h000 = pcg3d(uvec3(i0.x, i0.y, i0.z)).x;
  uint h100 = pcg3d(uvec3(i1.x, i0.y, i0.z)).x;
  uint h010 = pcg3d(uvec3(i0.x, i1.y, i0.z)).x;
  uint h110 = pcg3d(uvec3(i1.x, i1.y, i0.z)).x;
  uint h001 = pcg3d(uvec3(i0.x, i0.y, i1.z)).x;
  uint h101 = pcg3d(uvec3(i1.x, i0.y, i1.z)).x;
  uint h011 = pcg3d(uvec3(i0.x, i1.y, i1.z)).x;
  uint h111 = pcg3d(uvec3(i1.x, i1.y, i1.z)).x;
  float n000 = gradientnoiseGrad(h000, f.x, f.y, f.z);
  float n100 = gradientnoiseGrad(h100, g.x, f.y, f.z);
  float n010 = gradientnoiseGrad(h010, f.x, g.y, f.z);
  float n110 = gradientnoiseGrad(h110, g.x, g.y, f.z);
  float n001 = gradientnoiseGrad(h001, f.x, f.y, g.z);
  float n101 = gradientnoiseGrad(h101, g.x, f.y, g.z);
  float n011 = gradientnoiseGrad(h011, f.x, g.y, g.z);
  float n111 = gradientnoiseGrad(h111, g.x, g.y, g.z);
  vec3 s = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  vec3 ds = 30.0 * (f * f) * (g * g);
  float x00 = n000 + s.x * (n100 - n000);
  float x10 = n010 + s.x * (n110 - n010);
  float x01 = n001 + s.x * (n101 - n001);
  float x11 = n011 + s.x * (n111 - n011);
  float y0 = x00 + s.y * (x10 - x00);
  float y1 = x01 + s.y * (x11 - x01);
  float value = kNoiseScale * (y0 + s.z * (y1 - y0));
  vec3 g000 = gradientnoiseGradVector(h000);
  vec3 g100 = gradientnoiseGradVector(h100);
  vec3 g010 = gradientnoiseGradVector(h010);
  vec3 g110 = gradientnoiseGradVector(h110);
  vec3 g001 = gradientnoiseGradVector(h001);
  vec3 g101 = gradientnoiseGradVector(h101);
  vec3 g011 = gradientnoiseGradVector(h011);
  vec3 g111 = gradientnoiseGradVector(h111);
  vec3 dx00 = g000 + s.x * (g100 - g000) + vec3(ds.x * (n100 - n000), 0.0, 0.0);
  vec3 dx10 = g010 + s.x * (g110 - g010) + vec3(ds.x * (n110 - n010), 0.0, 0.0);
  vec3 dx01 = g001 + s.x * (g101 - g001) + vec3(ds.x * (n101 - n001), 0.0, 0.0);
  vec3 dx11 = g011 + s.x * (g111 - g011) + vec3(ds.x * (n111 - n011), 0.0, 0.0);
  vec3 dy0 = dx00 + s.y * (dx10 - dx00) + vec3(0.0, ds.y * (x10 - x00), 0.0);
  vec3 dy1 = dx01 + s.y * (dx11 - dx01) + vec3(0.0, ds.y * (x11 - x01), 0.0);
  vec3 gradient = kNoiseScale * (dy0 + s.z * (dy1 - dy0) + vec3(0.0, 0.0, ds.z * (y1 - y0)));
  return vec4(value, gradient);
}

#endif
