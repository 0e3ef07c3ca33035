// eyeCoordinates (C++ twin): the eye's local coordinates of a rest position.
// GLSL and doc block: glsl/criminowl/geometry/eyeCoordinates.glsl
// use: glm::vec<3, T> eyeCoordinates(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis,
//        glm::vec<3, T> up, T radius)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/geometryClamp.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

constexpr float kEyeMinRadius = 9.094947017729282e-13f;

template <class T>
glm::vec<3, T> eyeCoordinates(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up,
                              T radius) {
  glm::vec<3, T> a = safenormalize(axis);
  glm::vec<3, T> right = safenormalize(glm::cross(geometryClamp(up), a));
  if (!(radius >= T(kEyeMinRadius)) || glm::dot(right, right) < T(0.5)) return glm::vec<3, T>(T(kGeometryMaxCoord));
  glm::vec<3, T> u = glm::cross(a, right);
  glm::vec<3, T> d = geometryClamp(p) - geometryClamp(centre);
  return glm::vec<3, T>(glm::dot(d, right), glm::dot(d, u), glm::dot(d, a)) / glm::min(radius, T(kGeometryMaxCoord));
}

}  // namespace criminowl
