// Fuzz target obj: one OBJ file through parse_obj (harness/io/obj_io.hpp), what read_obj does
// once the file is read. A frame it accepts must be a well-formed mesh (mesh_problem empty: indices
// in range, finite positions, unit normals) with one source line per triangle.
//
// Input: the OBJ text. Documented errors: ObjError, naming the source.
#pragma once

#include <string>

#include "harness/io/mesh.hpp"
#include "harness/io/obj_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

inline int fuzz_obj(const uint8_t* data, size_t size) {
  constexpr const char* kSource = "fuzz.obj";
  try {
    const harness::ObjFrame frame = harness::parse_obj(as_text(data, size), kSource);
    require(frame.triangle_lines.size() == frame.triangles.size(), "parse_obj: a line per triangle");
    for (const auto& eye : frame.eyes) require(eye.radius > 0, "parse_obj: an eye of radius <= 0");
    harness::MorphMesh mesh;
    mesh.positions = {frame.positions};
    mesh.normals = {frame.normals};
    mesh.triangles = frame.triangles;
    const std::string problem = harness::mesh_problem(mesh);
    require(problem.empty(), "parse_obj accepted a broken mesh: " + problem);
  } catch (const harness::ObjError& e) {
    require_names(e.what(), kSource);
  }
  return 0;
}

}  // namespace criminowl::fuzz
