/*
name: eyeMask, eyeEdgeMask
description: the expanded eye mask that tells the tessellation control stage where to subdivide:
    e = eyeCoordinates(p, centre, axis, up, radius),  s = max(|e.xy|, |e.z|)
    eyeMask = 1 - safesmoothstep(k, 1.25 k, s),   k = 1 + expand (expand clamped to [0, 16])
  1 inside the cylinder of radius (1 + expand) radii and half-height (1 + expand) radii around the
  disc (it holds the whole eye displacement, which is 0 for s >= 1), fading to 0 at 1.25 (1 + expand).
  The expansion catches the triangles whose corners lie outside the disc while their interior
  crosses it. eyeEdgeMask is the mask of an edge:
    eyeEdgeMask(a, b) = max(max(eyeMask(a), eyeMask(b)), eyeMask(0.5 (a + b)))
  symmetric in a and b bit for bit (max and + commute; the midpoint is `precise` in GLSL), so the
  two patches sharing an edge give it the same outer level and no crack opens.
use: T eyeMask(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T expand); T eyeEdgeMask(glm::vec<3, T> a, glm::vec<3, T> b, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T expand)
reference: "Principles of Rendering: Criminowl", the tessellation control stage (only the eye
  regions are tessellated); GLSL 4.50 section 11.2.2 (shared edges need equal outer levels)
guards:
  - everything that eyeCoordinates guards (no eye: the far point, mask 0); |e| beyond 2^60:
    safelength's clamp.
  - expand negative or huge: clamped to [0, kEyeMaxExpand = 16]; at expand 0 the ramp still has
    width 0.25, so safesmoothstep's step case is never reached.
tolerance: abs 2e-4 over the checked domain: s carries eyeCoordinates' 2e-5 (and safelength's 4 ULP),
  times the ramp's slope 1.5 / (0.25 k) <= 6: 1.3e-4.
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/geometry/eyecoordinates.hpp"
#include "criminowl/geometry/geometryclamp.hpp"
#include "criminowl/math/safelength.hpp"
#include "criminowl/math/safesmoothstep.hpp"

namespace criminowl {

constexpr float kEyeMaxExpand = 16.0f;

template <class T>
T eyeMask(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T expand) {
  glm::vec<3, T> e = eyeCoordinates(p, centre, axis, up, radius);
  T s = glm::max(safelength(glm::vec<2, T>(e.x, e.y)), glm::abs(e.z));
  T k = T(1) + glm::clamp(expand, T(0), T(kEyeMaxExpand));
  return T(1) - safesmoothstep(k, T(1.25) * k, s);
}

template <class T>
T eyeEdgeMask(glm::vec<3, T> a, glm::vec<3, T> b, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius, T expand) {
  glm::vec<3, T> middle = T(0.5) * (geometryClamp(a) + geometryClamp(b));
  T ends = glm::max(eyeMask(a, centre, axis, up, radius, expand), eyeMask(b, centre, axis, up, radius, expand));
  return glm::max(ends, eyeMask(middle, centre, axis, up, radius, expand));
}

}  // namespace criminowl
