// woodBrush (C++ twin): the brush-mark layer of the owl's wood.
// GLSL and doc block: glsl/criminowl/wood/woodBrush.glsl
// use: T woodBrush(glm::vec<3, T> p, const WoodParams& w, T lightness);
//      T woodBrush(glm::vec<3, T> p, const WoodParams& w); T woodBrushDefault(glm::vec<3, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/noise/gradientnoise.hpp"
#include "criminowl/noise/turbulence.hpp"
#include "criminowl/wood/WoodParams.hpp"
#include "criminowl/wood/woodBase.hpp"

namespace criminowl {

template <class T>
T woodBrush(glm::vec<3, T> p, const WoodParams& w, T lightness) {
  glm::vec<3, T> q = woodScale(p, T(w.brushFrequency), T(w.brushStretch));
  q.x = glm::clamp(q.x + T(w.brushWarp) * gradientnoise(q), -fltMax<T>(), fltMax<T>());
  T marks = turbulence(q, T(w.brushOctaves), T(2), T(0.5));
  return glm::clamp(T(w.brushStrength) * glm::clamp(lightness, T(0), T(1)) * marks, T(0), T(1));
}

template <class T>
T woodBrush(glm::vec<3, T> p, const WoodParams& w) {
  return woodBrush(p, w, woodLightness(p, w));
}

template <class T>
T woodBrushDefault(glm::vec<3, T> p) {
  return woodBrush(p, woodDefaults());
}

}  // namespace criminowl
