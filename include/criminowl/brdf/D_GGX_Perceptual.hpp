// D_GGX_Perceptual (C++ twin): GGX's D of the perceptual roughness (not Filament's D_GGX).
// GLSL and doc block: glsl/criminowl/brdf/D_GGX_Perceptual.glsl
// use: T D_GGX_Perceptual(T NoH, T roughness)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

// The smallest alpha: perceptual roughness 0.045 (the GLSL doc block's guards). A float, so the
// double mirror takes the same branch for the same float input.
constexpr float kGGXMinAlpha = 0.002025f;

template <class T>
T D_GGX_Perceptual(T NoH, T roughness) {
  NoH = glm::clamp(NoH, T(0), T(1));
  const T r = glm::clamp(roughness, T(0), T(1));
  const T alpha = glm::max(r * r, T(kGGXMinAlpha));
  const T a2 = alpha * alpha;
  const T d = (T(1) - NoH) * (T(1) + NoH) + NoH * NoH * a2;
  return a2 / (T(kPi) * d * d);
}

}  // namespace criminowl
