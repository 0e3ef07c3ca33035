// smoothpulse (C++ twin): a pulse with smooth sides.
// GLSL and doc block: glsl/criminowl/pattern/smoothpulse.glsl
// use: T smoothpulse(T e0, T e1, T e2, T e3, T x)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/safesmoothstep.hpp"

namespace criminowl {

template <class T>
T smoothpulse(T e0, T e1, T e2, T e3, T x) {
  return glm::max(safesmoothstep(e0, e1, x) - safesmoothstep(e2, e3, x), T(0));
}

}  // namespace criminowl
