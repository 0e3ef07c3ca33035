// safelength (C++ twin): the length of a 2D pattern coordinate that cannot overflow.
// GLSL and doc block: glsl/criminowl/math/safelength.glsl
// use: T safelength(glm::vec<2, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
T safelength(glm::vec<2, T> p) {
  return glm::length(glm::clamp(p, glm::vec<2, T>(-patternMaxCoord<T>()), glm::vec<2, T>(patternMaxCoord<T>())));
}

}  // namespace criminowl
