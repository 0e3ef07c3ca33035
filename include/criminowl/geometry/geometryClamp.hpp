// geometryClamp (C++ twin): a position clamped to +-2^60 per component.
// GLSL and doc block: glsl/criminowl/geometry/geometryClamp.glsl
// use: glm::vec<3, T> geometryClamp(glm::vec<3, T> x)
#pragma once

#include "criminowl/scalar.hpp"

namespace criminowl {

constexpr float kGeometryMaxCoord = 1152921504606846976.0f;

template <class T>
glm::vec<3, T> geometryClamp(glm::vec<3, T> x) {
  return glm::clamp(x, glm::vec<3, T>(-T(kGeometryMaxCoord)), glm::vec<3, T>(T(kGeometryMaxCoord)));
}

}  // namespace criminowl
