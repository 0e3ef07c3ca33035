// prefilterLod (C++ twin): the source mip level of one filtered importance sample.
// GLSL and doc block: glsl/criminowl/ibl/prefilterLod.glsl
// use: T prefilterLod(T pdf, T faceSize, T samples)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
T prefilterLod(T pdf, T faceSize, T samples) {
  const T n = glm::max(samples, T(1));
  const T w = glm::clamp(faceSize, T(1), T(65536));
  const T np = glm::clamp(n * glm::max(pdf, T(0)), fltMin<T>(), fltMax<T>());
  const T texels = w * w * (T(6) / (T(4) * T(kPi)));
  return glm::max(T(0.5) * (glm::log2(texels) - glm::log2(np)) + T(1), T(0));
}

}  // namespace criminowl
