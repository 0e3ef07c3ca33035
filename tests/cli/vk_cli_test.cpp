// The vk backend from the command line: `info` names the Vulkan device, `check --backend vk` and a
// user's file on vk run, `--differential` lists where the GL and Vulkan paths disagree, and a
// machine without a Vulkan driver (the loader pointed at no driver) gets a clear message: exit 2
// when vk is asked for, a note when the default backends leave it out.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include "tests/support/cli_support.hpp"

using namespace criminowl::test;
using Catch::Matchers::Contains;

namespace {
// Points the Vulkan loader at a driver manifest that does not exist while alive (the CLI inherits it).
struct NoVulkanDriver {
  NoVulkanDriver() {
    ::setenv("VK_ICD_FILENAMES", "/nonexistent/criminowl-no-driver.json", 1);
    ::setenv("VK_DRIVER_FILES", "/nonexistent/criminowl-no-driver.json", 1);
  }
  ~NoVulkanDriver() {
    ::unsetenv("VK_ICD_FILENAMES");
    ::unsetenv("VK_DRIVER_FILES");
  }
};
}  // namespace

TEST_CASE("vk cli: info names the Vulkan device next to the GL context", "[vk][cli]") {
  Scratch dir;
  const auto run = run_cli(dir, "info");
  INFO(run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("context: "));
  CHECK_THAT(run.out, Contains("vulkan: "));
  CHECK_THAT(run.out, Contains(" | Vulkan 1."));
  CHECK_THAT(run.out, !Contains("vulkan: none"));
}

TEST_CASE("vk cli: check on vk, the default backends include it, and --differential", "[vk][cli]") {
  Scratch dir;
  const auto vk = run_cli(dir, "check safelength smoothpulse --backend vk --samples 20000 --csv vk.csv");
  INFO(vk.out << vk.err);
  REQUIRE(vk.code == 0);
  CHECK_THAT(vk.out, Contains("vulkan: "));
  CHECK_THAT(vk.out, !Contains("renderer: "));  // no GL context for vk alone
  CHECK_THAT(contents(dir.work / "vk.csv"), Contains("safelength,vk,"));

  const auto all = run_cli(dir, "check safelength --samples 2000");
  INFO(all.out << all.err);
  REQUIRE(all.code == 0);
  CHECK_THAT(all.out, Contains("safelength  vk "));
  CHECK_THAT(all.out, Contains("GPU paths against each other (gl vs vk"));
  CHECK_THAT(all.err, !Contains("left out"));

  const auto diff = run_cli(dir, "check safelength safenormalize --differential --samples 20000");
  INFO(diff.out << diff.err);
  CHECK(diff.code == 0);  // within the tolerance: nothing to list
  CHECK_THAT(diff.out, Contains("safenormalize"));
  CHECK_THAT(diff.out, Contains("gl/vk"));
  // A tolerance of 0 ulp makes every bit difference a disagreement: on lavapipe and llvmpipe
  // (CI's drivers) the two compilers round safenormalize differently on many inputs, which are
  // listed with both results, and the run fails.
  const auto strict = run_cli(dir, "check safenormalize --differential --samples 20000 --tolerance ulp:0");
  INFO(strict.out << strict.err);
  CHECK(strict.code == 1);
  CHECK_THAT(strict.out, Contains("samples beyond exact, the first 10:"));
  CHECK_THAT(strict.out, Contains(" -> gl "));
  CHECK_THAT(strict.out, Contains(", vk "));

  const auto alone = run_cli(dir, "check safelength --differential --backend gl");
  CHECK(alone.code == 2);
  CHECK_THAT(alone.err, Contains("--differential needs vk and gl or gl-frag among the backends"));
}

TEST_CASE("vk cli: a user's file runs on vk, with the same results as on gl", "[vk][cli]") {
  Scratch dir;
  dir.write("f.glsl", "float twice(float x) { return 2.0 * x; }\n");
  dir.write("in.csv", "x\n1.5\n-0\n3e38\n");
  const auto vk = run_cli(dir, "eval --source f.glsl --function twice --backend vk --in in.csv");
  const auto gl = run_cli(dir, "eval --source f.glsl --function twice --backend gl --in in.csv");
  INFO(vk.err << gl.err);
  REQUIRE(vk.code == 0);
  REQUIRE(gl.code == 0);
  CHECK(vk.out == "out\n3\n-0\ninf\n");
  CHECK(vk.out == gl.out);
}

TEST_CASE("vk-f16 cli: check in float16_t next to cpu16, and a user's file in half", "[vk][cli]") {
  Scratch dir;
  const auto kept = run_cli(dir, "check safesmoothstep tonemapACES --backend vk-f16 --backend cpu16 --samples 5000");
  INFO(kept.out << kept.err);
  CHECK(kept.code == 0);
  CHECK_THAT(kept.out, Contains("safesmoothstep  vk-f16 "));
  CHECK_THAT(kept.out, Contains("tonemapACES     cpu16 "));
  CHECK_THAT(kept.out, Contains("half: 1/255 abs, rel past 1 (4-8 half-ULP from 0.5 up)"));
  // exposeEV's domain reaches 2^16 x 10^4: past half's range, which the failure names.
  const auto range = run_cli(dir, "check exposeEV --backend vk-f16 --samples 5000");
  INFO(range.out << range.err);
  CHECK(range.code == 1);
  CHECK_THAT(range.out, Contains("cpu64 past half's 65504"));

  // A user's file is rewritten in float16_t too: its result is half's, not float's.
  dir.write("falloff.glsl",
            "float falloff(float d, float r) {\n"
            "  float x = clamp(1.0 - (d * d) / (r * r), 0.0, 1.0);\n"
            "  return x * x;\n"
            "}\n");
  dir.write("in.csv", "d,r\n0.1,0.3\n");
  const auto half = run_cli(dir, "eval --source falloff.glsl --function falloff --backend vk-f16 --in in.csv");
  const auto full = run_cli(dir, "eval --source falloff.glsl --function falloff --backend vk --in in.csv");
  INFO(half.err << full.err);
  REQUIRE(half.code == 0);
  REQUIRE(full.code == 0);
  const double h = std::stod(half.out.substr(half.out.find('\n') + 1));
  const double f = std::stod(full.out.substr(full.out.find('\n') + 1));
  CHECK(h != f);
  // (1 - 1/9)^2 = 0.790: a handful of half roundings (2^-11 relative each) away.
  CHECK(std::fabs(h - f) < 1.0 / 256.0);
}

TEST_CASE("vk cli: without a Vulkan driver, vk exits 2 naming it and the defaults leave it out", "[vk][cli]") {
  Scratch dir;
  const NoVulkanDriver none;
  const auto asked = run_cli(dir, "check safelength --backend vk --samples 100");
  CHECK(asked.code == 2);
  CHECK_THAT(asked.err, Contains("criminowl: error: --backend vk: no Vulkan driver"));
  CHECK(asked.out.empty());
  const auto half = run_cli(dir, "check safelength --backend vk-f16 --samples 100");
  CHECK(half.code == 2);
  CHECK_THAT(half.err, Contains("criminowl: error: --backend vk-f16: no Vulkan driver"));

  const auto defaults = run_cli(dir, "check safelength --samples 1000");
  INFO(defaults.err);
  CHECK(defaults.code == 0);
  CHECK_THAT(defaults.err, Contains("criminowl: note: vk is left out: no Vulkan driver"));
  CHECK_THAT(defaults.out, Contains("safelength  gl-frag"));
  CHECK_THAT(defaults.out, !Contains("safelength  vk"));

  const auto info = run_cli(dir, "info");
  CHECK(info.code == 0);
  CHECK_THAT(info.out, Contains("vulkan: none (no Vulkan driver"));

  dir.write("f.glsl", "float twice(float x) { return 2.0 * x; }\n");
  dir.write("in.csv", "x\n1.5\n");
  const auto source = run_cli(dir, "eval --source f.glsl --function twice --backend vk --in in.csv --out out.csv");
  CHECK(source.code == 2);
  CHECK_THAT(source.err, Contains("no Vulkan driver"));
  CHECK(dir.files() == std::set<std::string>{"f.glsl", "in.csv"});
}
