// concentric (C++ twin): concentric rings around the origin.
// GLSL and doc block: glsl/criminowl/pattern/concentric.glsl
// use: T concentric(glm::vec<2, T> p, T fuzz, T gap, T thickness)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/pattern/spte.hpp"

namespace criminowl {

template <class T>
T concentric(glm::vec<2, T> p, T fuzz, T gap, T thickness) {
  T width = glm::max(thickness, T(0));
  T pitch = glm::min(glm::max(gap, T(0)) + width, fltMax<T>());
  return spte(-T(0.5) * width, T(0.5) * width, fuzz, pitch, safelength(p));
}

}  // namespace criminowl
