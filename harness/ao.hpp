// Baked ambient occlusion per vertex of the owl's rest pose (the paper's wish list): for each of
// a fixed set of directions over the sphere, the mesh's depth map seen from that direction, then
// each vertex facing it tests whether it is the first surface the sky sees (glsl/owl/ao_*).
// AO = cosine-weighted visible fraction of the vertex's hemisphere, in [0, 1], 1 unoccluded.
// cpu_reference/ao.hpp computes the same estimator by ray casting.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace criminowl::harness {

struct AoSettings {
  int directions = 128;  // over the whole sphere; about half face any vertex
  int map_size = 512;    // depth-map texels per side
};

struct AoResult {
  std::vector<float> ao;  // per vertex
  double seconds = 0;     // glFinish-bracketed wall clock of all passes
  AoSettings settings;
};

// `count` directions spread evenly over the unit sphere (a Fibonacci spiral), deterministic.
std::vector<glm::vec3> ao_directions(int count);

// The depth maps frame the mesh's bounding sphere: the bounding box's centre and the farthest
// vertex from it, grown by 1% so that no vertex sits on a clipping plane.
struct AoSphere {
  glm::vec3 centre{0};
  float radius = 1;
};
AoSphere ao_bounding_sphere(const std::vector<glm::vec3>& positions);

// The offsets both estimators use against self-shadowing, from the mesh's bounding-sphere radius
// and the map's resolution: the vertex moves 1.5 map texels along its normal, and the depth test
// allows one texel.
float ao_normal_offset(float radius, int map_size);

// Needs a current GL 4.5 context. Throws std::invalid_argument on bad settings or an index out of
// range, naming it.
AoResult bake_vertex_ao(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                        const std::vector<glm::uvec3>& triangles, const AoSettings& settings = {});

}  // namespace criminowl::harness
