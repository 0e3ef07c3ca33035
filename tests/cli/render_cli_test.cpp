// `criminowl render` as a user runs it: the summary line, PNG and EXR output, a turntable, and bad
// requests refused with exit code 2 before anything is written.
#include <catch2/catch.hpp>

#include <cmath>

#include "harness/io/image_io.hpp"
#include "tests/support/cli_support.hpp"
#include "tests/support/gl_skip.hpp"

using namespace criminowl::test;
using Catch::Matchers::Contains;

namespace {
// A small owl, small IBL and AO: the command's plumbing, not the look, is under test here.
const std::string kSmall =
    "render --width 96 --height 54 --triangles 2000 --targets 3 --ibl-face 32 --ibl-samples 64 --lut-size 32 "
    "--lut-samples 512 ";
}  // namespace

TEST_CASE("render cli: a PNG with the summary line naming renderer stages and file", "[cli][render][gpu]") {
  if (!gl_context_or_skip()) return;
  Scratch dir;
  const auto run = run_cli(dir, kSmall + "--out owl.png --frame 1.5 --preset dark-walnut");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("render: owl.png (96 x 54, frame 1.50 of 3, phong, 4x msaa, aa analytic) | llvmpipe"));
  CHECK_THAT(run.out, Contains("ibl "));
  CHECK_THAT(run.out, Contains("ao "));
  CHECK_THAT(run.out, Contains("bake none (live)"));
  CHECK_THAT(run.out, Contains("draw "));
  CHECK(dir.files() == std::set<std::string>{"owl.png"});
  const auto image = criminowl::harness::read_image((dir.work / "owl.png").string());
  CHECK(image.width == 96);
  CHECK(image.height == 54);
  CHECK(image.channels == 3);
}

TEST_CASE("render cli: EXR is linear, finite, with the owl's coverage in alpha", "[cli][render][gpu]") {
  if (!gl_context_or_skip()) return;
  Scratch dir;
  const auto run = run_cli(
      dir, kSmall + "--out owl.exr --texture baked --bake-res 24 --layout sparse --tess blend --tess-blend 0.5");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("blend"));
  CHECK_THAT(run.out, Contains("baked 24^3 rgba16f sparse"));
  const auto image = criminowl::harness::read_image((dir.work / "owl.exr").string());
  REQUIRE(image.channels == 4);
  double covered = 0;
  for (size_t i = 0; i < image.texels.size(); ++i) {
    REQUIRE(std::isfinite(image.texels[i]));
    REQUIRE(image.texels[i] >= 0.0f);
    if (i % 4 == 3) covered += image.texels[i];
  }
  covered /= 96.0 * 54.0;
  CHECK(covered > 0.1);
  CHECK(covered < 0.44);
}

TEST_CASE("render cli: a turntable writes numbered frames", "[cli][render][gpu]") {
  if (!gl_context_or_skip()) return;
  Scratch dir;
  const auto run = run_cli(dir, kSmall + "--out spin.png --turntable 3 --no-ao --time 0.05");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK(dir.files() == std::set<std::string>{"spin_000.png", "spin_001.png", "spin_002.png"});
  CHECK_THAT(run.out, Contains("3 frames spin_000.png .. spin_002.png"));
  CHECK_THAT(run.out, Contains("ao off"));
}

TEST_CASE("render cli: --aa and --ssaa choose the shading's antialiasing and samples", "[cli][render][gpu]") {
  if (!gl_context_or_skip()) return;
  Scratch dir;
  const auto plain = run_cli(dir, kSmall + "--out plain.png --no-ao --aa none --ssaa 2");
  INFO(plain.out << plain.err);
  REQUIRE(plain.code == 0);
  CHECK_THAT(plain.out, Contains("aa none, 2x2 ssaa"));
  const auto filtered = run_cli(dir, kSmall + "--out filtered.png --no-ao");
  REQUIRE(filtered.code == 0);
  CHECK_THAT(filtered.out, Contains("aa analytic)"));  // the default, one sample
  CHECK(dir.files() == std::set<std::string>{"plain.png", "filtered.png"});
}

TEST_CASE("render cli: bad requests exit 2 naming the problem and write nothing", "[cli][render]") {
  Scratch dir;
  dir.write("bad.json", "{\"shade\": {\"roughnes\": 0.5}}");
  dir.write("broken.json", "{\"shade\": ");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--out owl.jpg", "must end in .png or .exr"},
      {"--out nowhere/owl.png", "does not exist"},
      {"--frame 7", "--frame: 7.000 is outside [0, 2]"},
      {"--frame 1 --time 2", "excludes"},
      {"--texture painted", "--texture: unknown source \"painted\""},
      {"--wood-gradient sobel", "--wood-gradient: unknown gradient \"sobel\" (expected analytic or taps)"},
      {"--aa fxaa", "--aa: unknown antialiasing \"fxaa\" (expected analytic or none)"},
      {"--ssaa 0", "--ssaa: 0 is outside [1, 16] (N x N shading samples per pixel)"},
      {"--ssaa 17", "--ssaa: 17 is outside [1, 16]"},
      {"--layout brick", "--layout: unknown layout"},
      {"--bake-format rgb8", "--bake-format"},
      {"--tess cubic", "--tess: unknown tessellation mode \"cubic\""},
      {"--preset mahogany", "--preset: unknown preset \"mahogany\""},
      {"--params missing.json", "missing.json: cannot open"},
      {"--params bad.json", "unknown key \"shade.roughnes\""},
      {"--params broken.json", "broken.json: not valid JSON"},
      {"--env nope.exr", "--env: nope.exr is not a file"},
      {"--env uniform:1,-1,1", "uniform"},
      {"--width 0", "--width"},
      {"--msaa 99", "--msaa"},
      {"--tess-blend 2", "--tess-blend"},
  };
  for (const auto& [args, message] : cases) {
    const auto run = run_cli(dir, kSmall + args);
    INFO(args << "\n" << run.err);
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Contains("criminowl: error:"));
    CHECK_THAT(run.err, Contains(message));
    CHECK(dir.files() == std::set<std::string>{"bad.json", "broken.json"});
  }
  // Past the render limit (2^27 samples) at one sample a pixel: refused before the scene is made.
  const auto huge = run_cli(dir, "render --width 16384 --height 16384 --out owl.png");
  CHECK(huge.code == 2);
  CHECK_THAT(huge.err,
             Contains("--width x --height: 16384 x 16384 is more than the render limit of 134217728 samples"));
  CHECK_THAT(huge.err, !Contains("render: environment"));  // nothing was prepared
  CHECK(dir.files() == std::set<std::string>{"bad.json", "broken.json"});
}
