// MorphMesh: an indexed triangle mesh with morph targets (animation frames) sharing one topology,
// GL-free. Target 0 is the rest pose: its positions and normals are the ones the pipeline uses for
// texture lookup and the eye pattern, so textures stay fixed to the surface while the mesh moves.
// Its GPU layout is criminowl/geometry/morphLayout.hpp; harness/io/mesh.hpp validates it.
#pragma once

#include <cstddef>
#include <vector>

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/EyeFrame.hpp"

namespace criminowl::owl {

struct MorphMesh {
  std::vector<glm::uvec3> triangles;              // vertex indices, counter-clockwise seen from outside
  std::vector<std::vector<glm::vec3>> positions;  // [target][vertex]
  std::vector<std::vector<glm::vec3>> normals;    // [target][vertex], unit length
  std::vector<EyeFrame> eyes;                     // the rest pose's eye discs; empty when unknown

  size_t vertex_count() const { return positions.empty() ? 0 : positions.front().size(); }
  size_t target_count() const { return positions.size(); }
};

}  // namespace criminowl::owl
