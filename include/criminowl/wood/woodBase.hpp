// woodBase (C++ twin): the base colour layer of the owl's wood.
// GLSL and doc block: glsl/criminowl/wood/woodBase.glsl
// use: T woodBase(glm::vec<3, T> p, const WoodParams& w);
//      T woodLightness(glm::vec<3, T> p, const WoodParams& w);
//      glm::vec<3, T> woodBaseColor(T lightness, const WoodParams& w);
//      T woodBaseDefault(glm::vec<3, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/noise/fbm.hpp"
#include "criminowl/wood/WoodParams.hpp"

namespace criminowl {

template <class T>
T woodBase(glm::vec<3, T> p, const WoodParams& w) {
  T f = fbm(woodScale(p, T(w.baseFrequency), T(1)), T(w.baseOctaves), T(2), T(0.5));
  return safesmoothstep(T(-1), T(1), T(w.baseContrast) * f);
}

template <class T>
T woodLightness(glm::vec<3, T> p, const WoodParams& w) {
  return w.baseEnabled > 0.5f ? woodBase(p, w) : T(0.5);
}

template <class T>
glm::vec<3, T> woodBaseColor(T lightness, const WoodParams& w) {
  return woodBlend(woodColor<T>(w.darkColor), woodColor<T>(w.lightColor), lightness);
}

template <class T>
T woodBaseDefault(glm::vec<3, T> p) {
  return woodBase(p, woodDefaults());
}

}  // namespace criminowl
