// Fuzz target obj_sequence: an OBJ sequence through load_obj_sequence (harness/io/obj_io.hpp),
// as `mesh --load` and `render --mesh` read one: the files of a pattern in natural order, read in
// parallel, checked frame against frame.
//
// Input: the frames' OBJ texts, separated by lines "#---" (a comment to OBJ, so that every seed of
// the obj target is a one-frame sequence too), written as frame_0.obj ... frame_<n-1>.obj to a
// scratch directory and loaded by the pattern frame_*.obj. Documented errors: ObjError, naming a
// file of the sequence.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/io/mesh.hpp"
#include "harness/io/obj_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

inline int fuzz_obj_sequence(const uint8_t* data, size_t size) {
  constexpr size_t kMaxFrames = 12;  // past 10, natural order matters (frame_10 after frame_9)
  std::vector<std::string> frames(1);
  for (const auto& line : split(as_text(data, size), "\n")) {
    if (line == "#---" || line == "#---\r") {
      if (frames.size() == kMaxFrames) return 0;
      frames.emplace_back();
    } else {
      frames.back() += line + "\n";
    }
  }
  const std::filesystem::path dir = scratch_dir() / "obj_sequence";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (size_t k = 0; k < frames.size(); ++k) write_file(dir / ("frame_" + std::to_string(k) + ".obj"), frames[k]);
  try {
    const harness::ObjSequence sequence = harness::load_obj_sequence({(dir / "frame_*.obj").string()});
    require(sequence.files.size() == frames.size(), "load_obj_sequence: a file per frame");
    require(sequence.mesh.target_count() == frames.size(), "load_obj_sequence: a target per frame");
    for (size_t k = 0; k < frames.size(); ++k)
      require(sequence.files[k] == (dir / ("frame_" + std::to_string(k) + ".obj")).string(),
              "load_obj_sequence: the files out of natural order");
    const std::string problem = harness::mesh_problem(sequence.mesh);
    require(problem.empty(), "load_obj_sequence accepted a broken mesh: " + problem);
  } catch (const harness::ObjError& e) {
    require_names(e.what(), (dir / "frame_").string());
  }
  return 0;
}

}  // namespace criminowl::fuzz
