// fbmfiltered (C++ twin): fbm and turbulence limited to what a footprint can show.
// GLSL and doc block: glsl/criminowl/noise/fbmfiltered.glsl
// use: T fbmfiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint);
//      T turbulencefiltered(p, octaves, lacunarity, gain, footprint);
//      T noiseOctavesFiltered(p, octaves, lacunarity, gain, footprint, bool folded); T noiseFade(footprint, frequency);
//      T noiseFadeOut(footprint, frequency)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/noise/fbm.hpp"
#include "criminowl/noise/gradientnoise.hpp"

namespace criminowl {

// The footprint in cells of an octave: the octave whole up to 1/2, gone from 3/2.
constexpr float kNoiseFadeStart = 0.5f;
constexpr float kNoiseFadeEnd = 1.5f;
// E|gradientnoise|, the value a faded turbulence octave is replaced by.
constexpr float kTurbulenceMean = 0.2123f;

// How much of octave i the footprint fades out, 1 - v_i, and its weight v_i (see the GLSL).
template <class T>
T noiseFadeOut(T footprint, T frequency) {
  T fp = glm::abs(footprint);
  return fp > T(0) ? safesmoothstep(T(kNoiseFadeStart), T(kNoiseFadeEnd), glm::min(fp * frequency, fltMax<T>())) : T(0);
}

template <class T>
T noiseFade(T footprint, T frequency) {
  return glm::abs(footprint) > T(0) ? T(1) - noiseFadeOut(footprint, frequency) : T(1);
}

template <class T>
T noiseOctavesFiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint, bool folded) {
  T n = glm::clamp(octaves, T(0), T(kNoiseMaxOctaves));
  T l = glm::clamp(lacunarity, T(1), T(kNoiseMaxLacunarity));
  T g = glm::clamp(gain, T(0), T(1));
  T mean = folded ? T(kTurbulenceMean) : T(0);
  T sum = T(0);
  T weights = T(0);
  T amplitude = T(1);
  T frequency = T(1);
  for (int i = 0; i < kNoiseMaxOctaves; ++i) {
    if (T(i) >= n) break;
    T w = amplitude * glm::min(n - T(i), T(1));
    T v = noiseFade(footprint, frequency);
    if (v > T(0)) {
      T octave = gradientnoise(p * frequency + T(i) * noiseOctaveOffset<T>());
      sum += w * (v * (folded ? glm::abs(octave) : octave) + (T(1) - v) * mean);
    } else {
      sum += w * mean;
    }
    weights += w;
    amplitude *= g;
    frequency = glm::min(frequency * l, fltMax<T>());
  }
  return sum / glm::max(weights, T(1));
}

template <class T>
T fbmfiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint) {
  return noiseOctavesFiltered(p, octaves, lacunarity, gain, footprint, false);
}

template <class T>
T turbulencefiltered(glm::vec<3, T> p, T octaves, T lacunarity, T gain, T footprint) {
  return noiseOctavesFiltered(p, octaves, lacunarity, gain, footprint, true);
}

}  // namespace criminowl
