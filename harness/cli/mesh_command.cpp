// `criminowl mesh` (see mesh_command.hpp).
#include "harness/cli/mesh_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "harness/cli/commands.hpp"
#include "harness/cli/format.hpp"
#include "harness/io/obj_io.hpp"
#include "harness/owl/owl_mesh.hpp"

namespace criminowl::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "mesh: writing 20/200 owl_0019.obj" on stderr about every tenth of the way, and at the end.
harness::ObjProgress progress_on_stderr(const char* verb) {
  return [verb](size_t done, size_t total, const std::string& path) {
    const size_t step = total >= 10 ? total / 10 : 1;
    if (done % step == 0 || done == total)
      std::cerr << "mesh: " << verb << ' ' << done << '/' << total << ' ' << path << std::endl;
  };
}

void print_counts(std::ostream& out, const harness::MorphMesh& mesh) {
  out << "frames: " << mesh.target_count() << '\n'
      << "vertices: " << mesh.vertex_count() << '\n'
      << "triangles: " << mesh.triangles.size() << '\n'
      << "eyes: " << mesh.eyes.size() << '\n';
}

}  // namespace

int mesh(const MeshArgs& args, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  if (!args.load.empty()) {
    const auto start = Clock::now();
    const auto sequence = harness::load_obj_sequence(args.load, progress_on_stderr("loaded"));
    const double load_s = seconds_since(start);
    print_counts(out, sequence.mesh);
    out << "normals: " << sequence.files.size() - sequence.computed_normal_frames << " frames from the files, "
        << sequence.computed_normal_frames << " computed\n"
        << "first: " << sequence.files.front() << '\n'
        << "last: " << sequence.files.back() << '\n'
        << "load: " << fixed(load_s, 3) << " s\n";
    return exit_ok;
  }
  if (args.out.empty())
    throw UsageError("mesh: expected --out DIR (write the owl) or --load FILES... (read a sequence)");
  if (args.frames < 1 || args.frames > 100000)
    throw UsageError("mesh: --frames " + std::to_string(args.frames) + ", expected 1 to 100000");
  if (args.triangles < 12) throw UsageError("mesh: --triangles " + std::to_string(args.triangles) + ", expected >= 12");

  // The directory first, so that an unwritable one fails before the owl is generated.
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec || !std::filesystem::is_directory(args.out))
    throw UsageError("mesh: cannot create directory " + args.out + (ec ? ": " + ec.message() : ": not a directory"));

  harness::OwlOptions options;
  options.frames = args.frames;
  options.triangles = args.triangles;
  auto start = Clock::now();
  const auto owl = harness::generate_owl(options);
  const double generate_s = seconds_since(start);
  start = Clock::now();
  const auto paths = harness::write_obj_sequence(owl, args.out, args.prefix, progress_on_stderr("wrote"));
  const double write_s = seconds_since(start);
  print_counts(out, owl);
  out << "first: " << paths.front() << '\n'
      << "last: " << paths.back() << '\n'
      << "generate: " << fixed(generate_s, 3) << " s\n"
      << "write: " << fixed(write_s, 3) << " s\n";
  return exit_ok;
}

}  // namespace criminowl::cli
