// wood (C++ twin): the owl's wood, all layers composited.
// GLSL and doc block: glsl/criminowl/wood/wood.glsl
// use: T woodHeightNorm<T>(const WoodParams& w);
//      glm::vec<4, T> wood(glm::vec<3, T> p, const WoodParams& w);
//      glm::vec<4, T> woodDefault(glm::vec<3, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/wood/WoodParams.hpp"
#include "criminowl/wood/woodBase.hpp"
#include "criminowl/wood/woodBrush.hpp"
#include "criminowl/wood/woodChips.hpp"
#include "criminowl/wood/woodScratches.hpp"
#include "criminowl/wood/woodVeins.hpp"

namespace criminowl {

template <class T>
T woodHeightNorm(const WoodParams& w) {
  T total = glm::abs(glm::clamp(T(w.baseHeight), T(-1), T(1))) + glm::abs(glm::clamp(T(w.brushHeight), T(-1), T(1))) +
            glm::abs(glm::clamp(T(w.scratchHeight), T(-1), T(1))) + glm::abs(glm::clamp(T(w.veinHeight), T(-1), T(1))) +
            glm::abs(glm::clamp(T(w.chipHeight), T(-1), T(1)));
  return glm::max(total, T(1));
}

template <class T>
glm::vec<4, T> wood(glm::vec<3, T> p, const WoodParams& w) {
  T height = T(0);
  T lightness = T(0.5);
  if (w.baseEnabled > 0.5f) {
    lightness = woodBase(p, w);
    height += glm::clamp(T(w.baseHeight), T(-1), T(1)) * lightness;
  }
  glm::vec<3, T> albedo = woodBaseColor(lightness, w);
  if (w.brushEnabled > 0.5f) {
    T brush = woodBrush(p, w, lightness);
    albedo = woodBlend(albedo, woodColor<T>(w.darkColor), brush);
    height += glm::clamp(T(w.brushHeight), T(-1), T(1)) * brush;
  }
  if (w.scratchEnabled > 0.5f) {
    T scratches = woodScratches(p, w);
    albedo = woodBlend(albedo, woodColor<T>(w.scratchColor), scratches);
    height += glm::clamp(T(w.scratchHeight), T(-1), T(1)) * scratches;
  }
  if (w.veinEnabled > 0.5f) {
    T veins = woodVeins(p, w);
    albedo = woodBlend(albedo, woodColor<T>(w.veinColor), veins);
    height += glm::clamp(T(w.veinHeight), T(-1), T(1)) * veins;
  }
  if (w.chipEnabled > 0.5f) {
    T chips = woodChips(p, w);
    albedo = woodBlend(albedo, woodColor<T>(w.chipColor), chips);
    height += glm::clamp(T(w.chipHeight), T(-1), T(1)) * chips;
  }
  T norm = woodHeightNorm<T>(w);
  if (norm > T(1)) height = height / norm;
  return glm::vec<4, T>(glm::clamp(albedo, T(0), T(1)), glm::clamp(height, T(-1), T(1)));
}

template <class T>
glm::vec<4, T> woodDefault(glm::vec<3, T> p) {
  return wood(p, woodDefaults());
}

}  // namespace criminowl
