#include "harness/cli/figures_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "criminowl/color/linearToSrgb.hpp"
#include "criminowl/owl/owl_shade.hpp"
#include "criminowl/wood/wood.hpp"
#include "criminowl/wood/woodd.hpp"
#include "harness/cli/commands.hpp"
#include "harness/cli/figure_sheet.hpp"
#include "harness/cli/format.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/shader.hpp"
#include "harness/gpu/environment.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/image_io.hpp"
#include "harness/owl/owl_mesh.hpp"
#include "harness/owl/render.hpp"

namespace criminowl::cli {

namespace h = criminowl::harness;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
using dvec3 = glm::dvec3;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct FigureName {
  const char* file;  // without ".png"
  const char* short_name;
};
constexpr FigureName kFigures[] = {{"fig2_noise_layers", "fig2"},
                                   {"fig3_height_normal", "fig3"},
                                   {"fig4_poses", "fig4"},
                                   {"fig5_looks", "fig5"},
                                   {"tessellation", "tessellation"}};

constexpr int kMsaa = 4;  // `criminowl render`'s default
// The tessellation figure's owl: so coarse (12 N^2 triangles, N = 5) that the patches the eye mask
// subdivides cover most of the face, and flat and Phong interpolation of them visibly part: in the
// silhouette, in the carved rings, and in the wood, which follows the interpolated rest position.
constexpr int kTessTriangles = 300;
constexpr float kTessBlend = 0.5f;
// Its camera looks along the line from the owl's centre through the midpoint of its eyes, so the
// eyes sit in the middle of the frame, and comes this many eye radii beyond each eye's centre
// into the frame's width (the eye, its carved margin and the expanded mask that is subdivided).
constexpr float kTessEyeMargin = 1.7f;

std::vector<std::string> selected_figures(const std::vector<std::string>& only) {
  std::vector<std::string> names;
  for (const auto& wanted : only) {
    const auto known = std::find_if(std::begin(kFigures), std::end(kFigures), [&](const FigureName& f) {
      return wanted == f.file || wanted == f.short_name || wanted == std::string(f.file) + ".png";
    });
    if (known == std::end(kFigures)) {
      std::string list;
      for (const auto& f : kFigures) list += (list.empty() ? "" : ", ") + std::string(f.file);
      throw UsageError("--only: unknown figure \"" + wanted + "\" (expected " + list + ", or fig2 ... fig5 for short)");
    }
  }
  for (const auto& f : kFigures) {
    const bool wanted = only.empty() || std::any_of(only.begin(), only.end(), [&](const std::string& w) {
                          return w == f.file || w == f.short_name || w == std::string(f.file) + ".png";
                        });
    if (wanted) names.emplace_back(f.file);
  }
  return names;
}

// The output directory, checked before any work: DIR itself, or created in a parent that exists.
fs::path output_directory(const std::string& out) {
  if (out.empty()) throw UsageError("--out: no directory given");
  fs::path dir = fs::path(out).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "docs/figures/"
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError("--out: " + dir.string() + " exists and is not a directory");
  const fs::path parent = dir.parent_path();
  if (!fs::exists(dir, ec) && !parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError("--out: the directory " + parent.string() + " does not exist (figures creates only DIR itself)");
  return dir;
}

void check_tile(const char* option, int value) {
  if (value < kFigureTileMin || value > kFigureTileMax)
    throw UsageError(std::string(option) + ": " + std::to_string(value) + " is outside [" +
                     std::to_string(kFigureTileMin) + ", " + std::to_string(kFigureTileMax) + "]");
}

// An unreadable environment fails here, before any figure is made.
void check_environment(const std::string& env) {
  if (env == "builtin") return;
  if (env.rfind("uniform:", 0) == 0) {
    try {
      h::load_environment(env);
    } catch (const h::ImageError& e) {
      throw UsageError(std::string("--env: ") + e.what());
    }
    return;
  }
  if (!fs::is_regular_file(env))
    throw UsageError("--env: " + env + " is not a file (expected builtin, uniform:R,G,B or an HDR/EXR file)");
}

h::Image blank_tile(int width, int height) {
  h::Image image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.texels.assign(size_t(width) * size_t(height) * 3, 0.0f);
  return image;
}

void set_pixel(h::Image& image, int x, int y, glm::dvec3 value) {
  for (int c = 0; c < 3; ++c) image.at(x, y, c) = float(glm::clamp(value[c], 0.0, 1.0));
}

// ---- Figures 2 and 3: slices of the wood on the CPU ----------------------------------------------

// The slices' plane lies this far in front of the rest pose's centre (object units; the owl is 1
// tall). At the centre plane the veins, long streaks along y and the rarest layer, miss the window
// altogether; here every layer shows.
constexpr double kSliceDepth = 0.15;
// The normal map's bump is the preset's (shade.bump, object units of relief per unit of height)
// times this: the renderer's own relief is fine, and drawn at 1x the map is flat but for the chips.
constexpr double kNormalExaggeration = 10.0;

// A square window of a plane z = const through the rest pose's bounding box: its centre, the whole
// height (the owl is taller than wide) on a side, in the owl's object space, which is the wood's
// space (the renderer evaluates the wood at the rest position).
struct SliceWindow {
  dvec3 centre{0};
  double side = 1;

  // The centre of pixel (x, y) of an n x n tile, row 0 at the top (+y up).
  dvec3 point(int n, int x, int y) const {
    return {centre.x + ((x + 0.5) / n - 0.5) * side, centre.y + (0.5 - (y + 0.5) / n) * side, centre.z};
  }
};

SliceWindow rest_pose_window(const h::MorphMesh& mesh) {
  dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::vec3& p : mesh.positions[0]) {
    lo = glm::min(lo, dvec3(p));
    hi = glm::max(hi, dvec3(p));
  }
  const dvec3 centre = 0.5 * (lo + hi);
  return {dvec3(centre.x, centre.y, centre.z + kSliceDepth), std::max(hi.x - lo.x, hi.y - lo.y)};
}

// Runs f(x, y, p) over every pixel of an n x n slice, in order: one thread is enough, every layer
// of a 320^2 slice takes about a second in double.
void for_each_pixel(const SliceWindow& window, int n, const std::function<void(int, int, dvec3)>& f) {
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) f(x, y, window.point(n, x, y));
}

// Figure 2: each layer's value as grey (0 black, 1 white: the layer's blend weight, shown as data,
// not sRGB-encoded), then the composited albedo (linear, sRGB-encoded for display).
std::vector<Tile> noise_layer_tiles(const WoodParams& w, const SliceWindow& window, int n) {
  std::vector<Tile> tiles;
  for (const char* label : {"base colour (lightness)", "brush marks", "scratches", "veins", "chips", "final albedo"})
    tiles.push_back({blank_tile(n, n), label});
  for_each_pixel(window, n, [&](int x, int y, dvec3 p) {
    const double lightness = woodLightness(p, w);
    set_pixel(tiles[0].image, x, y, dvec3(lightness));
    set_pixel(tiles[1].image, x, y, dvec3(woodBrush(p, w, lightness)));
    set_pixel(tiles[2].image, x, y, dvec3(woodScratches(p, w)));
    set_pixel(tiles[3].image, x, y, dvec3(woodVeins(p, w)));
    set_pixel(tiles[4].image, x, y, dvec3(woodChips(p, w)));
    set_pixel(tiles[5].image, x, y, linearToSrgb(dvec3(wood(p, w))));
  });
  return tiles;
}

// Figure 3: the height wood(p).w as grey, stretched from the slice's lowest (black) to its highest
// (white), and the normal the renderer bumps a surface facing +z to with woodd's analytic gradient
// (owlBumpedNormal, glsl/criminowl/owl/owl_shade.glsl; the bump exaggerated), encoded n * 0.5 + 0.5.
std::vector<Tile> height_normal_tiles(const h::RenderParams& params, const SliceWindow& window, int n) {
  std::vector<double> heights(size_t(n) * size_t(n));
  Tile normals{blank_tile(n, n), "normal: bump x" + fixed(kNormalExaggeration, 0)};
  const dvec3 facing(0, 0, 1);
  const double bump = double(params.shade.bump) * kNormalExaggeration;
  for_each_pixel(window, n, [&](int x, int y, dvec3 p) {
    heights[size_t(y) * size_t(n) + size_t(x)] = wood(p, params.wood).w;
    const glm::dvec4 hg = woodd(p, params.wood);
    const dvec3 normal = owl::owlBumpedNormal(facing, facing, dvec3(hg.y, hg.z, hg.w), bump);
    set_pixel(normals.image, x, y, normal * 0.5 + 0.5);
  });
  const auto [lo, hi] = std::minmax_element(heights.begin(), heights.end());
  const double range = std::max(*hi - *lo, 1e-12);
  Tile height{blank_tile(n, n), "height: " + fixed(*lo, 2) + " .. " + fixed(*hi, 2)};
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      set_pixel(height.image, x, y, dvec3((heights[size_t(y) * size_t(n) + size_t(x)] - *lo) / range));
  return {std::move(height), std::move(normals)};
}

// ---- Figures 4, 5 and the tessellation: the owl renderer ------------------------------------------

// The morph target farthest from the rest pose (target 0): the largest root-mean-square distance
// of its vertices from theirs.
std::pair<int, double> farthest_target(const h::MorphMesh& mesh) {
  int best = 0;
  double best_rms = 0;
  for (size_t k = 1; k < mesh.positions.size(); ++k) {
    double sum = 0;
    for (size_t v = 0; v < mesh.positions[0].size(); ++v) {
      const dvec3 d = dvec3(mesh.positions[k][v]) - dvec3(mesh.positions[0][v]);
      sum += glm::dot(d, d);
    }
    const double rms = std::sqrt(sum / double(mesh.positions[0].size()));
    if (rms > best_rms) {
      best = int(k);
      best_rms = rms;
    }
  }
  return {best, best_rms};
}

// The orbit camera of `params` turned and moved in so that both eye discs of the renderer's mesh
// fill a width x height frame (unchanged when the mesh has no eye frames). The orbit's centre
// and fitting distance come from two cameras of the renderer: camera.eye = centre + fit d dir.
h::CameraParams eye_camera(const h::OwlRenderer& owl, h::RenderParams params, int width, int height) {
  const std::vector<EyeFrame>& eyes = owl.mesh().eyes;
  if (eyes.empty()) return params.camera;
  params.camera.distance = 1.0f;
  const glm::vec3 near_eye = owl.camera(params, width, height).eye;
  params.camera.distance = 2.0f;
  const glm::vec3 far_eye = owl.camera(params, width, height).eye;
  const glm::vec3 centre = 2.0f * near_eye - far_eye;
  const float fit = glm::length(near_eye - centre);

  glm::vec3 middle(0.0f);
  float half_width = 0.0f;
  for (const auto& e : eyes) middle += e.centre / float(eyes.size());
  for (const auto& e : eyes)
    half_width = std::max(half_width, glm::length(e.centre - middle) + kTessEyeMargin * e.radius);
  const glm::vec3 dir = glm::normalize(middle - centre);
  const float half_height = half_width * float(height) / float(width);
  const float tan_half_fov = std::tan(glm::radians(0.5f * params.camera.fov));
  h::CameraParams camera = params.camera;
  camera.azimuth = glm::degrees(std::atan2(dir.x, dir.z));
  camera.elevation = glm::degrees(std::asin(glm::clamp(dir.y, -1.0f, 1.0f)));
  camera.distance = (glm::length(middle - centre) + half_height / tan_half_fov) / fit;
  return camera;
}

// Where two renders differ: the largest channel difference of their display values, times
// kDifferenceGain, as grey (black: the same).
constexpr double kDifferenceGain = 4.0;
Tile difference_tile(const Tile& a, const Tile& b, std::string label) {
  Tile tile{blank_tile(a.image.width, a.image.height), std::move(label)};
  for (int y = 0; y < a.image.height; ++y)
    for (int x = 0; x < a.image.width; ++x) {
      double d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(double(a.image.at(x, y, c)) - double(b.image.at(x, y, c))));
      set_pixel(tile.image, x, y, dvec3(kDifferenceGain * d));
    }
  return tile;
}

class Studio {
 public:
  explicit Studio(const std::string& env) : context_(h::shared_headless_context()) {
    context_.make_current();
    owl_ = std::make_unique<h::OwlRenderer>(library_);
    options_.env = env;
  }
  std::string renderer() const { return context_.renderer(); }
  h::OwlRenderer& owl() { return *owl_; }

  Tile render(const h::RenderParams& params, float frame, int width, int height, std::string label) {
    owl_->prepare(options_, params);
    const h::Image hdr = owl_->render(params, frame, width, height, kMsaa);
    Tile tile{blank_tile(width, height), std::move(label)};
    tile.image.texels = h::display_encode(hdr);
    return tile;
  }

 private:
  h::GlContext& context_;
  h::ShaderLibrary library_;
  std::unique_ptr<h::OwlRenderer> owl_;
  h::RenderOptions options_;  // render's defaults: live wood, AO, 128-texel IBL
};

struct Figure {
  std::string title;
  std::vector<Tile> tiles;
  int columns;
  std::string note;  // for the progress line
};

std::string slice_note(int tiles, int n) {
  return std::to_string(tiles) + " slices of " + std::to_string(n) + " x " + std::to_string(n) +
         ", the C++ mirror in double";
}

std::string render_note(int renders, const FiguresArgs& args) {
  return std::to_string(renders) + " renders of " + std::to_string(args.width) + " x " + std::to_string(args.height) +
         ", " + std::to_string(kMsaa) + "x msaa";
}

// Everything a figure may need, made on first use.
class FigureMaker {
 public:
  explicit FigureMaker(const FiguresArgs& args) : args_(args) {}

  Figure make(const std::string& name) {
    if (name == "fig2_noise_layers") {
      return {"Figure 2. The noise layers of the albedo (z = " + fixed(window().centre.z, 2) + " slice, paper)",
              noise_layer_tiles(h::preset("paper").wood, window(), args_.slice), 3, slice_note(6, args_.slice)};
    }
    if (name == "fig3_height_normal") {
      return {"Figure 3. Height wood(p).w, normal from woodd",
              height_normal_tiles(h::preset("paper"), window(), args_.slice), 2, slice_note(2, args_.slice)};
    }
    if (name == "fig4_poses") return poses();
    if (name == "fig5_looks") return looks();
    return tessellation();
  }

  std::string renderer() const { return studio_ ? studio_->renderer() : "no GL (CPU figures only)"; }

 private:
  const h::MorphMesh& owl_mesh() {
    if (!owl_) owl_ = h::generate_owl();
    return *owl_;
  }
  const SliceWindow& window() {
    if (!window_) window_ = rest_pose_window(owl_mesh());
    return *window_;
  }
  // The renderer with the full owl (40368 triangles, 200 targets) as its mesh.
  Studio& studio_with_owl() {
    if (!studio_) studio_ = std::make_unique<Studio>(args_.env);
    if (!owl_in_studio_) {
      window();  // measured before the mesh moves into the renderer
      farthest_ = farthest_target(owl_mesh());
      studio_->owl().set_mesh(std::move(*owl_));
      owl_.reset();  // made again should a figure after the tessellation's need it
      owl_in_studio_ = true;
    }
    return *studio_;
  }

  Figure poses() {
    Studio& studio = studio_with_owl();
    const h::RenderParams params = h::preset("paper");
    const auto [frame, rms] = farthest_;
    std::vector<Tile> tiles;
    tiles.push_back(studio.render(params, 0.0f, args_.width, args_.height, "frame 0: the rest pose"));
    tiles.push_back(studio.render(params, float(frame), args_.width, args_.height,
                                  "frame " + std::to_string(frame) + ": the farthest, rms " + fixed(rms, 3)));
    return {"Figure 4. Two key poses of the animation (" + std::to_string(studio.owl().mesh().target_count()) +
                " morph targets)",
            std::move(tiles), 2,
            "frames 0 and " + std::to_string(frame) + " (largest rms displacement), " + render_note(2, args_)};
  }

  Figure looks() {
    Studio& studio = studio_with_owl();
    std::vector<Tile> tiles;
    for (const auto& name : h::preset_names())
      tiles.push_back(studio.render(h::preset(name), 0.0f, args_.width, args_.height, name));
    const int count = int(tiles.size());
    return {"Figure 5. The looks of the presets: parameters alone, the same shaders", std::move(tiles), 3,
            render_note(count, args_)};
  }

  Figure tessellation() {
    if (!studio_) studio_ = std::make_unique<Studio>(args_.env);
    h::OwlOptions coarse;
    coarse.triangles = kTessTriangles;
    coarse.frames = 1;
    studio_->owl().set_mesh(h::generate_owl(coarse));
    owl_in_studio_ = false;
    h::RenderParams params = h::preset("paper");
    params.camera = eye_camera(studio_->owl(), params, args_.width, args_.height);
    std::vector<Tile> tiles;
    params.tess_mode = h::TessMode::Flat;
    tiles.push_back(studio_->render(params, 0.0f, args_.width, args_.height, "flat"));
    params.tess_mode = h::TessMode::Phong;
    tiles.push_back(
        studio_->render(params, 0.0f, args_.width, args_.height, "Phong (alpha " + fixed(params.phong_alpha, 2) + ")"));
    params.tess_mode = h::TessMode::Blend;
    params.tess_blend = kTessBlend;
    tiles.push_back(
        studio_->render(params, 0.0f, args_.width, args_.height, "blend " + fixed(kTessBlend, 2) + " (flat to Phong)"));
    tiles.push_back(difference_tile(tiles[0], tiles[1], "|flat - Phong| x" + fixed(kDifferenceGain, 0)));
    return {"Tessellation of the eyes: " + std::to_string(studio_->owl().mesh().triangles.size()) +
                " triangles, level " + fixed(params.max_level, 0),
            std::move(tiles), 2, render_note(3, args_) + " and their difference"};
  }

  const FiguresArgs& args_;
  std::optional<h::MorphMesh> owl_;
  std::optional<SliceWindow> window_;
  std::unique_ptr<Studio> studio_;
  bool owl_in_studio_ = false;
  std::pair<int, double> farthest_{0, 0.0};
};

}  // namespace

int figures(const FiguresArgs& args, std::ostream& out) {
  const auto start = Clock::now();
  const fs::path dir = output_directory(args.out);
  check_tile("--width", args.width);
  check_tile("--height", args.height);
  check_tile("--slice", args.slice);
  check_environment(args.env);
  const std::vector<std::string> names = selected_figures(args.only);

  // The temporaries are made now, so an unwritable directory fails before any work; a failure
  // later removes them, and DIR too when this run created it.
  std::error_code ec;
  const bool created = !fs::exists(dir, ec);
  if (created && !fs::create_directory(dir, ec))
    throw UsageError("--out: cannot create " + dir.string() + ": " + ec.message());
  try {
    h::AtomicFileSet files;
    std::vector<h::AtomicFile*> pending;
    for (const auto& name : names) pending.push_back(&files.add((dir / (name + ".png")).string()));
    FigureMaker maker(args);
    std::vector<std::pair<int, int>> sizes;
    for (size_t i = 0; i < names.size(); ++i) {
      const auto figure_start = Clock::now();
      const Figure figure = maker.make(names[i]);
      const h::Image sheet = compose_sheet(figure.title, figure.tiles, figure.columns);
      h::write_png(*pending[i], sheet.width, sheet.height, 3, sheet.texels.data());
      pending[i]->finish();
      sizes.emplace_back(sheet.width, sheet.height);
      std::cerr << "figures: " << names[i] << ".png: " << figure.note << ", " << fixed(seconds_since(figure_start), 2)
                << " s\n";
    }
    const std::vector<std::string> written = files.commit();
    out << "figures: " << written.size() << " files in " << dir.string() << " | " << maker.renderer() << " | "
        << fixed(seconds_since(start), 1) << " s\n";
    for (size_t i = 0; i < written.size(); ++i)
      out << "  " << written[i] << "  " << sizes[i].first << " x " << sizes[i].second << "  "
          << fixed(double(fs::file_size(written[i])) / 1024.0, 1) << " KiB\n";
  } catch (...) {
    if (created) fs::remove(dir, ec);  // empty: the set took its temporaries with it
    throw;
  }
  return exit_ok;
}

}  // namespace criminowl::cli
