// filteredsmoothpulse (C++ twin): smoothpulse box-filtered over a footprint.
// GLSL and doc block: glsl/criminowl/pattern/filteredsmoothpulse.glsl
// use: T filteredsmoothpulse(T e0, T e1, T e2, T e3, T x, T width)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/pattern/filteredsmoothstep.hpp"

namespace criminowl {

template <class T>
T filteredsmoothpulse(T e0, T e1, T e2, T e3, T x, T width) {
  return glm::max(filteredsmoothstep(e0, e1, x, width) - filteredsmoothstep(e2, e3, x, width), T(0));
}

}  // namespace criminowl
