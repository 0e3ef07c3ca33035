// morphBlend (C++ twin): the morph-target weights and blend.
// GLSL and doc block: glsl/criminowl/geometry/morphBlend.glsl
// use: glm::vec<3, T> morphWeights(T blend, int count);
//      glm::vec<3, T> morphBlend(glm::vec<3, T> a, glm::vec<3, T> b, T weight)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/geometryClamp.hpp"

namespace criminowl {

constexpr int kMorphMaxTargets = 16777216;

template <class T>
glm::vec<3, T> morphWeights(T blend, int count) {
  T last = T(glm::clamp(count, 1, kMorphMaxTargets) - 1);
  T b = glm::clamp(blend, T(0), last);
  T i0 = glm::floor(b);
  T i1 = glm::min(i0 + T(1), last);
  T t = b - i0;
  return glm::vec<3, T>(i0, i1, t * t * (T(3) - T(2) * t));
}

template <class T>
glm::vec<3, T> morphBlend(glm::vec<3, T> a, glm::vec<3, T> b, T weight) {
  T w = glm::clamp(weight, T(0), T(1));
  return geometryClamp(a) * (T(1) - w) + geometryClamp(b) * w;
}

}  // namespace criminowl
