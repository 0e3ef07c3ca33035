// The owl's per-vertex ambient occlusion, GL-free: the settings, the fixed set of directions and
// the bounding sphere and offset that both estimators share: the GPU's depth maps
// (harness/gpu/ao.hpp, glsl/programs/ao/) and the CPU's ray casting (cpu_reference/ao.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "criminowl/scalar.hpp"

namespace criminowl::owl {

struct AoSettings {
  int directions = 128;  // over the whole sphere; about half face any vertex
  int map_size = 512;    // depth-map texels per side
};

// `count` directions spread evenly over the unit sphere (a Fibonacci spiral), deterministic.
inline std::vector<glm::vec3> ao_directions(int count) {
  std::vector<glm::vec3> directions;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    directions.emplace_back(float(r * std::cos(golden * i)), float(z), float(r * std::sin(golden * i)));
  }
  return directions;
}

// The depth maps frame the mesh's bounding sphere: the bounding box's centre and the farthest
// vertex from it, grown by 1% so that no vertex sits on a clipping plane.
struct AoSphere {
  glm::vec3 centre{0};
  float radius = 1;
};
inline AoSphere ao_bounding_sphere(const std::vector<glm::vec3>& positions) {
  AoSphere s;
  if (positions.empty()) return s;
  glm::vec3 lo = positions.front(), hi = positions.front();
  for (const auto& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  s.centre = 0.5f * (lo + hi);
  float r = 0;
  for (const auto& p : positions) r = std::max(r, glm::length(p - s.centre));
  s.radius = std::max(r, 1e-6f) * 1.01f;
  return s;
}

// The offsets both estimators use against self-shadowing, from the mesh's bounding-sphere radius
// and the map's resolution: the vertex moves 1.5 map texels along its normal, and the depth test
// allows one texel.
inline float ao_normal_offset(float radius, int map_size) { return 1.5f * 2.0f * radius / float(map_size); }

}  // namespace criminowl::owl
