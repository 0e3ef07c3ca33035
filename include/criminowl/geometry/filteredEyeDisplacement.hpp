// filteredEyeDisplacement (C++ twin): the carved eye with its rings box-filtered over a footprint.
// GLSL and doc block: glsl/criminowl/geometry/filteredEyeDisplacement.glsl
// use: T filteredEyeDisplacement(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis,
//        glm::vec<3, T> up, T radius, T fuzz, T gap, T thickness, T warp, T exponent, T depth, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/eyeCoordinates.hpp"
#include "criminowl/geometry/eyeDisplacement.hpp"
#include "criminowl/geometry/geometryClamp.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/pattern/filteredeye.hpp"

namespace criminowl {

template <class T>
T filteredEyeDisplacement(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius,
                          T fuzz, T gap, T thickness, T warp, T exponent, T depth, T width) {
  glm::vec<3, T> e = eyeCoordinates(p, centre, axis, up, radius);
  glm::vec<2, T> q(e.x, e.y);
  T s = glm::max(safelength(q), glm::abs(e.z));
  if (s >= T(1)) return T(0);
  T rim = T(1) - safesmoothstep(T(kEyeRimStart), T(1), s);
  T w = glm::abs(width) / glm::min(radius, T(kGeometryMaxCoord));
  T carve = filteredeye(q, fuzz, gap, thickness, warp, exponent, w) * rim;
  return -glm::clamp(depth, -T(kGeometryMaxCoord), T(kGeometryMaxCoord)) * carve;
}

}  // namespace criminowl
