/*
name: gradientnoise
description: 3D gradient noise (Perlin): a pseudo-random gradient at every integer lattice point,
  blended with the quintic fade s(t) = 6t^5 - 15t^4 + 10t^3 (C2, so normals taken from finite
  differences of a height built from it show no creases at cell faces).
  Lattice: the gradient of lattice point c comes from the top 4 bits of pcg3d(c wrapped into
  [0, 65536)^3).x, so the noise repeats every kNoisePeriod = 65536 cells along each axis (the
  documented period) and shows no shorter period (pcg3d has none).
  Gradients, Perlin 2002's grad() from g = h >> 28: u = g < 8 ? d.x : d.y; v = g < 4 ? d.y :
  (g == 12 || g == 14 ? d.x : d.z); g.d = ((g & 1) != 0 ? -u : u) + ((g & 2) != 0 ? -v : v), with
  d = f - corner: the 12 cube-edge vectors (+-1, +-1, 0), (+-1, 0, +-1), (0, +-1, +-1), four of
  them twice to fill 16. Written branch-free, the same values: u and v picked by an index, the
  signs as a multiply by 1 - 2 (g & 1) and 1 - (g & 2) (exact); with the ternaries the CPU mirror
  mispredicted on every random gradient and ran 2.5 times slower.
  Interpolation: s = f^3 (f (6f - 15) + 10) per axis, a + s (b - a) along x, then y, then z.
  Exactly 0 at lattice points: f = 0 puts weight 1 on the corner with d = 0.
  Range |n| <= 1: each gradient has two components +-1 and one 0, so |g.d| <= |d_a| + |d_b|, at
  most the sum of the two largest |d_i| of that corner. The weights W_c = w_x w_y w_z are
  separable, so per axis sum_c W_c |d_c,x| = (1 - s) f + s (1 - f) = 1/2 - 2 (s - 1/2)(f - 1/2)
  <= 1/2 (s - 1/2 and f - 1/2 have the same sign). The axes a, b differ from corner to corner, so
  the per-axis sums give only 3/2; the tight bound is M = max over f of sum_c W_c (sum of the two
  largest |d_c,i|), which gradients pointing along each corner's two largest components reach:
  M = 1.036354, at f = (0.4815, 0.5, 0.6447) and its mirror images (the known ~1.036 of improved
  noise; tests/noise/gradientnoise_test.cpp recomputes it). So the trilinear sum is scaled by
  kNoiseScale = 0.964: |n| <= 1.036354 * 0.964 < 0.99905, which leaves 1e-3 for float rounding
  (2e-5, below). A scale keeps the noise C2 where a clamp would crease the rare peaks.
  Measured over 2^22 seeded points: min -0.9477, max 0.9584, mean -2.0e-4, sd 0.260.
  Slope: the same per-corner maximisation of dn/dx gives |dn/dx_k| <= 3.75 kNoiseScale = 3.615
  per axis (reached at the cell centre), so |n(p + h) - n(p)| <= 3.615 |h|_1 everywhere (the fade
  has zero slope at the faces, so the bound holds across cells and across the period's wrap).
use: float gradientnoise(vec3 p)
reference: Perlin 2002, "Improving Noise", SIGGRAPH 2002 (ACM TOG 21(3)), section 3 (the fade
  6t^5 - 15t^4 + 10t^3) and section 4 (the 12 gradients and grad()); the hash: pcg3d (Jarzynski &
  Olano 2020)
guards:
  - p is clamped to +-kNoiseMaxCoord = 2^100 (which also catches an inf from a caller's
    p * frequency overflow), so floor and the wrap only see finite values. Every float beyond 2^24
    is an integer: there the noise is 0 (a lattice point). Float resolves a cell into 2^(24 - e)
    steps at |p| ~ 2^e (2^-18 of a cell at 64); the double mirror evaluated on the same float
    input has the same cell and f, so the checked error does not grow with |p|.
  - The cell is wrapped exactly, cw = c - kNoisePeriod * floor(c * 2^-16): c is an integer-valued
    float and the period a power of two, so the scaling, floor, product and the difference (an
    integer in [0, 65536), hence representable) are all exact, and the uint conversion only sees
    [0, 65536) (converting an out-of-range float is undefined). The multiply by 2^-16 instead of a
    division by 65536: GLSL allows division 2.5 ULP, a multiply by a power of two is exact.
  - In float16_t (CRIMINOWL_HALF, the vk-f16 backend; the mirror on criminowl::half), 65536 and
    2^100 are infinite, so the wrap would compute inf * 0: p is clamped to +-2^15 and the cell
    converts through int, which gives the same word modulo 2^16 (two's complement) as the wrap.
  - f = q - c is exact for q >= 0 and q <= -1/2 (Sterbenz); for q in (-1/2, 0) 1 + q rounds, by at
    most 2^-25, and to f = 1 for -2^-25 <= q < 0: the face of the next cell, where the noise takes
    the same value (continuous, no jump); i1 = (i0 + 1) & 65535 hashes that face as the next cell
    does.
tolerance: abs 2e-5 (tol::kGradientnoiseAbs): each float fade is off by at most 1.15e-6
  (exhaustive over the floats in [0, 1)), and a fade moves the result by at most |b - a| <= 4
  times that (corner values |g.d| <= 2): 1.4e-5 for three; d and g.d add 3 roundings of 2^-24, each
  lerp at most 10 u (u = 2^-24) while its inputs' errors pass with weights summing to 1: 33 u =
  2e-6 in all, the scale 0.5 ULP. No division or transcendental: GLSL's + - * are correctly
  rounded, so the GPU has the same bound (an FMA contraction only removes roundings).
*/
#ifndef FNC_GRADIENTNOISE
#define FNC_GRADIENTNOISE

#include "criminowl/noise/pcg3d.glsl"

// The lattice repeats every 65536 cells on each axis: cells are hashed modulo 2^16.
const uint kNoiseCellMask = 65535u;
#ifdef CRIMINOWL_HALF
// float16_t: 65536 and 2^100 are infinite in half. p is clamped to +-2^15 instead (every half past
// 2^11 is a lattice point anyway), and the cell, at most 2^15 in magnitude, converts through int
// to its word: the same word modulo 2^16 as the float's wrap below.
const float kNoiseMaxCoord = 32768.0;
#else
const float kNoisePeriod = 65536.0;
const float kNoiseInversePeriod = 0.0000152587890625;  // 2^-16, exact
// 2^100: clamps p (and inf) far beyond 2^24, where every float is a lattice point anyway.
const float kNoiseMaxCoord = 1267650600228229401496703205376.0;
#endif
// 0.964 < 1 / 1.036354, the largest trilinear sum the 12 gradients can produce: |n| < 0.99905.
const float kNoiseScale = 0.964;

// Perlin 2002's grad(): d dotted with the cube-edge gradient picked by the hash's top 4 bits, with
// an index and a multiply by +-1 (exact) in place of branches: the same values as Perlin's ternaries.
float gradientnoiseGrad(uint h, float dx, float dy, float dz) {
  uint g = h >> 28u;
  float d[3] = float[3](dx, dy, dz);
  uint iu = g < 8u ? 0u : 1u;
  uint iv = g < 4u ? 1u : (g == 12u || g == 14u ? 0u : 2u);
  float su = 1.0 - 2.0 * float(g & 1u);
  float sv = 1.0 - float(g & 2u);
  return su * d[iu] + sv * d[iv];
}

float gradientnoise(vec3 p) {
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
  float n000 = gradientnoiseGrad(pcg3d(uvec3(i0.x, i0.y, i0.z)).x, f.x, f.y, f.z);
  float n100 = gradientnoiseGrad(pcg3d(uvec3(i1.x, i0.y, i0.z)).x, g.x, f.y, f.z);
  float n010 = gradientnoiseGrad(pcg3d(uvec3(i0.x, i1.y, i0.z)).x, f.x, g.y, f.z);
  float n110 = gradientnoiseGrad(pcg3d(uvec3(i1.x, i1.y, i0.z)).x, g.x, g.y, f.z);
  float n001 = gradientnoiseGrad(pcg3d(uvec3(i0.x, i0.y, i1.z)).x, f.x, f.y, g.z);
  float n101 = gradientnoiseGrad(pcg3d(uvec3(i1.x, i0.y, i1.z)).x, g.x, f.y, g.z);
  float n011 = gradientnoiseGrad(pcg3d(uvec3(i0.x, i1.y, i1.z)).x, f.x, g.y, g.z);
  float n111 = gradientnoiseGrad(pcg3d(uvec3(i1.x, i1.y, i1.z)).x, g.x, g.y, g.z);
  vec3 s = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float x00 = n000 + s.x * (n100 - n000);
  float x10 = n010 + s.x * (n110 - n010);
  float x01 = n001 + s.x * (n101 - n001);
  float x11 = n011 + s.x * (n111 - n011);
  float y0 = x00 + s.y * (x10 - x00);
  float y1 = x01 + s.y * (x11 - x01);
  return kNoiseScale * (y0 + s.z * (y1 - y0));
}

#endif
