// blendTessellation (C++ twin): the flat and the Phong tessellation blended.
// GLSL and doc block: glsl/criminowl/geometry/blendTessellation.glsl
// use: glm::vec<3, T> blendTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2,
//        glm::vec<3, T> n0, glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> barycentric,
//        T alpha, T blend)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/flatTessellation.hpp"
#include "criminowl/geometry/phongTessellation.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> blendTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2, glm::vec<3, T> n0,
                                 glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> barycentric, T alpha, T blend) {
  glm::vec<3, T> f = flatTessellation(p0, p1, p2, barycentric);
  glm::vec<3, T> ph = phongTessellation(p0, p1, p2, n0, n1, n2, barycentric, alpha);
  return f + glm::clamp(blend, T(0), T(1)) * (ph - f);
}

}  // namespace criminowl
