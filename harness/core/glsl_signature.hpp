// criminowl harness: the signatures of a GLSL file's functions, read by glslang (the Khronos
// reference front end, Debian's glslang-dev).
//
// The source, after #include expansion (ShaderLibrary::expand), is parsed as a GLSL 4.50 compute
// shader without linking, so it needs no main(); the function definitions are then read from
// glslang's syntax tree: each one's name, parameters (name, GLSL type, storage qualifier) and
// result type, with the file and line it is defined at. A real front end rather than a pattern
// match: comments, macros, #ifdef, line continuations, precision and `const in` qualifiers, and
// struct or array types are all seen exactly as the driver will see them, and a file that does not
// compile is reported with glslang's own message, mapped back to the user's file and line.
//
// Prototypes without a body are not functions to call (the tree holds only definitions).
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::harness {

// glslang's process-wide tables are built on the first call; its front end is not documented as
// safe to run from several threads at once, so every use of it in the harness (this reader, the
// SPIR-V compiler of spirv.hpp) holds this lock.
std::mutex& glslang_mutex();

struct GlslParameter {
  std::string name;
  std::string type;                // as GLSL spells it: "vec3", "float[2]", "sampler2D", "S"
  std::optional<ValueType> value;  // set when the harness can pass it (an `in` float/int/uint scalar or vector)
  std::string refused;             // otherwise why not: "an out parameter", "an array", "a struct", ...
};

struct GlslFunction {
  std::string name;
  std::string file;  // the file the definition is in (a name from ShaderSource::files)
  int line = 0;
  std::vector<GlslParameter> params;
  std::string result_type;          // "float", "uvec2", "void", "mat3"
  std::optional<ValueType> result;  // set when the result is a float/int/uint scalar or vector
  std::string refused_result;       // otherwise why not

  // "float(vec3,float)": the form --signature takes.
  std::string signature() const;
};

// The functions defined in `source`. Throws ShaderError with glslang's log, its locations naming
// the original files, when the source does not compile.
std::vector<GlslFunction> read_glsl_functions(const ShaderSource& source);

// The one function named `name` (and, when `signature` is not empty, of that signature: spaces
// are ignored, "float(vec3, float)" works). Throws std::invalid_argument naming `what` (the user's
// file) and listing the candidates when there is none or several, and naming the parameter when
// the chosen function has one the harness cannot pass. `file` (a name from ShaderSource::files) is
// the file whose functions the "no such function" message lists, when it defines any.
const GlslFunction& select_glsl_function(const std::vector<GlslFunction>& functions, const std::string& name,
                                         const std::string& signature, const std::string& what,
                                         const std::string& file = {});

}  // namespace criminowl::harness
