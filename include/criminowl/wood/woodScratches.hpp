// woodScratches (C++ twin): the small-scratch layer of the owl's wood.
// GLSL and doc block: glsl/criminowl/wood/woodScratches.glsl
// use: T woodScratches(glm::vec<3, T> p, const WoodParams& w);
//      T woodScratchesDefault(glm::vec<3, T> p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/noise/slicednoise.hpp"
#include "criminowl/wood/WoodParams.hpp"

namespace criminowl {

template <class T>
T woodScratches(glm::vec<3, T> p, const WoodParams& w) {
  T slices =
      slicednoise(woodScale(p, T(w.scratchFrequency), T(1)), T(w.scratchOctaves), T(w.scratchCap), T(w.scratchFuzz));
  return glm::clamp(T(w.scratchStrength), T(0), T(1)) * slices;
}

template <class T>
T woodScratchesDefault(glm::vec<3, T> p) {
  return woodScratches(p, woodDefaults());
}

}  // namespace criminowl
