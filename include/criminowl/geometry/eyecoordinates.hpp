/*
name: eyeCoordinates
description: the eye's local coordinates of a rest position p (EyeFrame, eyeframe.hpp):
    a = safenormalize(axis), right = safenormalize(cross(up, a)), u = cross(a, right)
    d = p - centre
    result = vec3(dot(d, right), dot(d, u), dot(d, a)) / radius
  .xy is q, the eye pattern's coordinates (the unit disc over the eye, x to the owl's right, y up);
  .z is the height above the disc's plane in radii. For an EyeFrame as documented (unit axis, up
  unit and perpendicular to it) u = up and this is eyeframe.hpp's q; for any other non-degenerate
  frame the axis and up are orthonormalised first.
use: glm::vec<3, T> eyeCoordinates(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius)
reference: "Principles of Rendering: Criminowl", the eye discs; eyeframe.hpp for the frame
guards:
  - radius < kEyeMinRadius = 2^-40 (zero, negative or so small that d / radius overflows), a
    zero axis or up parallel to the axis (no right vector: dot(right, right) < 0.5 catches both,
    a normalised vector has 1): no eye; returns the far point vec3(kGeometryMaxCoord), outside
    every mask and disc.
  - positions beyond 2^60: geometryClamp, so |d| < 2^61 sqrt(3) and |d| / radius < 2^102.
tolerance: abs 2e-5 over |d| <= 3, radius >= 0.25: the frame's normalisations (1e-6 each, lever
  |d| / radius <= 12), the dot products' roundings and GLSL's 2.5 ULP division.
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/geometry/geometryclamp.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

constexpr float kEyeMinRadius = 9.094947017729282e-13f;

template <class T>
glm::vec<3, T> eyeCoordinates(glm::vec<3, T> p, glm::vec<3, T> centre, glm::vec<3, T> axis, glm::vec<3, T> up, T radius) {
  glm::vec<3, T> a = safenormalize(axis);
  glm::vec<3, T> right = safenormalize(glm::cross(geometryClamp(up), a));
  if (!(radius >= T(kEyeMinRadius)) || glm::dot(right, right) < T(0.5)) return glm::vec<3, T>(T(kGeometryMaxCoord));
  glm::vec<3, T> u = glm::cross(a, right);
  glm::vec<3, T> d = geometryClamp(p) - geometryClamp(centre);
  return glm::vec<3, T>(glm::dot(d, right), glm::dot(d, u), glm::dot(d, a)) / glm::min(radius, T(kGeometryMaxCoord));
}

}  // namespace criminowl
