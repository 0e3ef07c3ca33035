#include "harness/cli/render_command.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "harness/cli/commands.hpp"
#include "harness/cli/format.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/image_io.hpp"
#include "harness/io/limits.hpp"
#include "harness/io/obj_io.hpp"
#include "harness/owl/owl_mesh.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::cli {

namespace h = criminowl::harness;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// OUT_007.EXT for frame 7 of a turntable.
std::string turntable_path(const std::string& out, int index, int count) {
  const fs::path p(out);
  const int digits = std::max(3, int(std::to_string(std::max(count - 1, 0)).size()));
  std::ostringstream name;
  name << p.stem().string() << '_' << std::setw(digits) << std::setfill('0') << index << p.extension().string();
  return (p.parent_path() / name.str()).string();
}

}  // namespace

Scene resolve_scene(const SceneArgs& args) {
  Scene scene;
  try {
    scene.params = h::preset(args.preset);
  } catch (const h::ParamsError& e) {
    throw UsageError(std::string("--preset: ") + e.what());
  }
  if (!args.params.empty()) scene.params = h::load_params(args.params, scene.params);
  if (!args.tess.empty()) {
    try {
      scene.params.tess_mode = h::parse_tess_mode(args.tess);
    } catch (const h::ParamsError& e) {
      throw UsageError(std::string("--tess: ") + e.what());
    }
  }
  if (args.tess_blend >= 0) scene.params.tess_blend = args.tess_blend;

  h::RenderOptions& o = scene.options;
  o.env = args.env;
  if (args.texture == "live")
    o.texture = h::TextureSource::Live;
  else if (args.texture == "baked")
    o.texture = h::TextureSource::Baked;
  else
    throw UsageError("--texture: unknown source \"" + args.texture + "\" (expected live or baked)");
  if (args.wood_gradient == "analytic")
    o.wood_gradient = h::WoodGradient::Analytic;
  else if (args.wood_gradient == "taps")
    o.wood_gradient = h::WoodGradient::Taps;
  else
    throw UsageError("--wood-gradient: unknown gradient \"" + args.wood_gradient + "\" (expected analytic or taps)");
  if (args.aa == "analytic")
    o.aa = h::ShadingAa::Analytic;
  else if (args.aa == "none")
    o.aa = h::ShadingAa::None;
  else
    throw UsageError("--aa: unknown antialiasing \"" + args.aa + "\" (expected analytic or none)");
  if (args.ssaa < 1 || args.ssaa > h::kMaxSsaa)
    throw UsageError("--ssaa: " + std::to_string(args.ssaa) + " is outside [1, " + std::to_string(h::kMaxSsaa) +
                     "] (N x N shading samples per pixel)");
  o.ssaa = args.ssaa;
  if (args.layout != "dense" && args.layout != "sparse")
    throw UsageError("--layout: unknown layout \"" + args.layout + "\" (expected dense or sparse)");
  o.sparse = args.layout == "sparse";
  try {
    o.bake_format = h::parse_bake_format(args.bake_format);
  } catch (const h::BakeError& e) {
    throw UsageError(std::string("--bake-format: ") + e.what());
  }
  o.bake_res = args.bake_res;
  o.ao = !args.no_ao;
  o.ibl.prefilter_samples = args.prefilter_samples;
  o.ibl.lut_samples = args.lut_samples;
  o.ibl.face_size = args.ibl_face;
  o.ibl.lut_size = args.lut_size;
  // Six mips (roughness steps of 0.2) where the face has them: mip m is face >> m texels.
  o.ibl.prefilter_mips = std::min(6, int(std::log2(double(args.ibl_face))) + 1);
  o.ibl.irradiance_size = std::min(o.ibl.irradiance_size, args.ibl_face);
  o.ibl.irradiance_source_size = std::min(o.ibl.irradiance_source_size, args.ibl_face);
  // An unreadable environment file fails here, before the mesh and any GL work.
  if (o.env != "builtin" && o.env.rfind("uniform:", 0) != 0 && !fs::is_regular_file(o.env))
    throw UsageError("--env: " + o.env + " is not a file (expected builtin, uniform:R,G,B or an HDR/EXR file)");

  if (args.mesh.empty()) {
    h::OwlOptions owl;
    owl.triangles = args.triangles;
    owl.frames = args.frames;
    scene.mesh = h::generate_owl(owl);
    scene.mesh_source = "procedural owl (" + std::to_string(scene.mesh.triangles.size()) + " triangles, " +
                        std::to_string(scene.mesh.target_count()) + " targets)";
  } else {
    auto sequence = h::load_obj_sequence({args.mesh});
    scene.mesh = std::move(sequence.mesh);
    scene.mesh_source = args.mesh + " (" + std::to_string(sequence.files.size()) + " files, " +
                        std::to_string(scene.mesh.triangles.size()) +
                        " triangles; no eye frames: the eyes are not carved)";
  }
  const size_t targets = scene.mesh.target_count();
  if (args.frame >= 0) {
    if (!std::isfinite(args.frame) || args.frame > float(targets - 1))
      throw UsageError("--frame: " + fixed(args.frame, 3) + " is outside [0, " + std::to_string(targets - 1) +
                       "] (the mesh has " + std::to_string(targets) + " targets)");
    scene.frame = args.frame;
  } else if (args.time >= 0) {
    scene.frame = h::frame_at_time(args.time, targets);
  }
  return scene;
}

int render(const RenderArgs& args, std::ostream& out) {
  const std::string ext = lower_extension(args.out);
  if (ext != ".png" && ext != ".exr") throw UsageError("--out: " + args.out + " must end in .png or .exr");
  const fs::path parent = fs::path(args.out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw UsageError("--out: the directory " + parent.string() + " does not exist");
  if (fs::is_directory(args.out)) throw UsageError("--out: " + args.out + " is a directory");
  // The render limit (harness/io/limits.hpp) at one sample a pixel, before the scene is prepared;
  // the renderer checks it again with the samples the device grants --msaa.
  if (uint64_t(args.width) * uint64_t(args.height) > h::limits::kRenderSamples)
    throw UsageError("--width x --height: " + std::to_string(args.width) + " x " + std::to_string(args.height) +
                     " is more than the render limit of " + std::to_string(h::limits::kRenderSamples) + " samples");

  const auto mesh_start = Clock::now();
  Scene scene = resolve_scene(args.scene);
  const double mesh_seconds = seconds_since(mesh_start);

  auto& context = h::shared_headless_context();
  context.make_current();
  const h::ShaderLibrary library;
  h::OwlRenderer owl(library);
  owl.set_mesh(std::move(scene.mesh));
  owl.prepare(scene.options, scene.params, [](const std::string& line) { std::cerr << "render: " << line << '\n'; });

  const int count = std::max(1, args.turntable);
  h::AtomicFileSet frames;  // no half-written turntable, and an older one stays until this one is whole
  double draw = 0, write = 0;
  for (int i = 0; i < count; ++i) {
    h::RenderParams params = scene.params;
    if (args.turntable > 0) params.camera.azimuth += 360.0f * float(i) / float(count);
    const h::Image image = owl.render(params, scene.frame, args.width, args.height, args.msaa);
    draw += owl.times().draw + owl.times().readback;
    const std::string path = args.turntable > 0 ? turntable_path(args.out, i, count) : args.out;
    const auto write_start = Clock::now();
    h::AtomicFile& file = frames.add(path);
    if (ext == ".exr") {
      h::write_exr(file, image.width, image.height, 4, image.texels.data());
    } else {
      const auto display = h::display_encode(image);
      h::write_png(file, image.width, image.height, 3, display.data());
    }
    file.finish();
    write += seconds_since(write_start);
    if (args.turntable > 0)
      std::cerr << "render: " << (i + 1) << "/" << count << " " << path << " (draw " << fixed(owl.times().draw, 2)
                << " s)\n";
  }
  const auto commit_start = Clock::now();
  const std::vector<std::string> written = frames.commit();
  write += seconds_since(commit_start);

  const auto& t = owl.times();
  const bool baked = scene.options.texture == h::TextureSource::Baked;
  out << "render: "
      << (args.turntable > 0 ? std::to_string(count) + " frames " + written.front() + " .. " + written.back()
                             : written.front())
      << " (" << args.width << " x " << args.height << ", frame " << fixed(scene.frame, 2) << " of "
      << owl.mesh().target_count() << ", " << h::tess_mode_name(scene.params.tess_mode) << ", " << args.msaa
      << "x msaa, aa " << h::shading_aa_name(scene.options.aa)
      << (scene.options.ssaa > 1
              ? ", " + std::to_string(scene.options.ssaa) + "x" + std::to_string(scene.options.ssaa) + " ssaa"
              : std::string())
      << ") | " << context.renderer() << " | mesh " << fixed(mesh_seconds, 2) << " s, ibl " << fixed(t.ibl, 2)
      << " s, ao " << (scene.options.ao ? fixed(t.ao, 2) + " s" : "off") << ", bake "
      << (baked ? fixed(t.bake, 2) + " s" : "none (live)") << ", draw " << fixed(draw / count, 2) << " s"
      << (count > 1 ? " per frame" : "") << ", write " << fixed(write, 2) << " s | " << owl.describe_scene() << '\n';
  return exit_ok;
}

}  // namespace criminowl::cli
