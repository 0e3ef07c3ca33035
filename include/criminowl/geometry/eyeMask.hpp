// eyeMask (C++ twin): the expanded eye mask of the tessellation control stage.
// GLSL and doc block: glsl/criminowl/geometry/eyeMask.glsl
// use: T eyeMask(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up,
//        T radius, T expand);
//      T eyeEdgeMask(glm::vec<3, T> a, glm::vec<3, T> b, glm::vec<3, T> centre,
//        glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T expand)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/eyeCoordinates.hpp"
#include "criminowl/geometry/geometryClamp.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/math/safesmoothstep.hpp"

namespace criminowl {

constexpr float kEyeMaxExpand = 16.0f;

template <class T>
T eyeMask(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T expand) {
  glm::vec<3, T> e = eyeCoordinates(p, centre, axis, up, radius);
  T s = glm::max(safelength(glm::vec<2, T>(e.x, e.y)), glm::abs(e.z));
  T k = T(1) + glm::clamp(expand, T(0), T(kEyeMaxExpand));
  return T(1) - safesmoothstep(k, T(1.25) * k, s);
}

template <class T>
T eyeEdgeMask(glm::vec<3, T> a, glm::vec<3, T> b, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up,
              T radius, T expand) {
  glm::vec<3, T> middle = T(0.5) * (geometryClamp(a) + geometryClamp(b));
  T ends = glm::max(eyeMask(a, centre, axis, up, radius, expand), eyeMask(b, centre, axis, up, radius, expand));
  return glm::max(ends, eyeMask(middle, centre, axis, up, radius, expand));
}

}  // namespace criminowl
