// turbulence (C++ twin): turbulence, the fractal sum of |gradientnoise|.
// GLSL and doc block: glsl/criminowl/noise/turbulence.glsl
// use: T turbulence(glm::vec<3, T> p, T octaves, T lacunarity, T gain)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/gradientnoise.hpp"

namespace criminowl {

template <class T>
T turbulence(glm::vec<3, T> p, T octaves, T lacunarity, T gain) {
  T n = glm::clamp(octaves, T(0), T(kNoiseMaxOctaves));
  T l = glm::clamp(lacunarity, T(1), T(kNoiseMaxLacunarity));
  T g = glm::clamp(gain, T(0), T(1));
  T sum = T(0);
  T weights = T(0);
  T amplitude = T(1);
  T frequency = T(1);
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (T(i) >= n) break;
    T w = amplitude * glm::min(n - T(i), T(1));
    sum += w * glm::abs(gradientnoise(p * frequency + T(i) * noiseOctaveOffset<T>()));
    weights += w;
    amplitude *= g;
    frequency = glm::min(frequency * l, fltMax<T>());
  }
  return sum / glm::max(weights, T(1));
}

}  // namespace criminowl
