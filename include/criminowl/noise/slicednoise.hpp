// slicednoise (C++ twin): fbm capped with a smoothstep.
// GLSL and doc block: glsl/criminowl/noise/slicednoise.glsl
// use: T slicednoise(glm::vec<3, T> p, T octaves, T cap, T fuzz)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/noise/fbm.hpp"

namespace criminowl {

template <class T>
T slicednoise(glm::vec<3, T> p, T octaves, T cap, T fuzz) {
  return safesmoothstep(glm::max(cap - glm::max(fuzz, T(0)), -fltMax<T>()), cap, fbm(p, octaves, T(2), T(0.5)));
}

}  // namespace criminowl
