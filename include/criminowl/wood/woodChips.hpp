// woodChips (C++ twin): the paint-chip layer of the owl's wood.
// GLSL and doc block: glsl/criminowl/wood/woodChips.glsl
// use: T woodChips(glm::vec<3, T> p, const WoodParams& w); T woodChipsDefault(glm::vec<3, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/noise/slicednoise.hpp"
#include "criminowl/wood/WoodParams.hpp"

namespace criminowl {

template <class T>
T woodChips(glm::vec<3, T> p, const WoodParams& w) {
  T slices = slicednoise(woodScale(p, T(w.chipFrequency), T(1)), T(w.chipOctaves), T(w.chipCap), T(w.chipFuzz));
  return glm::clamp(T(w.chipStrength), T(0), T(1)) * slices;
}

template <class T>
T woodChipsDefault(glm::vec<3, T> p) {
  return woodChips(p, woodDefaults());
}

}  // namespace criminowl
