// fbmd (C++ twin): fbm with its analytic gradient, vec4(fbm, grad fbm).
// GLSL and doc block: glsl/criminowl/noise/fbmd.glsl
// use: glm::vec<4, T> fbmd(glm::vec<3, T> p, T octaves, T lacunarity, T gain);
//      glm::vec<4, T> noiseOctavesd(p, octaves, lacunarity, gain, bool folded)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/gradientnoised.hpp"

namespace criminowl {

// The octave sum of fbmd and turbulenced, one loop (see the GLSL).
template <class T>
glm::vec<4, T> noiseOctavesd(glm::vec<3, T> p, T octaves, T lacunarity, T gain, bool folded) {
  using V = glm::vec<3, T>;
  T n = glm::clamp(octaves, T(0), T(kNoiseMaxOctaves));
  T l = glm::clamp(lacunarity, T(1), T(kNoiseMaxLacunarity));
  T g = glm::clamp(gain, T(0), T(1));
  T sum = T(0);
  V gradient(T(0));
  T weights = T(0);
  T amplitude = T(1);
  T frequency = T(1);
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (T(i) >= n) break;
    T w = amplitude * glm::min(n - T(i), T(1));
    glm::vec<4, T> octave = gradientnoised(p * frequency + T(i) * noiseOctaveOffset<T>());
    T side = !folded ? T(1) : (octave.x > T(0) ? T(1) : (octave.x < T(0) ? T(-1) : T(0)));
    sum += w * (folded ? glm::abs(octave.x) : octave.x);
    gradient += (w * frequency * side) * V(octave.y, octave.z, octave.w);
    weights += w;
    amplitude *= g;
    frequency = glm::min(frequency * l, fltMax<T>());
  }
  T norm = glm::max(weights, T(1));
  return glm::vec<4, T>(sum / norm, gradient / norm);
}

template <class T>
glm::vec<4, T> fbmd(glm::vec<3, T> p, T octaves, T lacunarity, T gain) {
  return noiseOctavesd(p, octaves, lacunarity, gain, false);
}

}  // namespace criminowl
