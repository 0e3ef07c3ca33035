// criminowl harness: GLSL sources with #include, compiled and linked with errors that name the
// original file and line.
//
// `#include "criminowl/<topic>/<name>.glsl"` is resolved against the including file's own
// directory, then the search directories (the configured glsl/ of this checkout, then
// $CRIMINOWL_GLSL_PATH, then any the caller adds); an absolute path names itself. An included
// file's #version line is dropped (the wrapper's comes first). Each file
// is pasted once per program (the files also carry lygia-style FNC_ guards for other loaders), and
// every file gets its own GLSL source-string number through `#line`, so the driver's log can be
// mapped back from "3:20(9)" to "criminowl/pattern/eye.glsl:20(9)".
#pragma once

#include <epoxy/gl.h>

#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace criminowl::harness {

struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A shader's text after #include expansion, with the table of files its #line numbers refer to.
struct ShaderSource {
  std::string text;
  std::vector<std::string> files;               // index = GLSL source-string number
  std::vector<std::filesystem::path> resolved;  // the included files read, each once

  // Rewrites a compiler log (Mesa "N:L(C):", glslang "ERROR: N:L:", NVIDIA "N(L) :") so each
  // location names the file instead of the source-string number.
  std::string map_log(const std::string& log) const;
};

class ShaderLibrary {
 public:
  // The configured glsl/ directory of this build, then the colon-separated $CRIMINOWL_GLSL_PATH.
  ShaderLibrary();
  explicit ShaderLibrary(std::vector<std::filesystem::path> dirs);

  void add_directory(const std::filesystem::path& dir);
  const std::vector<std::filesystem::path>& directories() const { return dirs_; }

  // The file an include path names, or throws ShaderError listing where it looked.
  std::filesystem::path resolve(const std::string& include_path) const;

  // Expands a root source (which starts with its #version line) named `root_name` in messages.
  ShaderSource expand(const std::string& root_text, const std::string& root_name) const;
  // Loads and expands a file by include path.
  ShaderSource load(const std::string& include_path) const;

 private:
  void expand_into(const std::string& text, const std::string& name, const std::filesystem::path& dir,
                   ShaderSource& out, std::vector<std::string>& stack, std::vector<std::filesystem::path>& seen) const;
  std::vector<std::filesystem::path> dirs_;
};

// The directory of this build's glsl/ sources.
std::filesystem::path default_glsl_directory();

// Compiles one stage; throws ShaderError with the mapped log. `what` names the program in errors.
GLuint compile_shader(GLenum stage, const ShaderSource& source, const std::string& what);

// Links the stages into a program (the shaders are deleted); throws ShaderError with the log.
GLuint link_program(std::initializer_list<GLuint> shaders, const std::string& what);

// The outputs a program captures by transform feedback. They must be named before the program
// is linked (glTransformFeedbackVaryings, GL 4.5 section 11.1.2.1), hence link_program's overload.
struct TransformFeedbackVaryings {
  std::vector<std::string> names;               // in the capture buffer's order
  GLenum buffer_mode = GL_INTERLEAVED_ATTRIBS;  // or GL_SEPARATE_ATTRIBS
};

// link_program, with the transform-feedback varyings set before linking.
GLuint link_program(const std::vector<GLuint>& shaders, const std::string& what,
                    const TransformFeedbackVaryings& feedback);

// A program object that deletes itself.
class Program {
 public:
  Program() = default;
  explicit Program(GLuint id) : id_(id) {}
  Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  ~Program();
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace criminowl::harness
