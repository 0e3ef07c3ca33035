// F_Schlick (C++ twin): Schlick's Fresnel, Filament's F_Schlick(f0, VoH) arguments.
// GLSL and doc block: glsl/criminowl/brdf/F_Schlick.glsl
// use: glm::vec<3, T> F_Schlick(glm::vec<3, T> F0, T VoH)
#pragma once

#include "criminowl/scalar.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> F_Schlick(glm::vec<3, T> F0, T VoH) {
  VoH = glm::clamp(VoH, T(0), T(1));
  F0 = glm::clamp(F0, glm::vec<3, T>(0), glm::vec<3, T>(1));
  const T x = T(1) - VoH;
  const T x2 = x * x;
  const T f = x2 * x2 * x;
  return F0 + (T(1) - F0) * f;
}

}  // namespace criminowl
