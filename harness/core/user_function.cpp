#include "harness/core/user_function.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "harness/core/glsl_signature.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::harness {

namespace fs = std::filesystem;

FunctionSpec load_user_function(const UserSource& source) {
  const std::string shown = source.file.string();
  if (source.function.empty()) throw std::invalid_argument(shown + ": no function named (--function NAME)");
  std::error_code ec;
  if (!fs::exists(source.file, ec)) throw std::invalid_argument("cannot read " + shown + ": no such file");
  if (!fs::is_regular_file(source.file, ec)) throw std::invalid_argument("cannot read " + shown + ": not a file");
  if (std::ifstream probe(source.file, std::ios::binary); !probe)
    throw std::invalid_argument("cannot read " + shown + ": " + std::strerror(errno));
  const fs::path file = fs::weakly_canonical(fs::absolute(source.file), ec);
  if (file.string().find_first_of("\"\n") != std::string::npos)
    throw std::invalid_argument(shown + ": a path with a quote or a line break cannot be #included");

  std::vector<fs::path> dirs;
  for (const auto& dir : source.include_dirs) {
    if (!fs::is_directory(dir, ec))
      throw std::invalid_argument("include directory " + dir.string() + " is not a directory");
    dirs.push_back(fs::weakly_canonical(fs::absolute(dir), ec));
  }
  std::vector<fs::path> search = dirs;
  const ShaderLibrary criminowl_glsl;
  search.insert(search.end(), criminowl_glsl.directories().begin(), criminowl_glsl.directories().end());
  const ShaderLibrary library(search);

  // The signature is read from the file as the wrappers include it, so the line numbers and the
  // includes are the ones the driver sees.
  const ShaderSource expanded =
      library.expand("#version 450 core\n#include \"" + file.string() + "\"\n", "<criminowl's signature reader>");
  const std::vector<GlslFunction> functions = read_glsl_functions(expanded);
  const GlslFunction& f = select_glsl_function(functions, source.function, source.signature, shown, file.string());

  FunctionSpec spec;
  spec.name = f.name;
  spec.glsl_include = file.string();
  spec.glsl_dirs = std::move(dirs);
  spec.summary = f.signature() + " from " + f.file + ":" + std::to_string(f.line);
  for (const auto& p : f.params) spec.args.push_back({p.name, *p.value});
  spec.result = *f.result;
  spec.error_tolerance = Tolerance{0, 0, 0, "exact, unless a tolerance is given"};
  spec.generic_extremes(false);
  spec.validate();
  return spec;
}

}  // namespace criminowl::harness
