// turbulenced (C++ twin): turbulence with its analytic gradient, vec4(turbulence, grad).
// GLSL and doc block: glsl/criminowl/noise/turbulenced.glsl
// use: glm::vec<4, T> turbulenced(glm::vec<3, T> p, T octaves, T lacunarity, T gain)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/noise/fbmd.hpp"

namespace criminowl {

template <class T>
glm::vec<4, T> turbulenced(glm::vec<3, T> p, T octaves, T lacunarity, T gain) {
  return noiseOctavesd(p, octaves, lacunarity, gain, true);
}

}  // namespace criminowl
