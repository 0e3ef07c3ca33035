// fbm (C++ twin): fractional Brownian motion over gradientnoise.
// GLSL and doc block: glsl/criminowl/noise/fbm.glsl
// use: T fbm(glm::vec<3, T> p, T octaves, T lacunarity, T gain)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/noise/gradientnoise.hpp"

namespace criminowl {

constexpr int kNoiseMaxOctaves = 12;
constexpr float kNoiseMaxLacunarity = 16.0f;
// Octave i is moved by i times this (dyadic, so exact in float and the same in both mirrors).
constexpr float kNoiseOctaveOffsetX = 19.125f;
constexpr float kNoiseOctaveOffsetY = 47.3125f;
constexpr float kNoiseOctaveOffsetZ = 83.6875f;

template <class T>
glm::vec<3, T> noiseOctaveOffset() {
  return glm::vec<3, T>(T(kNoiseOctaveOffsetX), T(kNoiseOctaveOffsetY), T(kNoiseOctaveOffsetZ));
}

template <class T>
T fbm(glm::vec<3, T> p, T octaves, T lacunarity, T gain) {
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
    sum += w * gradientnoise(p * frequency + T(i) * noiseOctaveOffset<T>());
    weights += w;
    amplitude *= g;
    frequency = glm::min(frequency * l, fltMax<T>());
  }
  return sum / glm::max(weights, T(1));
}

}  // namespace criminowl
