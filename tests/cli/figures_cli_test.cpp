// `criminowl figures` as a user runs it: every figure a PNG of the size its layout gives, each tile
// where the layout puts it, the tiles differing where the figure's point is that they differ, and
// bad requests refused with exit code 2 before anything is written, or undone when they fail late.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "harness/cli/figure_sheet.hpp"
#include "harness/io/image_io.hpp"
#include "harness/owl/render_params.hpp"
#include "tests/support/cli_support.hpp"
#include "tests/support/gl_skip.hpp"

using namespace criminowl::test;
using Catch::Matchers::Contains;
namespace cli = criminowl::cli;
namespace h = criminowl::harness;

namespace {

// Small tiles: the command's plumbing and the figures' structure, not their looks, are under test.
constexpr int kWidth = 96, kHeight = 72, kSlice = 64;
const std::string kSmall = "figures --width 96 --height 72 --slice 64 ";

// A PNG holds 8 bits: one step of it.
constexpr double kStep = 1.0 / 255.0;
// A layer of the wood whose slice spans less than this (of [0, 1]) would be a constant tile: each
// layer reaches from 0 (absent) to at least its strength where it is present (scratches: 0.5).
constexpr double kLayerMinRange = 0.25;
// Two figures' tiles that show different things (layers, poses, presets) differ on average by at
// least this much per channel; identical tiles would differ by 0.
constexpr double kDistinctMeanDiff = 4.0 * kStep;
// Flat against Phong tessellation of the coarse owl: the fraction of pixels where some channel
// differs by more than two 8-bit steps (beyond the tone map's rounding). Measured 0.31 at 96 x 72
// (0.33 at the default 480 x 360), and about 0.2 for the blend against either; the figure's
// camera frames the eyes, where alone the modes part, so a camera that missed them, or a mode
// that was not applied, falls far below.
constexpr double kTessVisibleDiff = 2.0 * kStep;
constexpr double kTessMinChangedFraction = 0.1;
constexpr double kTessBlendMinChangedFraction = 0.05;

struct Sheet {
  h::Image image;
  cli::SheetLayout layout;

  // Tile i's RGB values, row by row.
  std::vector<float> tile(int i) const {
    std::vector<float> values;
    for (int y = 0; y < layout.tile_height; ++y)
      for (int x = 0; x < layout.tile_width; ++x)
        for (int c = 0; c < 3; ++c) values.push_back(image.at(layout.tile_x(i) + x, layout.tile_y(i) + y, c));
    return values;
  }
};

Sheet read_sheet(const fs::path& file, int tile_width, int tile_height, int tiles, int columns) {
  Sheet sheet{h::read_image(file.string()), cli::sheet_layout(tile_width, tile_height, tiles, columns)};
  INFO(file.filename().string());
  CHECK(sheet.image.width == sheet.layout.width);
  CHECK(sheet.image.height == sheet.layout.height);
  REQUIRE(sheet.image.channels == 3);
  REQUIRE(sheet.image.width >= sheet.layout.width);
  REQUIRE(sheet.image.height >= sheet.layout.height);
  return sheet;
}

double range(const std::vector<float>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return double(*hi) - double(*lo);
}

double mean_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::fabs(double(a[i]) - double(b[i]));
  return sum / double(a.size());
}

// The fraction of pixels where some channel differs by more than `threshold`.
double changed_fraction(const std::vector<float>& a, const std::vector<float>& b, double threshold) {
  size_t changed = 0;
  for (size_t p = 0; p < a.size(); p += 3) {
    double d = 0;
    for (size_t c = 0; c < 3; ++c) d = std::max(d, std::fabs(double(a[p + c]) - double(b[p + c])));
    changed += d > threshold;
  }
  return double(changed) / double(a.size() / 3);
}

// The sheet's paper where the layout leaves it (the left gutter, the gutter below each tile row's
// captions) is untouched, and each caption strip holds some ink: the tiles are where the layout
// says, and each is labelled.
void check_layout(const Sheet& s) {
  const auto& l = s.layout;
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.gutter; ++x) REQUIRE(s.image.at(x, y, 0) == 1.0f);
  for (int i = 0; i < l.tiles; ++i) {
    INFO("tile " << i);
    const int below = l.tile_y(i) + l.tile_height + l.caption;  // the gutter under the caption
    for (int y = below; y < below + l.gutter; ++y)
      for (int x = l.tile_x(i); x < l.tile_x(i) + l.tile_width; ++x) REQUIRE(s.image.at(x, y, 1) == 1.0f);
    float darkest = 1.0f;
    for (int y = l.caption_y(i); y < l.tile_y(i) + l.tile_height + l.caption; ++y)
      for (int x = l.tile_x(i); x < l.tile_x(i) + l.tile_width; ++x) darkest = std::min(darkest, s.image.at(x, y, 0));
    CHECK(darkest < 0.5f);
  }
}

void check_all_distinct(const Sheet& s, const std::vector<int>& tiles) {
  for (size_t a = 0; a < tiles.size(); ++a)
    for (size_t b = a + 1; b < tiles.size(); ++b) {
      INFO("tiles " << tiles[a] << " and " << tiles[b]);
      CHECK(mean_abs_diff(s.tile(tiles[a]), s.tile(tiles[b])) > kDistinctMeanDiff);
    }
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

const std::set<std::string> kAllFigures = {"fig2_noise_layers.png", "fig3_height_normal.png", "fig4_poses.png",
                                           "fig5_looks.png", "tessellation.png"};

}  // namespace

TEST_CASE("figures cli: every figure is a PNG of its layout, its tiles differing where they must",
          "[cli][figures][gpu]") {
  if (!gl_context_or_skip()) return;
  Scratch dir;
  const auto run = run_cli(dir, kSmall + "--out figs");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK(dir.files() == std::set<std::string>{"figs"});
  CHECK(files_in(dir.work / "figs") == kAllFigures);  // and no temporary left beside them
  CHECK_THAT(run.out, Contains("figures: 5 files in figs | "));
  for (const auto& name : kAllFigures) {
    CHECK_THAT(run.out, Contains("figs/" + name));
    CHECK_THAT(run.err, Contains("figures: " + name + ": "));
  }
  const fs::path figs = dir.work / "figs";

  // Figure 2: six layers, none constant, no two alike (the albedo is a blend of the others).
  const Sheet layers = read_sheet(figs / "fig2_noise_layers.png", kSlice, kSlice, 6, 3);
  check_layout(layers);
  for (int i = 0; i < 6; ++i) {
    INFO("layer tile " << i);
    CHECK(range(layers.tile(i)) > kLayerMinRange);
  }
  check_all_distinct(layers, {0, 1, 2, 3, 4, 5});

  // Figure 3: the height stretched over [0, 1]; the normal map tilts both ways and faces +z.
  const Sheet relief = read_sheet(figs / "fig3_height_normal.png", kSlice, kSlice, 2, 2);
  check_layout(relief);
  CHECK(range(relief.tile(0)) > 1.0 - kStep);
  const std::vector<float> normals = relief.tile(1);
  std::vector<float> channel[3];
  for (size_t i = 0; i < normals.size(); ++i) channel[i % 3].push_back(normals[i]);
  CHECK(range(channel[0]) > kLayerMinRange);                                      // n.x
  CHECK(range(channel[1]) > kLayerMinRange);                                      // n.y
  CHECK(*std::min_element(channel[2].begin(), channel[2].end()) >= 0.5 - kStep);  // n.z >= 0

  // Figure 4: two poses; Figure 5: one look per preset, all distinct.
  const Sheet poses = read_sheet(figs / "fig4_poses.png", kWidth, kHeight, 2, 2);
  check_layout(poses);
  check_all_distinct(poses, {0, 1});
  const int presets = int(h::preset_names().size());
  const Sheet looks = read_sheet(figs / "fig5_looks.png", kWidth, kHeight, presets, 3);
  check_layout(looks);
  std::vector<int> all;
  for (int i = 0; i < presets; ++i) all.push_back(i);
  check_all_distinct(looks, all);

  // Tessellation: flat, Phong, blend and |flat - Phong|. Flat and Phong part visibly; the blend
  // is neither; the difference tile is black only where they agree.
  const Sheet tess = read_sheet(figs / "tessellation.png", kWidth, kHeight, 4, 2);
  check_layout(tess);
  const double changed = changed_fraction(tess.tile(0), tess.tile(1), kTessVisibleDiff);
  INFO("flat against Phong: " << changed << " of the pixels changed");
  CHECK(changed > kTessMinChangedFraction);
  CHECK(changed_fraction(tess.tile(2), tess.tile(0), kTessVisibleDiff) > kTessBlendMinChangedFraction);
  CHECK(changed_fraction(tess.tile(2), tess.tile(1), kTessVisibleDiff) > kTessBlendMinChangedFraction);
  const std::vector<float> difference = tess.tile(3);
  CHECK(*std::max_element(difference.begin(), difference.end()) > 0.5f);
  CHECK(*std::min_element(difference.begin(), difference.end()) == 0.0f);
}

TEST_CASE("figures cli: --only writes just the named figures; the wood slices need no GL", "[cli][figures]") {
  Scratch dir;
  const auto run = run_cli(dir, "figures --slice 40 --only fig3,fig2_noise_layers.png --out figs/");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK(files_in(dir.work / "figs") == std::set<std::string>{"fig2_noise_layers.png", "fig3_height_normal.png"});
  CHECK_THAT(run.out, Contains("figures: 2 files in figs | no GL (CPU figures only) | "));
  CHECK_THAT(run.err, Contains("the C++ mirror in double"));
  read_sheet(dir.work / "figs" / "fig2_noise_layers.png", 40, 40, 6, 3);
  read_sheet(dir.work / "figs" / "fig3_height_normal.png", 40, 40, 2, 2);

  // Again into the same directory: the files are replaced whole, nothing else appears.
  const auto again = run_cli(dir, "figures --slice 48 --only fig2 --out figs");
  REQUIRE(again.code == 0);
  CHECK(files_in(dir.work / "figs") == std::set<std::string>{"fig2_noise_layers.png", "fig3_height_normal.png"});
  read_sheet(dir.work / "figs" / "fig2_noise_layers.png", 48, 48, 6, 3);
}

TEST_CASE("figures cli: bad options exit 2 naming the option and write nothing", "[cli][figures]") {
  Scratch dir;
  dir.write("taken", "a file");
  fs::create_directory(dir.work / "old");
  dir.write("old/fig2_noise_layers.png", "the old figure");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"figures", "--out is required"},
      {"figures --out taken", "--out: taken exists and is not a directory"},
      {"figures --out nowhere/figs", "--out: the directory nowhere does not exist"},
      {"figures --out figs --width 8", "--width"},
      {"figures --out figs --height 4096", "--height"},
      {"figures --out figs --slice 0", "--slice"},
      {"figures --out figs --width wide", "--width"},
      {"figures --out figs --only fig9", "--only: unknown figure \"fig9\" (expected fig2_noise_layers, "},
      {"figures --out figs --env nope.exr", "--env: nope.exr is not a file"},
      {"figures --out figs --env uniform:1,-1,1", "--env: "},
      {"figures --out old --only tessellation --env nope.exr", "--env: nope.exr is not a file"},
  };
  for (const auto& [args, message] : cases) {
    const auto run = run_cli(dir, args);
    INFO(args << "\n" << run.err);
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Contains("criminowl: error:"));
    CHECK_THAT(run.err, Contains(message));
    CHECK(dir.files() == std::set<std::string>{"taken", "old"});
    CHECK(files_in(dir.work / "old") == std::set<std::string>{"fig2_noise_layers.png"});
    CHECK(contents(dir.work / "old" / "fig2_noise_layers.png") == "the old figure");
  }
}

TEST_CASE("figures cli: a failure after figures were made leaves neither them nor the directory",
          "[cli][figures][gpu]") {
  if (!gl_context_or_skip()) return;
  Scratch dir;
  // A file that is there but is no image: it passes the option check and fails when the renderer
  // loads it, after figure 2 was made and written to its temporary.
  dir.write("broken.hdr", "not an image");
  const auto run = run_cli(dir, kSmall + "--only fig2,fig4 --env broken.hdr --out figs");
  INFO(run.out << run.err);
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Contains("broken.hdr"));
  CHECK_THAT(run.err, Contains("figures: fig2_noise_layers.png: "));  // it was made
  CHECK(dir.files() == std::set<std::string>{"broken.hdr"});

  // Into a directory that exists: it stays, as it was.
  fs::create_directory(dir.work / "old");
  dir.write("old/fig2_noise_layers.png", "the old figure");
  const auto into_old = run_cli(dir, kSmall + "--only fig2,fig4 --env broken.hdr --out old");
  CHECK(into_old.code == 2);
  CHECK(files_in(dir.work / "old") == std::set<std::string>{"fig2_noise_layers.png"});
  CHECK(contents(dir.work / "old" / "fig2_noise_layers.png") == "the old figure");
}
