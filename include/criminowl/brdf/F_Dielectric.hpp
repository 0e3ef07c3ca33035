// F_Dielectric (C++ twin): the exact unpolarised Fresnel reflectance of a dielectric.
// GLSL and doc block: glsl/criminowl/brdf/F_Dielectric.glsl
// use: T F_Dielectric(T VoH, T eta)
#pragma once

#include <cmath>
#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

// The range of relative indices of refraction F_Dielectric accepts (the GLSL doc block's guards).
constexpr float kDielectricMinEta = 0.0625f;
constexpr float kDielectricMaxEta = 16.0f;

template <class T>
T F_Dielectric(T VoH, T eta) {
  const T c = glm::clamp(VoH, T(0), T(1));
  eta = glm::clamp(eta, T(kDielectricMinEta), T(kDielectricMaxEta));
  const T e = (eta - T(1)) * (eta + T(1));
  const T g2 = e + c * c;
  if (!(g2 >= fltMin<T>())) return T(1);
  const T g = glm::sqrt(g2);
  const T s = g + c;
  const T m = e / s;
  const T a = m / s;
  const T b = (c * s - T(1)) / (c * m + T(1));
  return glm::min(T(0.5) * a * a * (T(1) + b * b), T(1));
}

}  // namespace criminowl
