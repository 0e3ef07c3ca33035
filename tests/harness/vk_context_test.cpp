// The vk backend (harness/core/vk_context.hpp, spirv.hpp): the generated compute wrapper compiled to
// SPIR-V and run on a Vulkan device (lavapipe in CI, where it must exist: these tests never skip).
// Every library function is held to its registered tolerance there, as on gl, and the two compiler
// paths are compared with each other.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/spirv.hpp"
#include "harness/core/vk_context.hpp"

using namespace criminowl::harness;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("vk: the device is named, with its driver and a Vulkan version of at least 1.1", "[vk]") {
  const VulkanDeviceInfo& info = shared_vulkan_device().info();
  INFO(info.describe());
  CHECK_FALSE(info.name.empty());
  CHECK_FALSE(info.driver.empty());
  CHECK_THAT(info.describe(), Contains(" | Vulkan " + info.api_version + " | "));
  CHECK((StartsWith("1.").match(info.api_version) && info.api_version != "1.0" &&
         info.api_version.rfind("1.0.", 0) != 0));
  CHECK(vulkan_unavailable_reason().empty());
  std::string note = "not set";
  const auto backends = default_backends(&note);
  CHECK(backends.back() == Backend::Vk);
  CHECK(note.empty());
}

TEST_CASE("vk: every library function passes its tolerance, and gl and vk agree within it", "[vk]") {
  const ShaderLibrary library;
  GpuRunner gpu(shared_headless_context(), library);
  CheckOptions options;
  options.inputs.random = 20000;
  options.inputs.grid = 1024;
  options.backends = {Backend::Gl, Backend::Vk};
  std::vector<DifferentialRow> differential;
  const auto rows = check(library_registry().all(), options, &gpu, &differential);
  REQUIRE(rows.size() == 2 * library_registry().all().size());
  for (const auto& row : rows) {
    INFO(row.function << " on " << backend_name(row.backend) << ": " << row.stats.worst_reason << " at "
                      << row.worst_input);
    CHECK(row.stats.pass);
  }
  REQUIRE(differential.size() == library_registry().all().size());
  for (const auto& d : differential) {
    INFO(d.function << ": " << (d.disagreements.empty() ? "" : d.disagreements.front()));
    CHECK(d.a == Backend::Gl);
    CHECK(d.b == Backend::Vk);
    CHECK(d.beyond_tolerance == 0);
  }
  // The table says what was compared.
  const std::string table = format_differential(differential, true);
  CHECK_THAT(table, Contains("GPU paths against each other (gl vs vk"));
  CHECK_THAT(table, Contains("safelength"));
}

TEST_CASE("vk: a program that does not compile for Vulkan names the file and line", "[vk]") {
  const ShaderLibrary library;
  // Plain uniforms outside a block are GL-only: Vulkan's GLSL rules refuse them.
  const ShaderSource source = library.expand(
      "#version 450 core\n"
      "layout(local_size_x = 1) in;\n"
      "uniform float loose;\n"
      "void main() {}\n",
      "loose.comp");
  try {
    compile_compute_spirv(source, "loose");
    FAIL("no ShaderError");
  } catch (const ShaderError& e) {
    CHECK_THAT(e.what(), Contains("loose (vk): the GLSL does not compile for Vulkan"));
    CHECK_THAT(e.what(), Contains("loose.comp:3"));
  }
}

TEST_CASE("vk: a runner without a GL context runs vk and refuses gl, naming why", "[vk]") {
  const ShaderLibrary library;
  GpuRunner gpu(library);
  const FunctionSpec& spec = *library_registry().find("safelength");
  InputSet inputs;
  inputs.components = 2;
  const double sample[2] = {3, 4};
  inputs.add(sample, SampleKind::User);
  CHECK(evaluate(spec, Backend::Vk, inputs, &gpu) == std::vector<double>{5});
  CHECK_THROWS_WITH(evaluate(spec, Backend::Gl, inputs, &gpu),
                    Contains("gl needs a GL context: this GpuRunner was made without one"));
  std::ostringstream devices;
  const auto made = make_gpu_runner({Backend::Cpu64, Backend::Vk}, library, devices);
  REQUIRE(made);
  CHECK_THAT(devices.str(), StartsWith("vulkan: " + shared_vulkan_device().info().describe()));
  CHECK_FALSE(make_gpu_runner({Backend::Cpu64, Backend::Cpu32}, library, devices));
}
