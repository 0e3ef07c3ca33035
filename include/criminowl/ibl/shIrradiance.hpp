// shIrradiance (C++ twin): irradiance from 9 spherical-harmonic coefficients, and the basis.
// GLSL and doc block: glsl/criminowl/ibl/shIrradiance.glsl
// use: T shBasis(int index, glm::vec<3, T> dir);
//      T shIrradiance(glm::vec<3, T> n, glm::vec<4, T> c0, glm::vec<4, T> c1, T c8)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

// Coefficients beyond this magnitude are clamped (see guards).
constexpr float kShMaxCoefficient = 1e30f;

template <class T>
T shBasis(int index, glm::vec<3, T> dir) {
  glm::vec<3, T> d = safenormalize(dir);
  if (d == glm::vec<3, T>(0)) d = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  const int i = glm::clamp(index, 0, 8);
  if (i == 0) return T(0.282095f);
  if (i == 1) return T(0.488603f) * d.y;
  if (i == 2) return T(0.488603f) * d.z;
  if (i == 3) return T(0.488603f) * d.x;
  if (i == 4) return T(1.092548f) * (d.x * d.y);
  if (i == 5) return T(1.092548f) * (d.y * d.z);
  if (i == 6) return T(0.315392f) * (T(3) * d.z * d.z - T(1));
  if (i == 7) return T(1.092548f) * (d.x * d.z);
  return T(0.546274f) * (d.x * d.x - d.y * d.y);
}

template <class T>
T shIrradiance(glm::vec<3, T> n, glm::vec<4, T> c0, glm::vec<4, T> c1, T c8) {
  glm::vec<3, T> d = safenormalize(n);
  if (d == glm::vec<3, T>(0)) d = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  const T m = T(kShMaxCoefficient);
  const glm::vec<4, T> a = glm::clamp(c0, -m, m);
  const glm::vec<4, T> b = glm::clamp(c1, -m, m);
  const T l22 = glm::clamp(c8, -m, m);
  const T e = T(0.429043f) * l22 * (d.x * d.x - d.y * d.y) + T(0.743125f) * b.z * (d.z * d.z) + T(0.886227f) * a.x -
              T(0.247708f) * b.z + T(2) * T(0.429043f) * (b.x * (d.x * d.y) + b.w * (d.x * d.z) + b.y * (d.y * d.z)) +
              T(2) * T(0.511664f) * (a.w * d.x + a.y * d.y + a.z * d.z);
  return glm::max(e, T(0)) * T(kInvPi);
}

}  // namespace criminowl
