/*
name: eyeDisplacement
description: the carved eye: the offset along the surface normal of a rest position p,
    e   = eyeCoordinates(p, centre, axis, up, radius),  s = max(|e.xy|, |e.z|)
    rim = 1 - safesmoothstep(kEyeRimStart, 1, s)         (kEyeRimStart = 0.9)
    result = -depth * eye(e.xy, fuzz, gap, thickness, warp, exponent) * rim,  and 0 for s >= 1
  so the rings of the eye pattern are carved depth deep into the surface (depth > 0), fading out
  over the last tenth of the disc's radius so that the carving meets the surrounding surface
  without a step, and nothing outside the disc (s >= 1) moves. It is a function of the REST
  position, so the carving moves with the surface when the morph targets animate it.
use: T eyeDisplacement(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T fuzz, T gap, T thickness, T warp, T exponent, T depth)
reference: "Principles of Rendering: Criminowl", Algorithm 2 (the eye) and the displacement of the
  eyes by tessellation; eye.glsl for the pattern
guards:
  - everything that eyeCoordinates guards (no eye: the far point, s >= 1, result 0) and that eye
    guards (fuzz, gap, thickness, warp, exponent of any finite value).
  - depth beyond 2^60: clamped, so the product stays finite.
tolerance: abs 2.5e-4 over the checked domain (depth <= 0.1, fuzz >= 0.05, exponent in [0.5, 1]
  where r^(1/e) has a bounded slope, warp <= 0.5: nearer 1 the rings crowd without bound along
  x = -y, where q's float error is amplified): depth times eye's own kEyeAbs 1e-3 plus
  eyeCoordinates' 2e-5 on q times the pattern's slope <= 60 and the rim's slope 15.
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/geometry/eyecoordinates.hpp"
#include "criminowl/geometry/geometryclamp.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/pattern/eye.hpp"

namespace criminowl {

constexpr float kEyeRimStart = 0.9f;

template <class T>
T eyeDisplacement(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T fuzz, T gap, T thickness, T warp,
                  T exponent, T depth) {
  glm::vec<3, T> e = eyeCoordinates(p, centre, axis, up, radius);
  glm::vec<2, T> q(e.x, e.y);
  T s = glm::max(safelength(q), glm::abs(e.z));
  if (s >= T(1)) return T(0);
  T rim = T(1) - safesmoothstep(T(kEyeRimStart), T(1), s);
  T carve = eye(q, fuzz, gap, thickness, warp, exponent) * rim;
  return -glm::clamp(depth, -T(kGeometryMaxCoord), T(kGeometryMaxCoord)) * carve;
}

}  // namespace criminowl
