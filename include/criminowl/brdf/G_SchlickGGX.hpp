// G_SchlickGGX (C++ twin): the Schlick-GGX masking G1 and Karis's k remappings.
// GLSL and doc block: glsl/criminowl/brdf/G_SchlickGGX.glsl
// use: T G_SchlickGGX(T NoX, T k); T k_SchlickGGXDirect(T roughness);
//      T k_SchlickGGXIBL(T roughness)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
T G_SchlickGGX(T NoX, T k) {
  NoX = glm::clamp(NoX, T(0), T(1));
  k = glm::clamp(k, T(0), T(1));
  return glm::min(NoX / glm::max(NoX * (T(1) - k) + k, fltMin<T>()), T(1));
}

template <class T>
T k_SchlickGGXDirect(T roughness) {
  const T r = glm::clamp(roughness, T(0), T(1));
  const T s = r + T(1);
  return s * s * T(0.125);
}

template <class T>
T k_SchlickGGXIBL(T roughness) {
  const T r = glm::clamp(roughness, T(0), T(1));
  return r * r * T(0.5);
}

}  // namespace criminowl
