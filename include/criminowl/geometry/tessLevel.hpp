// tessLevel (C++ twin): an edge's tessellation level from its eye mask.
// GLSL and doc block: glsl/criminowl/geometry/tessLevel.glsl
// use: T tessLevel(T mask, T maxLevel)
#pragma once

#include "criminowl/scalar.hpp"

namespace criminowl {

constexpr float kTessMaxLevel = 64.0f;

template <class T>
T tessLevel(T mask, T maxLevel) {
  T top = glm::clamp(maxLevel, T(1), T(kTessMaxLevel));
  return glm::mix(T(1), top, glm::clamp(mask, T(0), T(1)));
}

}  // namespace criminowl
