/*
name: geometryClamp
description: a position (or any 3D vector) with each component clamped to +-kGeometryMaxCoord =
  2^60. Every geometry function clamps its vector inputs through it, so that the differences,
  dot products and weighted sums that follow stay finite for every finite input.
use: glm::vec<3, T> geometryClamp(glm::vec<3, T> x)
reference: GLSL 4.50 section 8.3, clamp; IEEE 754 binary32 (FLT_MAX = 2^128 (1 - 2^-24))
guards:
  - |x| beyond 2^60: clamped. Below 2^60 the clamp changes nothing; above it, a difference of two
    positions (< 2^61), a dot product of such a difference with a unit vector (< 2^62.8) or of
    two clamped vectors (< 3 2^120) and a sum of three weighted positions all stay far below
    FLT_MAX, which FLT_MAX inputs would not. A mesh at 2^60 has no resolvable shape in float.
tolerance: exact (a clamp)
*/
#pragma once

#include <glm/glm.hpp>

namespace criminowl {

constexpr float kGeometryMaxCoord = 1152921504606846976.0f;

template <class T>
glm::vec<3, T> geometryClamp(glm::vec<3, T> x) {
  return glm::clamp(x, glm::vec<3, T>(-T(kGeometryMaxCoord)), glm::vec<3, T>(T(kGeometryMaxCoord)));
}

}  // namespace criminowl
