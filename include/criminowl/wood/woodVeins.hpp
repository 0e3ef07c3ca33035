// woodVeins (C++ twin): the vein layer of the owl's wood.
// GLSL and doc block: glsl/criminowl/wood/woodVeins.glsl
// use: T woodVeins(glm::vec<3, T> p, const WoodParams& w); T woodVeinsDefault(glm::vec<3, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/noise/strands.hpp"
#include "criminowl/wood/WoodParams.hpp"

namespace criminowl {

template <class T>
T woodVeins(glm::vec<3, T> p, const WoodParams& w) {
  T streaks =
      strands(woodScale(p, T(w.veinFrequency), T(1)), T(w.veinYScale), T(w.veinOctaves), T(w.veinCap), T(w.veinFuzz));
  return glm::clamp(T(w.veinStrength), T(0), T(1)) * (T(1) - streaks);
}

template <class T>
T woodVeinsDefault(glm::vec<3, T> p) {
  return woodVeins(p, woodDefaults());
}

}  // namespace criminowl
