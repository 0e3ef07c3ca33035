// flatTessellation (C++ twin): the point of a flat triangle at barycentric coordinates.
// GLSL and doc block: glsl/criminowl/geometry/flatTessellation.glsl
// use: glm::vec<3, T> flatTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2,
//        glm::vec<3, T> barycentric)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/geometryClamp.hpp"

namespace criminowl {

// C++ evaluates in source order without contraction (ISO C++17, no -ffp-contract=fast), which is
// what GLSL's `precise` asks of the GPU.
template <class T>
glm::vec<3, T> flatTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2, glm::vec<3, T> barycentric) {
  glm::vec<3, T> b = glm::clamp(barycentric, glm::vec<3, T>(0), glm::vec<3, T>(1));
  return (b.x * geometryClamp(p0) + b.y * geometryClamp(p1)) + b.z * geometryClamp(p2);
}

}  // namespace criminowl
