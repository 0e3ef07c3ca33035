// criminowl harness: GLSL to SPIR-V, for the `vk` backend.
//
// The expanded source (ShaderLibrary::expand) is compiled by glslang, the Khronos reference front
// end that also reads a user's signatures (glsl_signature.hpp), for Vulkan 1.1 and SPIR-V 1.3,
// then checked by spirv-tools' validator (spirv-val's library) for the Vulkan 1.1 environment. A
// compile error is a ShaderError with glslang's log mapped back to each file and line; SPIR-V that
// fails validation (a compiler bug, not a user's) is a ShaderError naming the validator's message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/core/shader.hpp"

namespace criminowl::harness {

// A compute shader's SPIR-V words. `what` names the program in errors.
std::vector<uint32_t> compile_compute_spirv(const ShaderSource& source, const std::string& what);

}  // namespace criminowl::harness
