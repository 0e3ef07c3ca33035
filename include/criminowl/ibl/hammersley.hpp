// hammersley (C++ twin): the Hammersley point set.
// GLSL and doc block: glsl/criminowl/ibl/hammersley.glsl
// use: T radicalInverse<T>(int i); glm::vec<2, T> hammersley<T>(int i, int n);
//      C++ only: uint32_t bitfieldReverse32(uint32_t v) (GLSL's built-in bitfieldReverse)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

#include <cstdint>

namespace criminowl {

// The largest float below 1, 1 - 2^-24, and the largest half below 1, 1 - 2^-11.
constexpr float kHammersleyBelowOne = 0.99999994f;
constexpr float kHammersleyBelowOneHalf = 0.99951171875f;

// GLSL's bitfieldReverse on 32 bits: swap halves, then bytes, nibbles, pairs and bits.
inline uint32_t bitfieldReverse32(uint32_t v) {
  v = (v << 16) | (v >> 16);
  v = ((v & 0x00ff00ffu) << 8) | ((v & 0xff00ff00u) >> 8);
  v = ((v & 0x0f0f0f0fu) << 4) | ((v & 0xf0f0f0f0u) >> 4);
  v = ((v & 0x33333333u) << 2) | ((v & 0xccccccccu) >> 2);
  v = ((v & 0x55555555u) << 1) | ((v & 0xaaaaaaaau) >> 1);
  return v;
}

// T cannot be deduced from the int argument: radicalInverse<float>(i) is GLSL's result.
template <class T = float>
T radicalInverse(int i) {
  const uint32_t bits = bitfieldReverse32(uint32_t(i));
  if constexpr (kIsHalf<T>) {
    return T(bits >> 21u) * T(0.00048828125f);  // the GLSL's CRIMINOWL_HALF branch
  } else {
    return glm::min(T(bits) * T(2.3283064365386963e-10f), T(kHammersleyBelowOne));
  }
}

template <class T = float>
glm::vec<2, T> hammersley(int i, int n) {
  const int count = glm::max(n, 1);
  T x;
  if constexpr (kIsHalf<T>) {  // the GLSL's CRIMINOWL_HALF branch: count shifted to 11 bits
    int shift = 0;
    while ((count >> shift) > 2047) ++shift;  // max(findMSB(count) - 10, 0)
    x = glm::clamp(T(i >> shift) / T(count >> shift), T(0), T(kHammersleyBelowOneHalf));
  } else {
    x = glm::clamp(T(i) / T(count), T(0), T(kHammersleyBelowOne));
  }
  return glm::vec<2, T>(x, radicalInverse<T>(i));
}

}  // namespace criminowl
