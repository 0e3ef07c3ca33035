// filteredconcentric (C++ twin): concentric's rings box-filtered along the radius.
// GLSL and doc block: glsl/criminowl/pattern/filteredconcentric.glsl
// use: T filteredconcentric(glm::vec<2, T> p, T fuzz, T gap, T thickness, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/pattern/filteredspte.hpp"

namespace criminowl {

template <class T>
T filteredconcentric(glm::vec<2, T> p, T fuzz, T gap, T thickness, T width) {
  T ringWidth = glm::max(thickness, T(0));
  T pitch = glm::min(glm::max(gap, T(0)) + ringWidth, fltMax<T>());
  return filteredspte(-T(0.5) * ringWidth, T(0.5) * ringWidth, fuzz, pitch, safelength(p), width);
}

}  // namespace criminowl
