// criminowl CLI: `criminowl mesh`, the procedural owl and OBJ sequences.
//
//   criminowl mesh --frames N --out DIR [--triangles T] [--prefix owl]
//       generates the owl with N morph targets (default 200) and about T triangles (default 40000)
//       and writes DIR/owl_0000.obj ... (all files or none); prints the counts and times.
//   criminowl mesh --load FILE_OR_PATTERN...
//       loads and validates a sequence (each pattern's matches in natural order, the arguments in
//       the order given) and prints the frame, vertex and triangle counts.
// Progress of long writes and loads goes to stderr. Any error exits 2 with the message naming the
// file, the line and what was expected (harness/io/obj_io.hpp).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace criminowl::cli {

struct MeshArgs {
  int frames = 200;
  int triangles = 40000;
  std::string out;  // write here when given
  std::string prefix = "owl";
  std::vector<std::string> load;  // read these when given
};

// Runs `mesh`; returns the exit code, throws on errors (main reports them, exit 2).
int mesh(const MeshArgs& args, std::ostream& out);

}  // namespace criminowl::cli
