// `criminowl bake`: bakes the owl's wood into 3D textures (dense or sparse), reports memory, time
// and the error against live evaluation at points on the owl's surface, optionally bakes the
// per-vertex ambient occlusion, and can write the volume for inspection.
#pragma once

#include <iosfwd>
#include <string>

namespace criminowl::cli {

struct BakeArgs {
  int resolution = 64;
  std::string format = "rgba16f";
  std::string layout = "dense";
  std::string method = "slices";
  std::string out;        // no files when empty
  std::string mesh;       // empty: the procedural owl
  int triangles = 40000;  // the procedural owl's budget
  int points = 20000;     // surface points of the accuracy measurement
  bool no_gradient = false;
  bool ao = false;
  int ao_directions = 128;
  int ao_map = 512;
};

int bake(const BakeArgs& args, std::ostream& out);

}  // namespace criminowl::cli
