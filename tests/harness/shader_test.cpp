// Shader loading: #include resolution against the search directories, include-once, errors that
// name the file and line, and compile logs mapped back to the original file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "harness/core/gl_context.hpp"
#include "harness/core/shader.hpp"

using namespace criminowl::harness;
namespace fs = std::filesystem;

namespace {

// A fresh directory of GLSL files for one test.
struct TempGlsl {
  fs::path root;
  TempGlsl() {
    std::random_device rd;
    root = fs::temp_directory_path() / ("criminowl_shader_test_" + std::to_string(rd()));
    fs::create_directories(root);
  }
  ~TempGlsl() { fs::remove_all(root); }
  void write(const std::string& name, const std::string& text) const {
    fs::create_directories((root / name).parent_path());
    std::ofstream(root / name) << text;
  }
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("shader: library includes resolve against glsl/", "[harness][shader]") {
  ShaderLibrary library;
  const ShaderSource src =
      library.expand("#version 450 core\n#include \"criminowl/pattern/eye.glsl\"\nvoid main() {}\n", "root");
  // eye includes spte, which includes safesmoothstep and wrapperiod; constants comes in once.
  REQUIRE(src.files.front() == "root");
  CHECK(std::find(src.files.begin(), src.files.end(), "criminowl/pattern/spte.glsl") != src.files.end());
  CHECK(count(src.text, "#define FNC_CONSTANTS") == 1);
  CHECK(count(src.text, "#define FNC_EYE") == 1);
  CHECK(count(src.text, "#define FNC_SAFESMOOTHSTEP") == 1);
  CHECK(src.text.rfind("#version 450 core\n#line 2 0\n", 0) == 0);
}

TEST_CASE("shader: each file is pasted once, nested includes keep their line numbers", "[harness][shader]") {
  TempGlsl dir;
  dir.write("a.glsl", "float a() { return 1.0; }\n");
  dir.write("b.glsl", "#include \"a.glsl\"\nfloat b() { return a(); }\n");
  ShaderLibrary library({dir.root});
  const ShaderSource src =
      library.expand("#version 450 core\n#include \"a.glsl\"\n#include \"b.glsl\"\nvoid main() {}\n", "root");
  CHECK(count(src.text, "float a()") == 1);
  REQUIRE(src.files == std::vector<std::string>{"root", "a.glsl", "b.glsl"});
  // After b's include of a (already pasted) b resumes at its line 2; after the root's includes the
  // root resumes at its line 4.
  CHECK(src.text.find("#line 2 2\nfloat b()") != std::string::npos);
  CHECK(src.text.find("#line 4 0\nvoid main()") != std::string::npos);
}

TEST_CASE("shader: a missing, circular or malformed include names the file and line", "[harness][shader]") {
  TempGlsl dir;
  dir.write("loop_a.glsl", "#include \"loop_b.glsl\"\n");
  dir.write("loop_b.glsl", "// b\n#include \"loop_a.glsl\"\n");
  dir.write("versioned.glsl", "#version 450\n");
  ShaderLibrary library({dir.root});
  CHECK_THROWS_WITH(library.expand("#version 450\n\n#include \"nope.glsl\"\n", "root.comp"),
                    Catch::Contains("root.comp:3") && Catch::Contains("nope.glsl") && Catch::Contains("not found"));
  CHECK_THROWS_WITH(library.expand("#version 450\n#include \"loop_a.glsl\"\n", "root"),
                    Catch::Contains("loop_b.glsl:2") && Catch::Contains("circular"));
  CHECK_THROWS_WITH(library.expand("#version 450\n#include <angle.glsl>\n", "root"),
                    Catch::Contains("root:2") && Catch::Contains("malformed"));
}

TEST_CASE("shader: an included file's #version line is dropped, its line numbers kept", "[harness][shader]") {
  TempGlsl dir;
  dir.write("versioned.glsl", "#version 450 core\nfloat f(float x) { return x; }\n");
  ShaderLibrary library({dir.root});
  const ShaderSource src = library.expand("#version 450\n#include \"versioned.glsl\"\n", "root");
  // The root's #version stays the only one, and f is still line 2 of source string 1.
  CHECK(src.text.find("#version") == src.text.rfind("#version"));
  CHECK(src.text.find("#line 1 1\n\nfloat f(float x)") != std::string::npos);
}

TEST_CASE("shader: logs of Mesa, glslang and NVIDIA are mapped to file names", "[harness][shader]") {
  ShaderSource src;
  src.files = {"root", "criminowl/pattern/eye.glsl"};
  CHECK(src.map_log("1:20(9): error: syntax error") == "criminowl/pattern/eye.glsl:20(9): error: syntax error");
  CHECK(src.map_log("ERROR: 1:7: 'x' : undeclared") == "ERROR: criminowl/pattern/eye.glsl:7: 'x' : undeclared");
  CHECK(src.map_log("1(12) : error C0000") == "criminowl/pattern/eye.glsl:12 : error C0000");
  CHECK(src.map_log("0:3(1): warning\n1:4(2): error") == "root:3(1): warning\ncriminowl/pattern/eye.glsl:4(2): error");
}

TEST_CASE("shader: a compile error names the included file and its line", "[harness][shader][gpu]") {
  shared_headless_context();
  TempGlsl dir;
  dir.write("lib/good.glsl", "float good() { return 1.0; }\n");
  dir.write("lib/bad.glsl", "// line 1\n// line 2\nfloat bad() { return undefinedThing; }\n");
  ShaderLibrary library({dir.root});
  const ShaderSource src = library.expand(
      "#version 450 core\nlayout(local_size_x = 1) in;\n#include \"lib/good.glsl\"\n#include \"lib/bad.glsl\"\nvoid "
      "main() {}\n",
      "probe.comp");
  CHECK_THROWS_WITH(compile_shader(GL_COMPUTE_SHADER, src, "probe"),
                    Catch::Contains("lib/bad.glsl:3(") && Catch::Contains("undefinedThing"));
  const ShaderSource root_error =
      library.expand("#version 450 core\nlayout(local_size_x = 1) in;\nvoid main() { int x = ; }\n", "probe.comp");
  CHECK_THROWS_WITH(compile_shader(GL_COMPUTE_SHADER, root_error, "probe"), Catch::Contains("probe.comp:3("));
}
