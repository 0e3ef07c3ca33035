#include "harness/core/shader.hpp"
#include "harness/io/limits.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>

#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#endif

namespace criminowl::harness {

namespace fs = std::filesystem;

namespace {

// Where this code was loaded from: the shared library when criminowl_harness is one, else the
// executable it is linked into.
fs::path module_directory() {
#if defined(__unix__) || defined(__APPLE__)
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&module_directory), &info) && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    const fs::path file = fs::canonical(info.dli_fname, ec);
    if (!ec) return file.parent_path();
  }
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

// The GLSL library is found relative to the code, never through a path compiled in, so that an
// install tree can be moved: <prefix>/lib/libcriminowl_harness.so and <prefix>/bin/criminowl find
// <prefix>/share/criminowl/glsl; a build tree has share/criminowl/glsl beside its binaries (a
// link to the source's glsl/). $CRIMINOWL_GLSL_DIR overrides both.
fs::path default_glsl_directory() {
  if (const char* env = std::getenv("CRIMINOWL_GLSL_DIR"); env && *env) {
    if (!fs::is_directory(env)) throw ShaderError(std::string("CRIMINOWL_GLSL_DIR=") + env + " is not a directory");
    return fs::path(env);
  }
  const fs::path marker = fs::path("criminowl") / "math" / "constants.glsl";
  std::string tried;
  const fs::path base = module_directory();
  for (const fs::path& relative : {fs::path("../share/criminowl/glsl"), fs::path("share/criminowl/glsl")}) {
    const fs::path dir = (base / relative).lexically_normal();
    std::error_code ec;
    if (fs::is_regular_file(dir / marker, ec)) return fs::canonical(dir, ec);
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw ShaderError("cannot find criminowl's GLSL library (tried " + tried +
                    "); set CRIMINOWL_GLSL_DIR to its glsl/ directory");
}

ShaderLibrary::ShaderLibrary() {
  dirs_.push_back(default_glsl_directory());
  if (const char* env = std::getenv("CRIMINOWL_GLSL_PATH")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':'))
      if (!dir.empty()) dirs_.emplace_back(dir);
  }
}

ShaderLibrary::ShaderLibrary(std::vector<fs::path> dirs) : dirs_(std::move(dirs)) {}

void ShaderLibrary::add_directory(const fs::path& dir) { dirs_.push_back(dir); }

fs::path ShaderLibrary::resolve(const std::string& include_path) const {
  for (const auto& dir : dirs_) {
    const fs::path candidate = dir / include_path;
    std::error_code ec;  // a name too long for the file system, say: not there (no filesystem_error)
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  std::string where;
  for (const auto& dir : dirs_) where += (where.empty() ? "" : ", ") + dir.string();
  throw ShaderError("GLSL include \"" + include_path + "\" not found in: " + where);
}

namespace {
std::string read_file(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!ec && size > limits::kGlslFileBytes)
    throw ShaderError(path.string() + ": " + std::to_string(size) + " bytes, more than the GLSL file limit of " +
                      std::to_string(limits::kGlslFileBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderError("cannot read GLSL file " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

ShaderSource ShaderLibrary::load(const std::string& include_path) const {
  return expand(read_file(resolve(include_path)), include_path);
}

ShaderSource ShaderLibrary::expand(const std::string& root_text, const std::string& root_name) const {
  ShaderSource out;
  std::vector<std::string> stack;
  std::vector<fs::path> seen;
  expand_into(root_text, root_name, fs::path(), out, stack, seen);
  return out;
}

namespace {

// The directives expand_into acts on, matched by hand: std::regex (libstdc++) recurses once per
// character it matches, and a line of 30000 blanks overflowed the stack. Blanks are regex's \s.
bool blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }
bool word(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The word after a line's leading '#' and blanks ("include", "version", "define"), and in `rest`
// what follows it; empty when the line is no directive.
std::string_view directive(std::string_view line, std::string_view& rest) {
  size_t i = 0;
  while (i < line.size() && blank(line[i])) ++i;
  if (i == line.size() || line[i] != '#') return {};
  for (++i; i < line.size() && blank(line[i]);) ++i;
  size_t end = i;
  while (end < line.size() && word(line[end])) ++end;
  rest = line.substr(end);
  return line.substr(i, end - i);
}

// What follows #include: blanks, "path", blanks and an optional // comment. The path, or nothing
// when the directive is malformed.
std::optional<std::string> include_path(std::string_view rest) {
  size_t open = 0;
  while (open < rest.size() && blank(rest[open])) ++open;
  if (open == 0 || open == rest.size() || rest[open] != '"') return std::nullopt;
  const size_t close = rest.find('"', open + 1);
  if (close == std::string_view::npos || close == open + 1) return std::nullopt;
  size_t after = close + 1;
  while (after < rest.size() && blank(rest[after])) ++after;
  if (after < rest.size() && rest.substr(after, 2) != "//") return std::nullopt;
  return std::string(rest.substr(open + 1, close - open - 1));
}

}  // namespace

void ShaderLibrary::expand_into(const std::string& text, const std::string& name, const fs::path& dir,
                                ShaderSource& out, std::vector<std::string>& stack, std::vector<fs::path>& seen) const {
  const int index = int(out.files.size());
  out.files.push_back(name);
  stack.push_back(name);
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  bool root = stack.size() == 1;
  // The root's #version must stay the first line; its #line goes right after it.
  if (!root) out.text += "#line 1 " + std::to_string(index) + "\n";
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string_view rest;
    const std::string_view keyword = directive(line, rest);
    if (keyword == "include") {
      const std::optional<std::string> included = include_path(rest);
      if (!included)
        throw ShaderError(name + ":" + std::to_string(number) +
                          ": malformed #include (expected #include \"topic/name.glsl\")");
      const std::string& child = *included;
      // A file's own directory first (a user's files include each other by relative path), then
      // the search directories.
      fs::path path;
      std::error_code ec;
      if (!dir.empty() && fs::is_regular_file(dir / child, ec)) {
        path = dir / child;
      } else {
        try {
          path = resolve(child);
        } catch (const ShaderError& e) {
          throw ShaderError(name + ":" + std::to_string(number) + ": " + e.what());
        }
      }
      const fs::path key = fs::weakly_canonical(path, ec);
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        throw ShaderError(name + ":" + std::to_string(number) + ": #include \"" + child + "\" is circular");
      if (std::find(out.resolved.begin(), out.resolved.end(), key) == out.resolved.end()) {
        out.resolved.push_back(key);
        seen.push_back(key);
        expand_into(read_file(path), child, path.parent_path(), out, stack, seen);
        seen.pop_back();
      }
      out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
      continue;
    }
    if (!root && keyword == "version") {
      // A user's function file may carry its own #version: the wrapper's is the one that counts
      // (only the first line of a shader may be one), so the line is kept empty.
      out.text += '\n';
      continue;
    }
    out.text += line;
    out.text += '\n';
    if (out.text.size() > limits::kGlslExpandedBytes)
      throw ShaderError(name + ":" + std::to_string(number) + ": the shader passes " +
                        std::to_string(limits::kGlslExpandedBytes) +
                        " bytes after #include expansion (the GLSL limit)");
    if (root && number == 1 && keyword == "version") out.text += "#line 2 " + std::to_string(index) + "\n";
  }
  stack.pop_back();
}

std::string ShaderSource::map_log(const std::string& log) const {
  // Mesa: "3:20(9): error", glslang: "ERROR: 3:20: ", NVIDIA: "3(20) : error".
  static const std::regex mesa_re(R"((^|\n)(\s*)(\d+):(\d+)\((\d+)\))");
  static const std::regex glslang_re(R"((ERROR|WARNING): (\d+):(\d+):)");
  static const std::regex nvidia_re(R"((^|\n)(\d+)\((\d+)\) :)");
  auto file_of = [this](const std::string& number) {
    const size_t i = std::stoul(number);
    return i < files.size() ? files[i] : "source " + number;
  };
  std::string result;
  auto rewrite = [&](const std::string& in, const std::regex& re, auto&& format) {
    std::string out;
    auto begin = std::sregex_iterator(in.begin(), in.end(), re);
    size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
      out += in.substr(last, size_t(it->position()) - last);
      out += format(*it);
      last = size_t(it->position() + it->length());
    }
    out += in.substr(last);
    return out;
  };
  std::string text = rewrite(log, mesa_re, [&](const std::smatch& m) {
    return m[1].str() + m[2].str() + file_of(m[3].str()) + ":" + m[4].str() + "(" + m[5].str() + ")";
  });
  text = rewrite(text, glslang_re, [&](const std::smatch& m) {
    return m[1].str() + ": " + file_of(m[2].str()) + ":" + m[3].str() + ":";
  });
  text = rewrite(text, nvidia_re,
                 [&](const std::smatch& m) { return m[1].str() + file_of(m[2].str()) + ":" + m[3].str() + " :"; });
  return text;
}

namespace {
std::string stage_name(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_COMPUTE_SHADER: return "compute";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_TESS_CONTROL_SHADER: return "tessellation control";
    case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
    default: return "shader";
  }
}
}  // namespace

GLuint compile_shader(GLenum stage, const ShaderSource& source, const std::string& what) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    log.resize(std::strlen(log.c_str()));
    throw ShaderError(what + ": " + stage_name(stage) + " shader does not compile:\n" + source.map_log(log));
  }
  return shader;
}

namespace {

// Links `count` shaders (deleting them), naming the transform-feedback varyings first if any.
GLuint link_shaders(const GLuint* shaders, size_t count, const std::string& what,
                    const TransformFeedbackVaryings* feedback) {
  const GLuint program = glCreateProgram();
  for (size_t i = 0; i < count; ++i) glAttachShader(program, shaders[i]);
  if (feedback) {
    std::vector<const char*> names;
    for (const std::string& name : feedback->names) names.push_back(name.c_str());
    glTransformFeedbackVaryings(program, GLsizei(names.size()), names.data(), feedback->buffer_mode);
  }
  glLinkProgram(program);
  for (size_t i = 0; i < count; ++i) {
    const GLuint s = shaders[i];
    glDetachShader(program, s);
    glDeleteShader(s);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    log.resize(std::strlen(log.c_str()));
    throw ShaderError(what + ": program does not link:\n" + log);
  }
  return program;
}

}  // namespace

GLuint link_program(std::initializer_list<GLuint> shaders, const std::string& what) {
  return link_shaders(shaders.begin(), shaders.size(), what, nullptr);
}

GLuint link_program(const std::vector<GLuint>& shaders, const std::string& what,
                    const TransformFeedbackVaryings& feedback) {
  return link_shaders(shaders.data(), shaders.size(), what, &feedback);
}

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

}  // namespace criminowl::harness
