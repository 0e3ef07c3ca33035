// dirToEquirect (C++ twin): the equirectangular mapping both ways.
// GLSL and doc block: glsl/criminowl/ibl/dirToEquirect.glsl
// use: glm::vec<2, T> dirToEquirect(glm::vec<3, T> dir);
//      glm::vec<3, T> equirectToDir(glm::vec<2, T> uv)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

template <class T>
glm::vec<2, T> dirToEquirect(glm::vec<3, T> dir) {
  glm::vec<3, T> d = safenormalize(dir);
  if (d == glm::vec<3, T>(0)) d = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  const T rxz = glm::length(glm::vec<2, T>(d.x, d.z));
  const T phi = (glm::abs(d.x) >= fltMin<T>() || glm::abs(d.z) >= fltMin<T>()) ? glm::atan(d.x, -d.z) : T(0);
  const T theta = glm::atan(rxz, d.y);
  return glm::clamp(glm::vec<2, T>(T(0.5) + phi / T(kTwoPi), theta / T(kPi)), T(0), T(1));
}

template <class T>
glm::vec<3, T> equirectToDir(glm::vec<2, T> uv) {
  const T u = glm::fract(uv.x);
  const T v = glm::clamp(uv.y, T(0), T(1));
  const T phi = (u - T(0.5)) * T(kTwoPi);
  const T theta = v * T(kPi);
  const T s = glm::sin(theta);
  return glm::vec<3, T>(s * glm::sin(phi), glm::cos(theta), -s * glm::cos(phi));
}

}  // namespace criminowl
