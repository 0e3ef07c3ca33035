// band (C++ twin): a soft band around center. GLSL and doc block:
// tests/shader_check/glsl/shader_check/band.glsl
// use: T band(T x, T center, T width)
#pragma once

#include "criminowl/math/safesmoothstep.hpp"

namespace shader_check {

template <class T>
T band(T x, T center, T width) {
  return criminowl::safesmoothstep(center - width, center, x) - criminowl::safesmoothstep(center, center + width, x);
}

}  // namespace shader_check
