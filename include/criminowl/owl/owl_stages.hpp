// The owl's pipeline stages on the CPU, GL-free: the settings and vertex records of
// glsl/programs/owl/owl.vert, owl.tesc, owl.tese and owl.geom, and the C++ mirrors of those stages,
// templates on the scalar, so a test (or a user) can compare the GPU's output vertex by vertex.
// harness/gpu/tess_pipeline.hpp runs the GLSL stages; the eye uniforms are glsl/criminowl/owl/owl_eyes.glsl.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/EyeFrame.hpp"
#include "criminowl/geometry/blendTessellation.hpp"
#include "criminowl/geometry/eyeDisplacement.hpp"
#include "criminowl/geometry/eyeMask.hpp"
#include "criminowl/geometry/flatTessellation.hpp"
#include "criminowl/geometry/morphBlend.hpp"
#include "criminowl/geometry/phongTessellation.hpp"
#include "criminowl/geometry/tessLevel.hpp"
#include "criminowl/math/safenormalize.hpp"
#include "criminowl/owl/morph_mesh.hpp"

namespace criminowl::owl {

// The most eyes the stages take (glsl/criminowl/owl/owl_eyes.glsl).
constexpr int kOwlMaxEyes = 4;

// The evaluation stage's subroutines: flatTessellation, phongTessellation, blendTessellation.
enum class TessMode { Flat = 0, Phong = 1, Blend = 2 };

// The eye pattern's parameters (criminowl/pattern/eye.hpp) and the carving depth, object units.
struct EyePattern {
  float fuzz = 0.05f;
  float gap = 0.06f;
  float thickness = 0.04f;
  float warp = 0.6f;
  float exponent = 0.8f;
  float depth = 0.02f;
};

struct TessSettings {
  float morph_blend = 0;  // in [0, N - 1], clamped by morphWeights
  TessMode mode = TessMode::Phong;
  float phong_alpha = 0.75f;   // Boubekeur and Alexa's shape factor (their 3/4)
  float tess_blend = 1;        // TessMode::Blend's weight: 0 flat .. 1 Phong
  float max_level = 16;        // the level inside the eyes, clamped to [1, 64]
  float eye_expand = 0.25f;    // eyeMask's expansion, in eye radii
  bool eye_mask_rule = true;   // false: max_level everywhere (the dense reference)
  std::vector<EyeFrame> eyes;  // at most kOwlMaxEyes, rest-pose object space
  EyePattern pattern;
  glm::mat4 object_to_clip{1};
};

// One vertex as the geometry stage emits it, in the order of its transform-feedback varyings.
struct TessVertex {
  glm::vec3 rest_position, rest_normal, position, normal, tess_coord, face_normal;
  int32_t patch;
};
static_assert(sizeof(TessVertex) == 76, "TessVertex must match the packed transform-feedback record");

// One vertex as the vertex stage emits it.
template <class T>
struct MorphedVertexT {
  glm::vec<3, T> rest_position, rest_normal, position, normal;
};
using MorphedVertex = MorphedVertexT<float>;
static_assert(sizeof(MorphedVertex) == 48, "MorphedVertex must match the packed transform-feedback record");

// owl.vert for one vertex.
template <class T>
MorphedVertexT<T> cpu_vertex_stage(const MorphMesh& mesh, size_t vertex, T morph_blend) {
  using V = glm::vec<3, T>;
  const glm::vec<3, T> w = morphWeights(morph_blend, int(mesh.target_count()));
  const size_t t0 = size_t(w.x), t1 = size_t(w.y);
  MorphedVertexT<T> out;
  out.rest_position = V(mesh.positions[0][vertex]);
  out.rest_normal = V(mesh.normals[0][vertex]);
  out.position = morphBlend(V(mesh.positions[t0][vertex]), V(mesh.positions[t1][vertex]), w.z);
  out.normal = safenormalize(morphBlend(V(mesh.normals[t0][vertex]), V(mesh.normals[t1][vertex]), w.z));
  return out;
}

// owl.tesc's edgeLevel for the rest positions a, b.
template <class T>
T cpu_edge_level(glm::vec<3, T> a, glm::vec<3, T> b, const TessSettings& s) {
  using V = glm::vec<3, T>;
  if (!s.eye_mask_rule) return tessLevel(T(1), T(s.max_level));
  T mask = T(0);
  const size_t eyes = std::min(s.eyes.size(), size_t(kOwlMaxEyes));
  for (size_t i = 0; i < eyes; ++i) {
    const EyeFrame& e = s.eyes[i];
    mask = glm::max(mask, eyeEdgeMask(a, b, V(e.centre), V(e.axis), V(e.up), T(e.radius), T(s.eye_expand)));
  }
  return tessLevel(mask, T(s.max_level));
}

// owl.tesc's levels of one patch: outer 0, 1, 2 (the edge opposite each corner), inner.
template <class T>
glm::vec<4, T> cpu_patch_levels(const MorphMesh& mesh, size_t triangle, const TessSettings& s) {
  using V = glm::vec<3, T>;
  const glm::uvec3 t = mesh.triangles[triangle];
  const V p0(mesh.positions[0][t.x]), p1(mesh.positions[0][t.y]), p2(mesh.positions[0][t.z]);
  const T o0 = cpu_edge_level(p1, p2, s), o1 = cpu_edge_level(p2, p0, s), o2 = cpu_edge_level(p0, p1, s);
  return {o0, o1, o2, glm::max(glm::max(o0, o1), o2)};
}

// owl.tese (and the geometry stage's pass-through) for one patch at one tessellation coordinate.
template <class T>
MorphedVertexT<T> cpu_evaluate(const MorphMesh& mesh, size_t triangle, glm::vec<3, T> b, const TessSettings& s) {
  using V = glm::vec<3, T>;
  const glm::uvec3 t = mesh.triangles[triangle];
  const T blend = T(s.morph_blend);
  const MorphedVertexT<T> c[3] = {cpu_vertex_stage(mesh, t.x, blend), cpu_vertex_stage(mesh, t.y, blend),
                                  cpu_vertex_stage(mesh, t.z, blend)};
  auto tessellate = [&](const V& p0, const V& p1, const V& p2, const V& n0, const V& n1, const V& n2) {
    switch (s.mode) {
      case TessMode::Flat: return flatTessellation(p0, p1, p2, b);
      case TessMode::Phong: return phongTessellation(p0, p1, p2, n0, n1, n2, b, T(s.phong_alpha));
      case TessMode::Blend: break;
    }
    return blendTessellation(p0, p1, p2, n0, n1, n2, b, T(s.phong_alpha), T(s.tess_blend));
  };
  const V rest_position = tessellate(c[0].rest_position, c[1].rest_position, c[2].rest_position, c[0].rest_normal,
                                     c[1].rest_normal, c[2].rest_normal);
  const V rest_normal = safenormalize(flatTessellation(c[0].rest_normal, c[1].rest_normal, c[2].rest_normal, b));
  const V position = tessellate(c[0].position, c[1].position, c[2].position, c[0].normal, c[1].normal, c[2].normal);
  const V normal = safenormalize(flatTessellation(c[0].normal, c[1].normal, c[2].normal, b));
  T offset = T(0);
  const size_t eyes = std::min(s.eyes.size(), size_t(kOwlMaxEyes));
  for (size_t i = 0; i < eyes; ++i) {
    const EyeFrame& e = s.eyes[i];
    const EyePattern& p = s.pattern;
    offset += eyeDisplacement(rest_position, V(e.centre), V(e.axis), V(e.up), T(e.radius), T(p.fuzz), T(p.gap),
                              T(p.thickness), T(p.warp), T(p.exponent), T(p.depth));
  }
  return {rest_position + offset * rest_normal, rest_normal, position + offset * normal, normal};
}

}  // namespace criminowl::owl
