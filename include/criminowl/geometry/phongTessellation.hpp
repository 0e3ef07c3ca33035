// phongTessellation (C++ twin): Phong tessellation (Boubekeur & Alexa 2008).
// GLSL and doc block: glsl/criminowl/geometry/phongTessellation.glsl
// use: glm::vec<3, T> phongTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2,
//        glm::vec<3, T> n0, glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> barycentric,
//        T alpha)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/flatTessellation.hpp"
#include "criminowl/geometry/geometryClamp.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> phongTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2, glm::vec<3, T> n0,
                                 glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> barycentric, T alpha) {
  glm::vec<3, T> b = glm::clamp(barycentric, glm::vec<3, T>(0), glm::vec<3, T>(1));
  glm::vec<3, T> q0 = geometryClamp(p0);
  glm::vec<3, T> q1 = geometryClamp(p1);
  glm::vec<3, T> q2 = geometryClamp(p2);
  glm::vec<3, T> m0 = safenormalize(n0);
  glm::vec<3, T> m1 = safenormalize(n1);
  glm::vec<3, T> m2 = safenormalize(n2);
  glm::vec<3, T> p = flatTessellation(q0, q1, q2, b);
  glm::vec<3, T> pi0 = p - glm::dot(p - q0, m0) * m0;
  glm::vec<3, T> pi1 = p - glm::dot(p - q1, m1) * m1;
  glm::vec<3, T> pi2 = p - glm::dot(p - q2, m2) * m2;
  glm::vec<3, T> star = (b.x * pi0 + b.y * pi1) + b.z * pi2;
  return p + glm::clamp(alpha, T(0), T(1)) * (star - p);
}

}  // namespace criminowl
