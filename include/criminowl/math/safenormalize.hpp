// safenormalize (C++ twin): the unit vector along v, vec3(0) for no direction.
// GLSL and doc block: glsl/criminowl/math/safenormalize.glsl
// use: glm::vec<3, T> safenormalize(glm::vec<3, T> v)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> safenormalize(glm::vec<3, T> v) {
  const T m = glm::max(glm::max(glm::abs(v.x), glm::abs(v.y)), glm::abs(v.z));
  if (!(m >= fltMin<T>())) return glm::vec<3, T>(0);
  return glm::clamp(glm::normalize(v / m), T(-1), T(1));
}

}  // namespace criminowl
