// eyeDisplacement (C++ twin): the carved eye: the offset along the normal.
// GLSL and doc block: glsl/criminowl/geometry/eyeDisplacement.glsl
// use: T eyeDisplacement(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis,
//        glm::vec<3, T> up, T radius, T fuzz, T gap, T thickness, T warp, T exponent, T depth)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/eyeCoordinates.hpp"
#include "criminowl/geometry/geometryClamp.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/pattern/eye.hpp"

namespace criminowl {

constexpr float kEyeRimStart = 0.9f;

template <class T>
T eyeDisplacement(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T fuzz,
                  T gap, T thickness, T warp, T exponent, T depth) {
  glm::vec<3, T> e = eyeCoordinates(p, centre, axis, up, radius);
  glm::vec<2, T> q(e.x, e.y);
  T s = glm::max(safelength(q), glm::abs(e.z));
  if (s >= T(1)) return T(0);
  T rim = T(1) - safesmoothstep(T(kEyeRimStart), T(1), s);
  T carve = eye(q, fuzz, gap, thickness, warp, exponent) * rim;
  return -glm::clamp(depth, -T(kGeometryMaxCoord), T(kGeometryMaxCoord)) * carve;
}

}  // namespace criminowl
