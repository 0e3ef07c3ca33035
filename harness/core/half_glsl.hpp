// criminowl harness: a GLSL library rewritten in float16_t, for the `vk-f16` backend.
//
// GLSL has no implicit conversion from float to float16_t (GL_EXT_shader_explicit_arithmetic_-
// types_float16 allows only the widening one), so the float library cannot be called with half
// arguments: its literals, locals and constants are float. The rewrite changes, token by token
// and outside comments, the type names float, vecN and matN[xM] to float16_t, f16vecN and
// f16matN[xM], and gives every floating literal without a suffix (or with f or F) the hf suffix.
// Double literals (lf), integers, identifiers that contain those names (floatBitsToUint,
// vec3Thing) and the #version, #extension, #line and #include lines are left alone. Line breaks
// are kept, so the compiler's line numbers still point into the files.
//
// The library guards itself for half where float's limits have no half value (kFltMin is 0 in
// half): it reads CRIMINOWL_HALF, which the vk-f16 wrapper defines (constants.glsl).
#pragma once

#include <string>

namespace criminowl::harness {

// `text` with its float arithmetic rewritten in float16_t, as described above.
std::string to_float16_glsl(const std::string& text);

}  // namespace criminowl::harness
