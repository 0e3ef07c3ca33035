// safesmoothstep (C++ twin): GLSL smoothstep, defined for every finite input.
// GLSL and doc block: glsl/criminowl/math/safesmoothstep.glsl
// use: T safesmoothstep(T edge0, T edge1, T x)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
T safesmoothstep(T edge0, T edge1, T x) {
  T halfWidth = T(0.5) * edge1 - T(0.5) * edge0;
  if (!(halfWidth >= fltMin<T>())) return glm::step(edge0, x);
  T t = glm::clamp((T(0.5) * x - T(0.5) * edge0) / halfWidth, T(0), T(1));
  return t * t * (T(3) - T(2) * t);
}

}  // namespace criminowl
