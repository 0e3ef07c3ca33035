// gradientnoise (C++ twin): 3D gradient noise (Perlin) on the pcg3d hash.
// GLSL and doc block: glsl/criminowl/noise/gradientnoise.glsl
// use: T gradientnoise(glm::vec<3, T> p);
//      void gradientnoise_batch(const T* x, const T* y, const T* z, T* out, size_t count)
//        (C++ only: the CPU bake path, out[i] = gradientnoise(p_i) bit for bit; out may be
//        x, y or z)
//      C++ only, the batch's instruction sets: NoiseIsa noise_isa(); const char* noise_isa_name(NoiseIsa);
//        void gradientnoise_batch(NoiseIsa isa, x, y, z, out, count) (one path, for tests and benchmarks)
//
// C++ only: the same bits in less time. pcg3d's LCG step is taken once per cell coordinate and
// only the .x word is mixed (pcg3dLcg, pcg3dX). The scalar path reads +-u and +-v from
// (f, f - 1, -f, -(f - 1)) at indices that a 64-bit constant per corner packs for each g (negation
// is the multiply by -1, exactly); it hashes the 8 corners as one 8-lane loop where the target has
// 32-bit vector multiplies and a rounding floor (SSE4.1 on), and otherwise as 8 scalar chains with
// a floor through int32 (ScalarPlan). The batch path picks with bitwise selects and replaces floor
// by an exact rounding through 2^23 (2^52 in double), so that GCC vectorises it; the clamp keeps
// GLM's comparisons. On x86-64 (GCC, Clang) the batch is compiled three times, for the baseline,
// AVX2 and AVX-512 (F, BW, DQ, VL), and the first call picks the widest the CPU and OS support
// (runtime dispatch: a user's plain Release build runs at AVX-512 speed). No clone enables FMA
// (AVX2's has none; AVX-512's under the INTERFACE -ffp-contract=off of criminowl::mirror, as every
// mirror is), so each clone computes the same operations. All paths equal the straight
// transcription of the GLSL bit for bit, for every input but NaN (tests/noise/
// gradientnoise_batch_test.cpp checks every path against the scalar one). The cell converts to
// uint through int32, the same word, because that vectorises (so p must not be NaN).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include "criminowl/scalar.hpp"
#include <type_traits>

#include "criminowl/math/constants.hpp"
#include "criminowl/noise/pcg3d.hpp"

namespace criminowl {

// The lattice repeats every 65536 cells on each axis: cells are hashed modulo 2^16.
constexpr float kNoisePeriod = 65536.0f;
constexpr float kNoiseInversePeriod = 0.0000152587890625f;  // 2^-16, exact
constexpr uint32_t kNoiseCellMask = 65535u;
// 2^100: clamps p (and inf) far beyond 2^24, where every float is a lattice point anyway.
constexpr float kNoiseMaxCoord = 1267650600228229401496703205376.0f;
// Half (the GLSL's CRIMINOWL_HALF branch): 2^15, and the cell converts through int (see the GLSL).
constexpr float kNoiseMaxCoordHalf = 32768.0f;
// 0.964 < 1 / 1.036354, the largest trilinear sum the 12 gradients can produce: |n| < 0.99905.
constexpr float kNoiseScale = 0.964f;

namespace detail {

// a ? x : y on the bits (C++ only), for the batch path: the vectoriser takes it whatever the
// optimiser knows about an arm. With plain ternaries GCC threads a constant arm (the clamp's
// bound) into a branch of its own, then cannot if-convert the loop, which is left scalar with a
// branch per random gradient.
template <class T>
CRIMINOWL_FORCE_INLINE T gradientnoiseSelect(bool a, T x, T y) {
  using U = std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>;
  U ux, uy;
  std::memcpy(&ux, &x, sizeof x);
  std::memcpy(&uy, &y, sizeof y);
  const U mask = a ? ~U(0) : U(0);
  const U r = (ux & mask) | (uy & ~mask);
  T out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

}  // namespace detail

// Perlin 2002's grad(): d dotted with the cube-edge gradient picked by the hash's top 4 bits, with
// selects and a multiply by +-1 (exact) in place of branches: the same values as Perlin's ternaries
// and as the GLSL mirror's index into d. (g | 2) == 14 is g == 12 || g == 14 for g < 16.
template <class T>
CRIMINOWL_FORCE_INLINE T gradientnoiseGrad(uint32_t h, T dx, T dy, T dz) {
  using detail::gradientnoiseSelect;
  uint32_t g = h >> 28u;
  T u = gradientnoiseSelect(g < 8u, dx, dy);
  T v = gradientnoiseSelect(g < 4u, dy, gradientnoiseSelect((g | 2u) == 14u, dx, dz));
  T su = gradientnoiseSelect((g & 1u) != 0u, T(-1), T(1));
  T sv = gradientnoiseSelect((g & 2u) != 0u, T(-1), T(1));
  return su * u + sv * v;
}

namespace detail {

// floor for |x| <= 2^100 without a rounding instruction, so that the batch loop vectorises (GCC 12
// vectorises std::floor only under -fno-trapping-math, and not at all below SSE4.1): the same
// value as std::floor, -0 included. For |x| < 2^23 (float; 2^52 in double) b = 2^23, and |x| + b
// has a spacing of 1, so (|x| + b) - b is |x| rounded to an integer, both steps exact; with x's
// sign it is within 1/2 of x, and one too high where it lies above x. From 2^23 on x is an
// integer, and b = |x| gives (|x| + |x|) - |x| = |x| (exact: 2 |x| <= 2^101). copysign keeps
// floor(-0) = -0; t - 0 = t.
template <class T>
CRIMINOWL_FORCE_INLINE T gradientnoiseFloor(T x) {
  constexpr T kIntegral = sizeof(T) == 4 ? T(8388608.0) : T(4503599627370496.0);  // 2^23, 2^52
  const T a = std::fabs(x);
  const T b = gradientnoiseSelect(a < kIntegral, kIntegral, a);
  const T t = std::copysign((a + b) - b, x);
  return t - gradientnoiseSelect(t > x, T(1), T(0));
}

// The floor, max and min of the two paths. Scalar: the standard library's, one instruction each
// from SSE4.1 on (std::max(x, y) is x < y ? y : x and std::min(x, y) is y < x ? y : x, GLM's
// comparisons), and with IntFloor the int32 floor where it applies. Batch: the select and the
// floor above.
// On bound::Interval, its own floor, max and min (a hull, where std::max would decide).
template <bool IntFloor>
struct GradientnoiseScalarOps {
  static constexpr bool kIntFloor = IntFloor;
  template <class T>
  static CRIMINOWL_FORCE_INLINE T floor(T x) {
    if constexpr (kIsBound<T>)
      return bound::floor(x);
    else
      return std::floor(x);
  }
  template <class T>
  static CRIMINOWL_FORCE_INLINE T max(T x, T y) {
    if constexpr (kIsBound<T>)
      return bound::max(x, y);
    else
      return std::max(x, y);
  }
  template <class T>
  static CRIMINOWL_FORCE_INLINE T min(T x, T y) {
    if constexpr (kIsBound<T>)
      return bound::min(x, y);
    else
      return std::min(x, y);
  }
};
struct GradientnoiseLaneOps {
  static constexpr bool kIntFloor = false;
  template <class T>
  static CRIMINOWL_FORCE_INLINE T floor(T x) {
    return gradientnoiseFloor(x);
  }
  template <class T>
  static CRIMINOWL_FORCE_INLINE T max(T x, T y) {
    return gradientnoiseSelect(x < y, y, x);
  }
  template <class T>
  static CRIMINOWL_FORCE_INLINE T min(T x, T y) {
    return gradientnoiseSelect(y < x, y, x);
  }
};

// One axis of the lattice: the offsets f and f - 1 to the cell's two faces, the fade, and pcg3d's
// first (per-word) step of the two wrapped cell coordinates, which the four corners on each face
// share.
template <class T>
struct GradientnoiseAxis {
  T f, g, s;
  uint32_t h0, h1;
};

// The lattice hash as two steps, a per-axis step of each wrapped cell coordinate (which the four
// corners on a face share) and the corner's word from the three, of which gradientnoise uses the
// top 4 bits. The library's is pcg3d's (the GLSL's); the paths are templates on it so that the
// benchmark can measure another hash through the same code (bench/cpu_kernels.hpp).
struct Pcg3dCellHash {
  template <int Axis>
  static CRIMINOWL_FORCE_INLINE uint32_t axis(uint32_t i) {
    return pcg3dLcg(i);
  }
  static CRIMINOWL_FORCE_INLINE uint32_t corner(uint32_t x, uint32_t y, uint32_t z) { return pcg3dX(x, y, z); }
};

// floor(q) for |q| < 2^31 through int32 (C++ only, the scalar path below SSE4.1, where std::floor
// is a call into libm): truncation, then one less where that rounded up (q < 0 with a fraction).
// Returns the integer; as a T with q's sign (copysign) it is std::floor(q), -0 included.
template <class T>
CRIMINOWL_FORCE_INLINE int32_t gradientnoiseFloorInt(T q) {
  int32_t t = int32_t(q);
  return t - (T(t) > q ? 1 : 0);
}

// The cell through the int32 floor, where Ops has it and |q| < 2^31 - 128 (the largest float
// below 2^31, and far inside double's exact int32 range): c = floor(q) as an int32, whose low 16
// bits are the wrap modulo 2^16 (two's complement), the word the exact wrap gives; f = q - c as
// there (c is exact in T). False where the general path must run.
template <class Ops, class T>
CRIMINOWL_FORCE_INLINE bool gradientnoiseIntCell(T q, T& f, uint32_t& i0) {
  if constexpr (Ops::kIntFloor) {
    if (std::fabs(q) < T(2147483520.0)) {
      const int32_t c = gradientnoiseFloorInt(q);
      f = q - std::copysign(T(c), q);  // floor(-0) = -0 makes f = +0, as the general path does
      i0 = uint32_t(c) & kNoiseCellMask;
      return true;
    }
  }
  (void)q, (void)f, (void)i0;
  return false;
}

// glm::clamp(p, lo, hi) is min(max(p, lo), hi).
template <class Ops, class Hash, int Axis, class T>
CRIMINOWL_FORCE_INLINE GradientnoiseAxis<T> gradientnoiseAxis(T p) {
  const T maxCoord = T(kIsHalf<T> ? kNoiseMaxCoordHalf : kNoiseMaxCoord);
  T q = Ops::min(Ops::max(p, -maxCoord), maxCoord);
  GradientnoiseAxis<T> a;
  uint32_t i0;
  if (!gradientnoiseIntCell<Ops>(q, a.f, i0)) {
    T c = Ops::floor(q);
    a.f = q - c;
    if constexpr (kIsHalf<T>) {
      i0 = uint32_t(int32_t(c)) & kNoiseCellMask;  // |c| <= 2^15
    } else {
      T cw = c - T(kNoisePeriod) * Ops::floor(c * T(kNoiseInversePeriod));
      // cw is an integer in [0, 65536): through int32_t it converts to the same word, and vectorises.
      i0 = uint32_t(int32_t(cw));
    }
  }
  uint32_t i1 = (i0 + 1u) & kNoiseCellMask;
  a.g = a.f - T(1);
  a.s = a.f * a.f * a.f * (a.f * (a.f * T(6) - T(15)) + T(10));
  a.h0 = Hash::template axis<Axis>(i0);
  a.h1 = Hash::template axis<Axis>(i1);
  return a;
}

// The trilinear blend of the 8 corner values, in the GLSL mirror's order.
template <class T>
CRIMINOWL_FORCE_INLINE T gradientnoiseBlend(const GradientnoiseAxis<T>& x, const GradientnoiseAxis<T>& y,
                                            const GradientnoiseAxis<T>& z, T n000, T n100, T n010, T n110, T n001,
                                            T n101, T n011, T n111) {
  T x00 = n000 + x.s * (n100 - n000);
  T x10 = n010 + x.s * (n110 - n010);
  T x01 = n001 + x.s * (n101 - n001);
  T x11 = n011 + x.s * (n111 - n011);
  T y0 = x00 + y.s * (x10 - x00);
  T y1 = x01 + y.s * (x11 - x01);
  return T(kNoiseScale) * (y0 + z.s * (y1 - y0));
}

// The scalar path's grad() as two loads and an add. Corner k takes f - 1 on the axes whose bit is
// set in k (x: 1, y: 2, z: 4), f on the others; with D = (f, f - 1, -f, -(f - 1)) (x, y, z each),
// su d[iu] is D[a] and sv d[iv] is D[b] (a multiply by +-1 is exact negation), where a and b
// depend on k and g only: 4 bits each, the 16 of corner k in one 64-bit constant. No branch and
// no per-corner copy of d.
constexpr uint32_t gradientnoiseAxisU(uint32_t g) { return g < 8u ? 0u : 1u; }
constexpr uint32_t gradientnoiseAxisV(uint32_t g) { return g < 4u ? 1u : (g == 12u || g == 14u ? 0u : 2u); }

constexpr uint64_t gradientnoisePick(uint32_t corner, bool second) {
  uint64_t packed = 0;
  for (uint32_t g = 0; g < 16u; ++g) {
    const uint32_t axis = second ? gradientnoiseAxisV(g) : gradientnoiseAxisU(g);
    const uint32_t negate = second ? (g >> 1u) & 1u : g & 1u;
    packed |= uint64_t(axis + 3u * ((corner >> axis) & 1u) + 6u * negate) << (4u * g);
  }
  return packed;
}

template <class T>
CRIMINOWL_FORCE_INLINE T gradientnoiseCorner(const T (&d)[12], uint32_t shift, uint64_t pickU, uint64_t pickV) {
  return d[(pickU >> shift) & 15u] + d[(pickV >> shift) & 15u];
}

// How the scalar path hashes its 8 corners. Vector: two loops over plain words that GCC
// vectorises into one 8-lane pcg3d where the target has 32-bit vector multiplies (SSE4.1 on);
// unrolled first (as -O3 does to loops this short), they stay 8 scalar chains and the path runs at
// 30 instead of 50 Msamples/s. Chains: the 8 hashes written out, and the floor through int32: below
// SSE4.1 the vector loop is emulated with 64-bit multiplies and std::floor is a libm call, and
// this runs 1.7 times faster there (37 against 21 Msamples/s at -O3). Both give the same bits.
enum class ScalarPlan { Vector, Chains };
#if defined(__SSE4_1__) || defined(__ARM_NEON) || defined(__aarch64__)
constexpr ScalarPlan kScalarPlan = ScalarPlan::Vector;
#else
constexpr ScalarPlan kScalarPlan = ScalarPlan::Chains;
#endif

#if defined(__GNUC__)
#define CRIMINOWL_NOISE_KEEP_LOOP _Pragma("GCC unroll 1")
#else
#define CRIMINOWL_NOISE_KEEP_LOOP
#endif

template <class T, ScalarPlan Plan = kScalarPlan, class Hash = Pcg3dCellHash>
CRIMINOWL_FORCE_INLINE T gradientnoiseScalar(T px, T py, T pz) {
  // The int32 floor needs a conversion from T: float and double (half keeps std::floor).
  using Ops = GradientnoiseScalarOps<Plan == ScalarPlan::Chains && std::is_floating_point_v<T>>;
  const GradientnoiseAxis<T> x = gradientnoiseAxis<Ops, Hash, 0>(px), y = gradientnoiseAxis<Ops, Hash, 1>(py),
                             z = gradientnoiseAxis<Ops, Hash, 2>(pz);
  uint32_t shift[8];
  if constexpr (Plan == ScalarPlan::Vector) {
    uint32_t hx[8], hy[8], hz[8];
    CRIMINOWL_NOISE_KEEP_LOOP
    for (uint32_t k = 0; k < 8u; ++k) {
      hx[k] = (k & 1u) != 0u ? x.h1 : x.h0;
      hy[k] = (k & 2u) != 0u ? y.h1 : y.h0;
      hz[k] = (k & 4u) != 0u ? z.h1 : z.h0;
    }
    CRIMINOWL_NOISE_KEEP_LOOP
    for (uint32_t k = 0; k < 8u; ++k) shift[k] = (Hash::corner(hx[k], hy[k], hz[k]) >> 28u) * 4u;
  } else {
    shift[0] = (Hash::corner(x.h0, y.h0, z.h0) >> 28u) * 4u;
    shift[1] = (Hash::corner(x.h1, y.h0, z.h0) >> 28u) * 4u;
    shift[2] = (Hash::corner(x.h0, y.h1, z.h0) >> 28u) * 4u;
    shift[3] = (Hash::corner(x.h1, y.h1, z.h0) >> 28u) * 4u;
    shift[4] = (Hash::corner(x.h0, y.h0, z.h1) >> 28u) * 4u;
    shift[5] = (Hash::corner(x.h1, y.h0, z.h1) >> 28u) * 4u;
    shift[6] = (Hash::corner(x.h0, y.h1, z.h1) >> 28u) * 4u;
    shift[7] = (Hash::corner(x.h1, y.h1, z.h1) >> 28u) * 4u;
  }
  const T d[12] = {x.f, y.f, z.f, x.g, y.g, z.g, -x.f, -y.f, -z.f, -x.g, -y.g, -z.g};
  constexpr uint64_t kPickU[8] = {gradientnoisePick(0, false), gradientnoisePick(1, false), gradientnoisePick(2, false),
                                  gradientnoisePick(3, false), gradientnoisePick(4, false), gradientnoisePick(5, false),
                                  gradientnoisePick(6, false), gradientnoisePick(7, false)};
  constexpr uint64_t kPickV[8] = {gradientnoisePick(0, true), gradientnoisePick(1, true), gradientnoisePick(2, true),
                                  gradientnoisePick(3, true), gradientnoisePick(4, true), gradientnoisePick(5, true),
                                  gradientnoisePick(6, true), gradientnoisePick(7, true)};
  T n000 = gradientnoiseCorner(d, shift[0], kPickU[0], kPickV[0]);
  T n100 = gradientnoiseCorner(d, shift[1], kPickU[1], kPickV[1]);
  T n010 = gradientnoiseCorner(d, shift[2], kPickU[2], kPickV[2]);
  T n110 = gradientnoiseCorner(d, shift[3], kPickU[3], kPickV[3]);
  T n001 = gradientnoiseCorner(d, shift[4], kPickU[4], kPickV[4]);
  T n101 = gradientnoiseCorner(d, shift[5], kPickU[5], kPickV[5]);
  T n011 = gradientnoiseCorner(d, shift[6], kPickU[6], kPickV[6]);
  T n111 = gradientnoiseCorner(d, shift[7], kPickU[7], kPickV[7]);
  return gradientnoiseBlend(x, y, z, n000, n100, n010, n110, n001, n101, n011, n111);
}

// The batch path's point: grad() with selects, and the floor, max and min above, all of which the
// vectoriser turns into lane-wise instructions.
template <class T, class Hash = Pcg3dCellHash>
CRIMINOWL_FORCE_INLINE T gradientnoiseLane(T px, T py, T pz) {
  using Ops = GradientnoiseLaneOps;
  const GradientnoiseAxis<T> x = gradientnoiseAxis<Ops, Hash, 0>(px), y = gradientnoiseAxis<Ops, Hash, 1>(py),
                             z = gradientnoiseAxis<Ops, Hash, 2>(pz);
  T n000 = gradientnoiseGrad(Hash::corner(x.h0, y.h0, z.h0), x.f, y.f, z.f);
  T n100 = gradientnoiseGrad(Hash::corner(x.h1, y.h0, z.h0), x.g, y.f, z.f);
  T n010 = gradientnoiseGrad(Hash::corner(x.h0, y.h1, z.h0), x.f, y.g, z.f);
  T n110 = gradientnoiseGrad(Hash::corner(x.h1, y.h1, z.h0), x.g, y.g, z.f);
  T n001 = gradientnoiseGrad(Hash::corner(x.h0, y.h0, z.h1), x.f, y.f, z.g);
  T n101 = gradientnoiseGrad(Hash::corner(x.h1, y.h0, z.h1), x.g, y.f, z.g);
  T n011 = gradientnoiseGrad(Hash::corner(x.h0, y.h1, z.h1), x.f, y.g, z.g);
  T n111 = gradientnoiseGrad(Hash::corner(x.h1, y.h1, z.h1), x.g, y.g, z.g);
  return gradientnoiseBlend(x, y, z, n000, n100, n010, n110, n001, n101, n011, n111);
}

// Points per block of the batch: a multiple of every SIMD width (16 floats fill an AVX-512
// register). A block is copied into locals first, so the loop over it has a fixed trip count and
// no aliasing to check, and out may be x, y or z.
constexpr size_t kGradientnoiseBlock = 16;

template <class T, class Hash>
CRIMINOWL_FORCE_INLINE void gradientnoiseBlock(const T* x, const T* y, const T* z, T* out) {
  T bx[kGradientnoiseBlock], by[kGradientnoiseBlock], bz[kGradientnoiseBlock], bn[kGradientnoiseBlock];
  for (size_t k = 0; k < kGradientnoiseBlock; ++k) {
    bx[k] = x[k];
    by[k] = y[k];
    bz[k] = z[k];
  }
  for (size_t k = 0; k < kGradientnoiseBlock; ++k) bn[k] = gradientnoiseLane<T, Hash>(bx[k], by[k], bz[k]);
  for (size_t k = 0; k < kGradientnoiseBlock; ++k) out[k] = bn[k];
}

// The batch loop, inlined whole into each instruction-set clone below. The last count % 16 points
// go through a zero-padded block (one call site, so the block is inlined, and vectorised, once).
template <class T, class Hash>
CRIMINOWL_FORCE_INLINE void gradientnoiseBatchBody(const T* x, const T* y, const T* z, T* out, size_t count) {
  // The select and the floor of the batch path know the two IEEE formats only.
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "gradientnoise_batch: float or double");
  constexpr size_t kBlock = kGradientnoiseBlock;
  T tx[kBlock] = {}, ty[kBlock] = {}, tz[kBlock] = {}, tn[kBlock];
  for (size_t i = 0; i < count; i += kBlock) {
    const size_t n = count - i < kBlock ? count - i : kBlock;
    const T *bx = x + i, *by = y + i, *bz = z + i;
    T* bn = out + i;
    if (n < kBlock) {
      for (size_t k = 0; k < n; ++k) tx[k] = x[i + k], ty[k] = y[i + k], tz[k] = z[i + k];
      bx = tx, by = ty, bz = tz, bn = tn;
    }
    gradientnoiseBlock<T, Hash>(bx, by, bz, bn);
    if (n < kBlock)
      for (size_t k = 0; k < n; ++k) out[i + k] = tn[k];
  }
}

}  // namespace detail

// The batch's instruction sets, narrowest first. Baseline is what the translation unit is compiled
// for (x86-64's SSE2 without -march); where there is no dispatch (not x86-64, not GCC or Clang,
// or CRIMINOWL_NO_NOISE_DISPATCH defined) it is the only one.
enum class NoiseIsa { Baseline = 0, Avx2 = 1, Avx512 = 2 };

inline const char* noise_isa_name(NoiseIsa isa) {
  switch (isa) {
    case NoiseIsa::Avx2: return "avx2";
    case NoiseIsa::Avx512: return "avx512";
    case NoiseIsa::Baseline: break;
  }
  return "baseline";
}

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(CRIMINOWL_NO_NOISE_DISPATCH)
#define CRIMINOWL_NOISE_DISPATCH 1
#endif

namespace detail {

template <class T, class Hash>
void gradientnoiseBatchBaseline(const T* x, const T* y, const T* z, T* out, size_t count) {
  gradientnoiseBatchBody<T, Hash>(x, y, z, out, count);
}

#if defined(CRIMINOWL_NOISE_DISPATCH)
// The clones: the same body, compiled for the wider registers (GCC and Clang inline the body's
// default-target helpers into a function whose target includes theirs). AVX2 without FMA; AVX-512
// with the four subsets that cover 32-bit multiplies, masks and 256-bit forms (Skylake-X on).
template <class T, class Hash>
__attribute__((target("avx2"))) void gradientnoiseBatchAvx2(const T* x, const T* y, const T* z, T* out, size_t count) {
  gradientnoiseBatchBody<T, Hash>(x, y, z, out, count);
}
template <class T, class Hash>
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"))) void gradientnoiseBatchAvx512(const T* x, const T* y,
                                                                                            const T* z, T* out,
                                                                                            size_t count) {
  gradientnoiseBatchBody<T, Hash>(x, y, z, out, count);
}

// What this CPU and its OS support (__builtin_cpu_supports checks CPUID and, for AVX and
// AVX-512, that the OS saves the registers), asked once.
inline NoiseIsa noiseIsaDetect() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl"))
    return NoiseIsa::Avx512;
  if (__builtin_cpu_supports("avx2")) return NoiseIsa::Avx2;
  return NoiseIsa::Baseline;
}
#else
inline NoiseIsa noiseIsaDetect() { return NoiseIsa::Baseline; }
#endif

}  // namespace detail

// The widest instruction set of the batch that this CPU runs (detected on the first call).
inline NoiseIsa noise_isa() {
  static const NoiseIsa isa = detail::noiseIsaDetect();
  return isa;
}

namespace detail {

#if defined(CRIMINOWL_NOISE_DISPATCH)
// The scalar path at the baseline: through a pointer chosen once, to the Vector plan compiled for
// AVX2 where the CPU has it (its 8 hashes are one 256-bit pcg3d), else to the Chains plan. A call
// per point costs less than what the 8-lane hash saves (1.27 times faster on this project's
// machine: bench/results, cpu_noise_peers.csv). Compiled for AVX2 or wider, gradientnoise inlines the
// Vector plan instead.
template <class T>
__attribute__((target("avx2"))) T gradientnoiseScalarAvx2(T px, T py, T pz) {
  return gradientnoiseScalar<T, ScalarPlan::Vector>(px, py, pz);
}
template <class T>
T gradientnoiseScalarBaseline(T px, T py, T pz) {
  return gradientnoiseScalar<T, kScalarPlan>(px, py, pz);
}
template <class T>
T gradientnoiseScalarDispatch(T px, T py, T pz) {
  static T (*const path)(T, T, T) =
      noise_isa() >= NoiseIsa::Avx2 ? &gradientnoiseScalarAvx2<T> : &gradientnoiseScalarBaseline<T>;
  return path(px, py, pz);
}
#endif

template <class T, class Hash>
void gradientnoiseBatchIsa(NoiseIsa isa, const T* x, const T* y, const T* z, T* out, size_t count) {
#if defined(CRIMINOWL_NOISE_DISPATCH)
  if (isa == NoiseIsa::Avx512) return gradientnoiseBatchAvx512<T, Hash>(x, y, z, out, count);
  if (isa == NoiseIsa::Avx2) return gradientnoiseBatchAvx2<T, Hash>(x, y, z, out, count);
#endif
  (void)isa;
  gradientnoiseBatchBaseline<T, Hash>(x, y, z, out, count);
}

}  // namespace detail

// Inlined where the target has AVX2 (or is not x86-64), else dispatched (detail above); half is
// always inlined.
template <class T>
T gradientnoise(glm::vec<3, T> p) {
#if defined(CRIMINOWL_NOISE_DISPATCH) && !defined(__AVX2__)
  if constexpr (std::is_floating_point_v<T>) return detail::gradientnoiseScalarDispatch(p.x, p.y, p.z);
#endif
  return detail::gradientnoiseScalar(p.x, p.y, p.z);
}

// The CPU bake path: out[i] = gradientnoise(vec3(x[i], y[i], z[i])) for i < count, bit for bit,
// on the widest instruction set this CPU has (noise_isa()). out may be x, y or z; no other overlap.
template <class T>
void gradientnoise_batch(const T* x, const T* y, const T* z, T* out, size_t count) {
  detail::gradientnoiseBatchIsa<T, detail::Pcg3dCellHash>(noise_isa(), x, y, z, out, count);
}

// The same on one instruction set: isa, or the widest below it that this CPU has (so any isa is
// safe to ask for). For tests and benchmarks; the results are the same bits on every path.
template <class T>
void gradientnoise_batch(NoiseIsa isa, const T* x, const T* y, const T* z, T* out, size_t count) {
  const NoiseIsa usable = int(isa) <= int(noise_isa()) ? isa : noise_isa();
  detail::gradientnoiseBatchIsa<T, detail::Pcg3dCellHash>(usable, x, y, z, out, count);
}

}  // namespace criminowl
