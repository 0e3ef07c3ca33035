// pcg3d (C++ twin): the 3D -> 3D integer hash of the noise.
// GLSL and doc block: glsl/criminowl/noise/pcg3d.glsl
// use: glm::uvec3 pcg3d(glm::uvec3 v);
//      C++ only, the same hash in two steps: uint32_t pcg3dLcg(uint32_t v);
//        uint32_t pcg3dX(uint32_t x, uint32_t y, uint32_t z)
//
// pcg3d is integer, not a template on T; C++ unsigned arithmetic is modular by definition, like
// GLSL's, so the hash is the same bits.
#pragma once

#include <cstdint>
#include "criminowl/scalar.hpp"

// For the noise's hot-path helpers: its loops vectorise only with their whole body inlined, which
// GCC's heuristics do not always do for calls nested this deep.
#if defined(__GNUC__) || defined(__clang__)
#define CRIMINOWL_FORCE_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define CRIMINOWL_FORCE_INLINE __forceinline
#else
#define CRIMINOWL_FORCE_INLINE inline
#endif

namespace criminowl {

inline glm::uvec3 pcg3d(glm::uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

// pcg3d in two steps on plain words (C++ only), for callers that hash many points sharing
// coordinates and need only .x: the linear congruential step of one word, then pcg3d(v).x from the
// three stepped words. pcg3dX(pcg3dLcg(a), pcg3dLcg(b), pcg3dLcg(c)) == pcg3d(uvec3(a, b, c)).x.
CRIMINOWL_FORCE_INLINE uint32_t pcg3dLcg(uint32_t v) { return v * 1664525u + 1013904223u; }

CRIMINOWL_FORCE_INLINE uint32_t pcg3dX(uint32_t x, uint32_t y, uint32_t z) {
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  return x + y * z;
}

}  // namespace criminowl
