// criminowl harness: the GLSL wrappers generated from a registry entry.
//
// Inputs and outputs travel as raw 32-bit words, so every float (denormals and -0 included) and
// every int reaches the function exactly and every result (NaN and Inf included) comes back exactly.
#pragma once

#include <string>

#include "harness/core/registry.hpp"

namespace criminowl::harness {

// Work-group size of the compute wrapper.
constexpr int kComputeGroupSize = 64;

// Where a compute wrapper runs: OpenGL (uniforms), or Vulkan through SPIR-V (descriptor set 0 and
// push constants, GLSL 4.50 with Vulkan's rules), or Vulkan with the function computed in
// float16_t (GL_EXT_shader_explicit_arithmetic_types_float16; the library before
// kHalfWrapperMarker is to be rewritten by to_float16_glsl, the wrapper after it is not).
enum class ComputeTarget { OpenGL, Vulkan, VulkanFloat16 };

// The line of a VulkanFloat16 wrapper that ends the included library and starts its own code.
constexpr const char* kHalfWrapperMarker = "// criminowl: the wrapper's own code, in explicit types";

// GLSL 4.50 compute shader: binding 0 `uint words[]` inputs (components per sample, in order),
// binding 1 `uint words[]` outputs; uCount samples from uFirst: uniforms on OpenGL, the push
// constants {uint first; uint count;} on Vulkan. On VulkanFloat16 each float argument is converted
// to float16_t (exact: the host rounds the inputs to half) and the float16_t result back to float.
std::string compute_wrapper(const FunctionSpec& spec, ComputeTarget target = ComputeTarget::OpenGL);

// GLSL 4.10 fragment shader: one sample per pixel, row-major in a texture of width uWidth; the
// components arrive in ceil(n/4) usampler2D textures uInput0.. (RGBA32UI), the result leaves
// through an RGBA32F colour attachment.
std::string fragment_wrapper(const FunctionSpec& spec);
int fragment_input_textures(const FunctionSpec& spec);

// GLSL 4.10 vertex shader drawing one full-screen triangle from gl_VertexID.
std::string fullscreen_vertex_shader();

}  // namespace criminowl::harness
