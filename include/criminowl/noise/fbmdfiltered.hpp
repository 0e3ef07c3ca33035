// fbmdfiltered (C++ twin): fbmd and turbulenced limited to what a footprint can show, and the
// gradient variance the fade removed.
// GLSL and doc block: glsl/criminowl/noise/fbmdfiltered.glsl
// use: glm::vec<4, T> fbmdfiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint);
//      glm::vec<4, T> turbulencedfiltered(p, octaves, lacunarity, gain, footprint);
//      glm::vec<4, T> noiseOctavesdFiltered(p, octaves, lacunarity, gain, footprint, bool folded);
//      T noiseFadedVariance(T octaves, T lacunarity, T gain, T footprint)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/fbmfiltered.hpp"
#include "criminowl/noise/gradientnoised.hpp"

namespace criminowl {

constexpr float kNoiseGradientSquareMean = 1.3834f;

// The octave loop of fbmdfiltered and turbulencedfiltered (see the GLSL).
template <class T>
glm::vec<4, T> noiseOctavesdFiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint, bool folded) {
  using V = glm::vec<3, T>;
  T n = glm::clamp(octaves, T(0), T(kNoiseMaxOctaves));
  T l = glm::clamp(lacunarity, T(1), T(kNoiseMaxLacunarity));
  T g = glm::clamp(gain, T(0), T(1));
  T mean = folded ? T(kTurbulenceMean) : T(0);
  T sum = T(0);
  V gradient(T(0));
  T weights = T(0);
  T amplitude = T(1);
  T frequency = T(1);
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (T(i) >= n) break;
    T w = amplitude * glm::min(n - T(i), T(1));
    T v = noiseFade(footprint, frequency);
    if (v > T(0)) {
      glm::vec<4, T> octave = gradientnoised(p * frequency + T(i) * noiseOctaveOffset<T>());
      T side = !folded ? T(1) : (octave.x > T(0) ? T(1) : (octave.x < T(0) ? T(-1) : T(0)));
      sum += w * (v * (folded ? glm::abs(octave.x) : octave.x) + (T(1) - v) * mean);
      gradient += (w * frequency * side * v) * V(octave.y, octave.z, octave.w);
    } else {
      sum += w * mean;
    }
    weights += w;
    amplitude *= g;
    frequency = glm::min(frequency * l, fltMax<T>());
  }
  T norm = glm::max(weights, T(1));
  return glm::vec<4, T>(sum / norm, gradient / norm);
}

template <class T>
glm::vec<4, T> fbmdfiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint) {
  return noiseOctavesdFiltered(p, octaves, lacunarity, gain, footprint, false);
}

template <class T>
glm::vec<4, T> turbulencedfiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint) {
  return noiseOctavesdFiltered(p, octaves, lacunarity, gain, footprint, true);
}

template <class T>
T noiseFadedVariance(T octaves, T lacunarity, T gain, T footprint) {
  T n = glm::clamp(octaves, T(0), T(kNoiseMaxOctaves));
  T l = glm::clamp(lacunarity, T(1), T(kNoiseMaxLacunarity));
  T g = glm::clamp(gain, T(0), T(1));
  T removed = T(0);
  T weights = T(0);
  T amplitude = T(1);
  T frequency = T(1);
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (T(i) >= n) break;
    T w = amplitude * glm::min(n - T(i), T(1));
    T r = glm::min(w * noiseFadeOut(footprint, frequency) * frequency, T(1.8e19));  // r^2 < kFltMax
    removed = glm::min(removed + r * r, fltMax<T>());
    weights += w;
    amplitude *= g;
    frequency = glm::min(frequency * l, fltMax<T>());
  }
  T norm = glm::max(weights, T(1));
  return T(kNoiseGradientSquareMean) * (removed / (norm * norm));
}

}  // namespace criminowl
