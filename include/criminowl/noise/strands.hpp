// strands (C++ twin): thin lines for cracks and veins, 1 - slicednoise.
// GLSL and doc block: glsl/criminowl/noise/strands.glsl
// use: T strands(glm::vec<3, T> p, T yScale, T octaves, T cap, T fuzz)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/noise/slicednoise.hpp"

namespace criminowl {

template <class T>
T strands(glm::vec<3, T> p, T yScale, T octaves, T cap, T fuzz) {
  return T(1) - slicednoise(p * glm::vec<3, T>(T(1), yScale, T(1)), octaves, cap, fuzz);
}

}  // namespace criminowl
