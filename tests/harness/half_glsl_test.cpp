// to_float16_glsl (harness/core/half_glsl.hpp): the token rewrite that lets the float library be
// compiled in float16_t for the vk-f16 backend. Every rule of its header, one case each, and the
// whole library through it compiles for Vulkan (glslang), which tests/harness/vk_half_test.cpp runs.
#include <catch2/catch.hpp>

#include <string>

#include "harness/core/half_glsl.hpp"

using criminowl::harness::to_float16_glsl;

TEST_CASE("half glsl: type names become float16_t, f16vecN and f16matN", "[half]") {
  CHECK(to_float16_glsl("float f(vec3 p, vec2 q, vec4 r, mat3 m, mat2x3 n);") ==
        "float16_t f(f16vec3 p, f16vec2 q, f16vec4 r, f16mat3 m, f16mat2x3 n);");
  // Only whole identifiers: names that contain a type name, and the other types, stay.
  CHECK(to_float16_glsl("floatBitsToUint(x) + vec3Thing + myfloat + ivec3(1) + uvec2(u) + dvec3(d) + vec5") ==
        "floatBitsToUint(x) + vec3Thing + myfloat + ivec3(1) + uvec2(u) + dvec3(d) + vec5");
  CHECK(to_float16_glsl("double d; int i; uint u; bool b;") == "double d; int i; uint u; bool b;");
}

TEST_CASE("half glsl: floating literals get hf, integers and doubles do not", "[half]") {
  CHECK(to_float16_glsl("x * 0.5 + 2.0 - .25 + 3. + 1e3 + 2.5e-3 + 6E+2") ==
        "x * 0.5hf + 2.0hf - .25hf + 3.hf + 1e3hf + 2.5e-3hf + 6E+2hf");
  CHECK(to_float16_glsl("1.0f + 2.0F") == "1.0hf + 2.0hf");
  CHECK(to_float16_glsl("1.0lf + 2.0LF") == "1.0lf + 2.0LF");
  CHECK(to_float16_glsl("i + 3 + 7u + 0x1F + 0xFFu + 010") == "i + 3 + 7u + 0x1F + 0xFFu + 010");
  // A digit inside an identifier is not a number; a member after a call is not an exponent.
  CHECK(to_float16_glsl("e1 + x2.y + v.e3") == "e1 + x2.y + v.e3");
}

TEST_CASE("half glsl: comments, directives and line breaks are kept", "[half]") {
  const std::string text =
      "#version 450 core\n"
      "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n"
      "#line 12 3\n"
      "#include \"criminowl/math/constants.glsl\"\n"
      "// float 1.0 in a comment\n"
      "/* vec3 0.5\n   across lines */ float x = 1.0;\n"
      "#define HALF_OF(v) (0.5 * float(v))\n";
  const std::string expected =
      "#version 450 core\n"
      "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n"
      "#line 12 3\n"
      "#include \"criminowl/math/constants.glsl\"\n"
      "// float 1.0 in a comment\n"
      "/* vec3 0.5\n   across lines */ float16_t x = 1.0hf;\n"
      "#define HALF_OF(v) (0.5hf * float16_t(v))\n";
  CHECK(to_float16_glsl(text) == expected);
  // An unterminated comment and a text without a final newline end cleanly.
  CHECK(to_float16_glsl("float a; /* vec3") == "float16_t a; /* vec3");
  CHECK(to_float16_glsl("") == "");
}
