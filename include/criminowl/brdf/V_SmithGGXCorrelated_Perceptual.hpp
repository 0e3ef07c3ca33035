// V_SmithGGXCorrelated_Perceptual (C++ twin): GGX's correlated Smith V of the perceptual roughness.
// GLSL and doc block: glsl/criminowl/brdf/V_SmithGGXCorrelated_Perceptual.glsl
// use: T V_SmithGGXCorrelated_Perceptual(T NoV, T NoL, T roughness)
#pragma once

#include <cmath>
#include "criminowl/scalar.hpp"

#include "criminowl/brdf/D_GGX_Perceptual.hpp"

namespace criminowl {

// 2^-20: the smallest denominator of V (the GLSL doc block's guards). A float, as in the GLSL
// mirror.
constexpr float kVisibilityMinDenominator = 9.5367431640625e-7f;

template <class T>
T V_SmithGGXCorrelated_Perceptual(T NoV, T NoL, T roughness) {
  NoV = glm::clamp(NoV, T(0), T(1));
  NoL = glm::clamp(NoL, T(0), T(1));
  const T r = glm::clamp(roughness, T(0), T(1));
  const T alpha = glm::max(r * r, T(kGGXMinAlpha));
  const T a2 = alpha * alpha;
  const T lambdaV = NoL * glm::sqrt(NoV * NoV * (T(1) - a2) + a2);
  const T lambdaL = NoV * glm::sqrt(NoL * NoL * (T(1) - a2) + a2);
  return T(0.5) / glm::max(lambdaV + lambdaL, T(kVisibilityMinDenominator));
}

}  // namespace criminowl
