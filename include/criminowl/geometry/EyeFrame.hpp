// EyeFrame: where one carved eye sits on a mesh, in rest-pose object space. Shared by the
// procedural owl (harness/owl_mesh), the tessellation control stage's eye mask and the evaluation
// stage's eye displacement (glsl/programs/owl/), which receive it as uniforms.
// A data type, not a library function: it has no GLSL twin; glsl/criminowl/owl/owl_eyes.glsl declares the
// same four fields as uniform arrays (uEyeCentre, uEyeAxis, uEyeUp, uEyeRadius).
//
// The eye pattern's local 2D coordinates of a rest position p are
//   q = vec2(dot(p - centre, right), dot(p - centre, up)) / radius,  right = cross(up, axis),
// so q is the unit disc over the eye, y up and x to the right of a viewer facing the eye (the
// owl's own left, for an eye on a face looking down +z with up +y).
#pragma once

#include "criminowl/scalar.hpp"

namespace criminowl {

template <class T>
struct EyeFrameT {
  glm::vec<3, T> centre{0};      // centre of the eye disc on the surface
  glm::vec<3, T> axis{0, 0, 1};  // unit outward normal of the disc
  glm::vec<3, T> up{0, 1, 0};    // unit, perpendicular to axis: the pattern's local +y
  T radius = T(1);               // disc radius, > 0
};

using EyeFrame = EyeFrameT<float>;

}  // namespace criminowl
