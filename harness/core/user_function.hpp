// criminowl harness: a user's GLSL function as a registry entry, from its source file alone.
//
//   FunctionSpec spec = load_user_function({"shaders/falloff.glsl", "falloff", "", {"shaders"}});
//   InputSet in = inputs_from_columns(spec, {{"x", xs}, {"k", ks}});
//   std::vector<double> got = evaluate(spec, Backend::Gl, in, &gpu);
//
// The signature comes from the source (glsl_signature.hpp). The file's own #includes resolve
// against its directory, then the include directories in order, then criminowl's GLSL library,
// so a user function can call criminowl's. Such an entry has no C++ mirror: it runs on gl and
// gl-frag only, and is checked against expected values the user computed elsewhere
// (check_expected in engine.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/core/registry.hpp"

namespace criminowl::harness {

struct UserSource {
  std::filesystem::path file;                       // the GLSL file that defines the function
  std::string function;                             // its name
  std::string signature;                            // "float(vec3,float)" when the name is overloaded
  std::vector<std::filesystem::path> include_dirs;  // searched for its #includes, before criminowl's
};

// Reads, expands and parses the file and returns the entry of the chosen function: its arguments
// and result from the declaration, glsl_include the file, glsl_dirs where its includes are found,
// no mirror, no domain. Throws std::invalid_argument (a missing file, no such function, an
// ambiguous name, a parameter it cannot pass) or ShaderError (an include not found, a compile
// error naming the user's file and line).
FunctionSpec load_user_function(const UserSource& source);

}  // namespace criminowl::harness
