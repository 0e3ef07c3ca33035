/*
name: morphWeights, morphBlend
description: the morph-target blend of the paper: a blend value in [0, N - 1] smoothsteps from
  target floor(blend) to target ceil(blend).
    last = N - 1,  b = clamp(blend, 0, last),  i0 = floor(b),  i1 = min(i0 + 1, last)
    t = b - i0 (exact),  w = t^2 (3 - 2 t)               (smoothstep(0, 1, t))
    morphWeights(blend, N) = vec3(i0, i1, w)
    morphBlend(a, b, w) = a (1 - w) + b w                 (w clamped to [0, 1])
  Blend values outside [0, N - 1] clamp to the first or last target; N = 1 gives (0, 0, 0), the
  rest pose. morphBlend is exact at w = 0 (a 1 + b 0 = a) and w = 1; its GLSL result is `precise`,
  so a GPU computes it with the same two products and one sum as the CPU. A blended normal is
  safenormalize(morphBlend(n_i0, n_i1, w)).
use: glm::vec<3, T> morphWeights(T blend, int count); glm::vec<3, T> morphBlend(glm::vec<3, T> a, glm::vec<3, T> b, T weight)
reference: "Principles of Rendering: Criminowl", the animation: all targets in one SSBO, a blend
  uniform in [0, N - 1] smoothstepped between floor and ceil; GLSL 4.50 section 8.3 (smoothstep, mix)
guards:
  - count < 1: treated as 1. count > kMorphMaxTargets = 2^24: clamped, so that every target index
    and i0 + 1 are exact floats (and a float blend can still tell the targets apart).
  - blend outside [0, N - 1]: clamped (the paper's "values outside clamp"); weight outside [0, 1]:
    clamped.
  - positions beyond 2^60: geometryClamp (a (1 - w) + b w cannot overflow below that).
tolerance: morphWeights abs 1e-6 (the indices are exact; the polynomial in t in [0, 1) takes
  a few roundings of 1); morphBlend abs 1e-6 over |a|, |b| <= 2 (two products and a sum).
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/geometry/geometryclamp.hpp"

namespace criminowl {

constexpr int kMorphMaxTargets = 16777216;

template <class T>
glm::vec<3, T> morphWeights(T blend, int count) {
  T last = T(glm::clamp(count, 1, kMorphMaxTargets) - 1);
  T b = glm::clamp(blend, T(0), last);
  T i0 = glm::floor(b);
  T i1 = glm::min(i0 + T(1), last);
  T t = b - i0;
  return glm::vec<3, T>(i0, i1, t * t * (T(3) - T(2) * t));
}

template <class T>
glm::vec<3, T> morphBlend(glm::vec<3, T> a, glm::vec<3, T> b, T weight) {
  T w = glm::clamp(weight, T(0), T(1));
  return geometryClamp(a) * (T(1) - w) + geometryClamp(b) * w;
}

}  // namespace criminowl
