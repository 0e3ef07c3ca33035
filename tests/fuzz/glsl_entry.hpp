// Fuzz target glsl: a user's GLSL function as `eval --source FILE --function NAME [--signature S]`
// reads it (load_user_function, harness/core/user_function.cpp, less its registry entry): the
// file #included by a wrapper and expanded (ShaderLibrary::expand, harness/core/shader.hpp), its
// functions' signatures read by glslang (read_glsl_functions, harness/core/glsl_signature.hpp) and
// one picked by name and signature (select_glsl_function); then, as `--backend vk` does, the file
// compiled for Vulkan with a main() that calls the function, to SPIR-V and through spirv-tools'
// validator (compile_compute_spirv, harness/core/spirv.hpp); and, as `--backend vk-f16` does, the
// same program rewritten in float16_t (to_float16_glsl, harness/core/half_glsl.hpp), which must
// keep every line break, compiled again.
//
// Input: the function's name on the first line, the signature on the second (often empty), then
// the GLSL file, written to a scratch file user.glsl; its #includes find criminowl's GLSL library.
// Documented errors: ShaderError and std::invalid_argument, each a sentence with a place in it
// (": "), not a bare "stoi".
#pragma once

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/core/glsl_signature.hpp"
#include "harness/core/half_glsl.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/spirv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

inline int fuzz_glsl(const uint8_t* data, size_t size) {
  const std::string_view input = as_text(data, size);
  const size_t name_end = input.find('\n');
  if (name_end == std::string_view::npos) return 0;
  const size_t signature_end = input.find('\n', name_end + 1);
  if (signature_end == std::string_view::npos) return 0;
  const std::string name(input.substr(0, name_end));
  const std::string signature(input.substr(name_end + 1, signature_end - name_end - 1));
  const std::filesystem::path file = scratch_dir() / "user.glsl";
  write_file(file, input.substr(signature_end + 1));
  static const harness::ShaderLibrary library;  // criminowl's GLSL library
  try {
    const harness::ShaderSource expanded =
        library.expand("#version 450 core\n#include \"" + file.string() + "\"\n", "<criminowl's signature reader>");
    const std::vector<harness::GlslFunction> functions = harness::read_glsl_functions(expanded);
    const harness::GlslFunction& f =
        harness::select_glsl_function(functions, name, signature, "user.glsl", file.string());
    require(f.name == name && f.result && !f.params.empty(), "select_glsl_function chose what it cannot run");
    for (const auto& p : f.params) require(p.value.has_value(), "select_glsl_function: a parameter it cannot pass");
    std::string call = "layout(local_size_x = 1) in;\nvoid main() {\n  " + name + "(";
    for (size_t i = 0; i < f.params.size(); ++i) call += (i ? ", " : "") + f.params[i].type + "(0)";
    call += ");\n}\n";
    const harness::ShaderSource vulkan = library.expand(
        "#version 450 core\n#include \"" + file.string() + "\"\n" + call, "<vulkan call of " + name + ">");
    const std::vector<uint32_t> spirv = harness::compile_compute_spirv(vulkan, name);
    require(!spirv.empty() && spirv[0] == 0x07230203u, "compile_compute_spirv: no SPIR-V magic number");
    harness::ShaderSource half = library.expand(
        "#version 450 core\n"
        "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n"
        "#define CRIMINOWL_HALF 1\n#include \"" +
            file.string() + "\"\n" + call,
        "<vulkan float16_t call of " + name + ">");
    const std::string rewritten = harness::to_float16_glsl(half.text);
    require(
        std::count(rewritten.begin(), rewritten.end(), '\n') == std::count(half.text.begin(), half.text.end(), '\n'),
        "to_float16_glsl changed the number of lines");
    half.text = rewritten;
    const std::vector<uint32_t> half_spirv = harness::compile_compute_spirv(half, name + " in float16_t");
    require(!half_spirv.empty() && half_spirv[0] == 0x07230203u, "compile_compute_spirv (float16_t): no magic number");
  } catch (const harness::ShaderError& e) {
    require_names(e.what(), ": ");
  } catch (const std::invalid_argument& e) {
    require_names(e.what(), ": ");
  }
  return 0;
}

}  // namespace criminowl::fuzz
