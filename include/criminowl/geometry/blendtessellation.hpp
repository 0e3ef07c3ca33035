/*
name: blendTessellation
description: the flat and the Phong tessellation of one triangle blended by a uniform:
    f      = flatTessellation(p0, p1, p2, b)
    ph     = phongTessellation(p0, p1, p2, n0, n1, n2, b, alpha)
    result = f + blend (ph - f),          blend clamped to [0, 1]
  blend = 0 is the flat point exactly, blend = 1 the Phong point up to one rounding; the corners
  are exact (f = ph = q_i there) and an edge's points depend only on its two vertices, as in both
  parts (the GLSL result is `precise`). The owl's evaluation stage offers flat, Phong and this
  blend as subroutines and drives blend from a uniform, to fade the smoothing in and out.
use: glm::vec<3, T> blendTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2, glm::vec<3, T> n0, glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> barycentric, T alpha, T blend)
reference: Boubekeur and Alexa 2008, "Phong Tessellation", section 3, Eq. 1 and Eq. 4
guards:
  - blend outside [0, 1]: clamped. Everything else is guarded by flatTessellation and
    phongTessellation (both finite, so ph - f is).
tolerance: abs 1e-5: phongTessellation's bound, plus a few roundings of the blend.
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/geometry/flattessellation.hpp"
#include "criminowl/geometry/phongtessellation.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> blendTessellation(glm::vec<3, T> p0, glm::vec<3, T> p1, glm::vec<3, T> p2, glm::vec<3, T> n0, glm::vec<3, T> n1, glm::vec<3, T> n2, glm::vec<3, T> barycentric, T alpha, T blend) {
  glm::vec<3, T> f = flatTessellation(p0, p1, p2, barycentric);
  glm::vec<3, T> ph = phongTessellation(p0, p1, p2, n0, n1, n2, barycentric, alpha);
  return f + glm::clamp(blend, T(0), T(1)) * (ph - f);
}

}  // namespace criminowl
