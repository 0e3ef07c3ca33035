// The signature reader: a user's GLSL function as a registry entry, read by glslang from the
// source alone (no GL context), with what it accepts and what it refuses, each refusal naming the
// parameter.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "harness/core/glsl_signature.hpp"
#include "harness/core/user_function.hpp"
#include "tests/support/temp_folder.hpp"

using namespace criminowl::harness;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

struct Folder : criminowl::test::TempFolder {
  Folder() : TempFolder("criminowl-signature") {}
};

FunctionSpec load(const fs::path& file, const std::string& function, const std::string& signature = {},
                  std::vector<fs::path> include_dirs = {}) {
  return load_user_function({file, function, signature, std::move(include_dirs)});
}

std::string load_error(const fs::path& file, const std::string& function, const std::string& signature = {},
                       std::vector<fs::path> include_dirs = {}) {
  try {
    load(file, function, signature, std::move(include_dirs));
  } catch (const std::exception& e) {
    return e.what();
  }
  FAIL("loading " << function << " from " << file << " did not fail");
  return {};
}

}  // namespace

TEST_CASE("signature: parameter names, types and qualifiers come from the declaration", "[signature]") {
  Folder dir;
  const auto file = dir.write("f.glsl",
                              "float shade(vec3 p, const in float k, highp int n, in uint u, uvec4 w, ivec2 cell) {\n"
                              "  return p.x * k + float(n) + float(u + w.x) + float(cell.y);\n"
                              "}\n");
  const FunctionSpec spec = load(file, "shade");
  REQUIRE(spec.args.size() == 6);
  CHECK(spec.args[0].name == "p");
  CHECK(spec.args[0].type == ValueType{ScalarKind::Float, 3});
  CHECK(spec.args[1].type == ValueType{ScalarKind::Float, 1});
  CHECK(spec.args[2].type == ValueType{ScalarKind::Int, 1});
  CHECK(spec.args[3].type == ValueType{ScalarKind::Uint, 1});
  CHECK(spec.args[4].type == ValueType{ScalarKind::Uint, 4});
  CHECK(spec.args[5].type == ValueType{ScalarKind::Int, 2});
  CHECK(spec.result == ValueType{ScalarKind::Float, 1});
  CHECK(spec.input_columns() ==
        std::vector<std::string>{"p.x", "p.y", "p.z", "k", "n", "u", "w.x", "w.y", "w.z", "w.w", "cell.x", "cell.y"});
  CHECK(spec.output_columns() == std::vector<std::string>{"out"});
  CHECK_FALSE(spec.has_mirror());
  CHECK(spec.glsl_include == fs::weakly_canonical(file).string());
}

TEST_CASE("signature: vector and integer results", "[signature]") {
  Folder dir;
  const auto file = dir.write("r.glsl",
                              "uvec2 cellOf(vec2 p) { return uvec2(floor(p)); }\n"
                              "ivec3 offsets(int a) { return ivec3(a, -a, 0); }\n"
                              "vec4 colour(float t) { return vec4(t); }\n");
  CHECK(load(file, "cellOf").result == ValueType{ScalarKind::Uint, 2});
  CHECK(load(file, "offsets").result == ValueType{ScalarKind::Int, 3});
  CHECK(load(file, "colour").output_columns() == std::vector<std::string>{"out.x", "out.y", "out.z", "out.w"});
}

TEST_CASE("signature: a front end, not a pattern: comments, macros, #if and prototypes", "[signature]") {
  Folder dir;
  const auto file = dir.write("m.glsl",
                              "// float fake(float x) { return x; }\n"
                              "/* vec2 fake2(vec2 q) { return q; } */\n"
                              "#define POSITION vec3\n"
                              "#if 0\n"
                              "float hidden(float x) { return x; }\n"
                              "#endif\n"
                              "float declaredOnly(float x);\n"
                              "float lit(POSITION p,\n"
                              "          float\n"
                              "          gain) { return p.x * gain; }\n");
  const FunctionSpec spec = load(file, "lit");
  REQUIRE(spec.args.size() == 2);
  CHECK(spec.args[0].type == ValueType{ScalarKind::Float, 3});  // through the macro
  CHECK(spec.args[1].name == "gain");
  for (const char* absent : {"fake", "fake2", "hidden", "declaredOnly"})
    CHECK_THAT(load_error(file, absent), Contains("no function \"" + std::string(absent) + "\""));
  // The message lists what the file does define, at the line where glslang puts the definition:
  // where its header ends.
  CHECK_THAT(load_error(file, "fake"), Contains("float lit(vec3,float) at line 10"));
}

TEST_CASE("signature: each unsupported parameter or result is refused by name", "[signature]") {
  Folder dir;
  const auto file = dir.write("bad.glsl",
                              "struct Light { vec3 position; };\n"
                              "uniform sampler2D uTexture;\n"
                              "float withOut(float x, out float y) { y = x; return x; }\n"
                              "float withInout(inout vec2 q) { q *= 2.0; return q.x; }\n"
                              "float withArray(float x, float weights[3]) { return x * weights[0]; }\n"
                              "float withStruct(Light light) { return light.position.x; }\n"
                              "float withSampler(sampler2D t) { return texture(t, vec2(0.0)).x; }\n"
                              "float withBool(float x, bool flip) { return flip ? -x : x; }\n"
                              "float withDouble(double x) { return float(x); }\n"
                              "float withMatrix(mat3 m) { return m[0][0]; }\n"
                              "bool returnsBool(float x) { return x > 0.0; }\n"
                              "void returnsNothing(float x) {}\n"
                              "mat2 returnsMatrix(float x) { return mat2(x); }\n"
                              "float takesNothing() { return 1.0; }\n");
  CHECK_THAT(load_error(file, "withOut"),
             Contains("bad.glsl:3: parameter \"y\" of withOut (float) is an out parameter"));
  CHECK_THAT(load_error(file, "withInout"), Contains("parameter \"q\" of withInout (vec2) is an inout parameter"));
  CHECK_THAT(load_error(file, "withArray"), Contains("parameter \"weights\" of withArray (float[3]) is an array"));
  CHECK_THAT(load_error(file, "withStruct"), Contains("parameter \"light\" of withStruct (Light) is a struct"));
  CHECK_THAT(load_error(file, "withSampler"), Contains("parameter \"t\" of withSampler (sampler2D) is a sampler"));
  CHECK_THAT(load_error(file, "withBool"), Contains("parameter \"flip\" of withBool (bool) is a bool"));
  CHECK_THAT(load_error(file, "withDouble"), Contains("parameter \"x\" of withDouble (double) is a double"));
  CHECK_THAT(load_error(file, "withMatrix"), Contains("parameter \"m\" of withMatrix (mat3) is a matrix"));
  CHECK_THAT(load_error(file, "returnsBool"), Contains("returnsBool returns bool"));
  CHECK_THAT(load_error(file, "returnsNothing"), Contains("returnsNothing returns void"));
  CHECK_THAT(load_error(file, "returnsMatrix"), Contains("returnsMatrix returns mat2"));
  CHECK_THAT(load_error(file, "takesNothing"), Contains("takes no parameters"));
}

TEST_CASE("signature: overloads are chosen by --signature", "[signature]") {
  Folder dir;
  const auto file = dir.write("o.glsl",
                              "float len(vec2 v) { return length(v); }\n"
                              "float len(vec3 v) { return length(v); }\n"
                              "vec3 len(vec3 v, float s) { return v * s; }\n");
  const std::string ambiguous = load_error(file, "len");
  CHECK_THAT(ambiguous, Contains("\"len\" is overloaded"));
  CHECK_THAT(ambiguous, Contains("float len(vec2) at line 1"));
  CHECK_THAT(ambiguous, Contains("vec3 len(vec3,float) at line 3"));
  CHECK_THAT(ambiguous, Contains("--signature"));
  CHECK(load(file, "len", "float(vec3)").input_components() == 3);
  CHECK(load(file, "len", " float ( vec2 ) ").input_components() == 2);  // spaces do not matter
  CHECK(load(file, "len", "(vec3,float)").output_components() == 3);     // the parameters alone
  CHECK_THAT(load_error(file, "len", "float(vec4)"), Contains("no overload of \"len\" has the signature"));
}

TEST_CASE("signature: includes resolve against the file, the include directories, then criminowl", "[signature]") {
  Folder dir;
  dir.write("shared/lights/common.glsl",
            "#include \"criminowl/math/safelength.glsl\"\nfloat radial(vec2 p) { return safelength(p); }\n");
  dir.write("src/local.glsl", "float twice(float x) { return 2.0 * x; }\n");
  const auto file = dir.write("src/user.glsl",
                              "#version 450 core\n"  // a user's own #version line is allowed
                              "#include \"lights/common.glsl\"\n"
                              "#include \"local.glsl\"\n"
                              "float ring(vec2 p) { return twice(radial(p)); }\n");
  const FunctionSpec spec = load(file, "ring", "", {dir.root / "shared"});
  CHECK(spec.args.size() == 1);
  REQUIRE(spec.glsl_dirs.size() == 1);
  CHECK(spec.glsl_dirs[0] == fs::weakly_canonical(dir.root / "shared"));
  // Without the include directory the include is not found, and the message names the line.
  const std::string missing = load_error(file, "ring");
  CHECK_THAT(missing, Contains("user.glsl:2"));
  CHECK_THAT(missing, Contains("\"lights/common.glsl\" not found"));
}

TEST_CASE("signature: a compile error names the user's file, line and column", "[signature]") {
  Folder dir;
  const auto file = dir.write("broken.glsl",
                              "float fine(float x) { return x; }\n"
                              "\n"
                              "float broken(float x) {\n"
                              "  return x + undefinedThing;\n"
                              "}\n");
  const std::string error = load_error(file, "fine");
  CHECK_THAT(error, Contains("does not compile"));
  CHECK_THAT(error, Contains("broken.glsl:4:14: 'undefinedThing' : undeclared identifier"));
}

TEST_CASE("signature: a function that takes derivatives is read as a fragment shader", "[signature]") {
  Folder dir;
  const auto file = dir.write("d.glsl", "float footprint(vec2 uv) { return length(fwidth(uv)); }\n");
  CHECK(load(file, "footprint").input_components() == 2);
}

TEST_CASE("signature: a missing file, a missing include directory, no function name", "[signature]") {
  Folder dir;
  CHECK_THAT(load_error(dir.root / "nope.glsl", "f"), Contains("nope.glsl: no such file"));
  CHECK_THAT(load_error(dir.root, "f"), Contains("not a file"));
  const auto file = dir.write("f.glsl", "float f(float x) { return x; }\n");
  CHECK_THAT(load_error(file, "f", "", {dir.root / "absent"}), Contains("absent is not a directory"));
  CHECK_THAT(load_error(file, ""), Contains("no function named"));
}

TEST_CASE("tolerance specs: ulp, abs and rel, joined by commas; errors name the part", "[signature]") {
  const Tolerance t = parse_tolerance("ulp:4, abs:1e-6,rel:0.01");
  CHECK(t.ulp == 4);
  CHECK(t.abs == 1e-6);
  CHECK(t.rel == 0.01);
  CHECK(t.accepts(4, 1, 1));
  CHECK(t.accepts(100, 1e-6, 1));
  CHECK_FALSE(t.accepts(5, 2e-6, 0.02));
  auto error = [](const std::string& text) {
    try {
      parse_tolerance(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error(""), Contains("empty"));
  CHECK_THAT(error("ulp"), Contains("\"ulp\" has no ':'"));
  CHECK_THAT(error("ulps:4"), Contains("\"ulps\" is not ulp, abs or rel"));
  CHECK_THAT(error("abs:x"), Contains("\"abs:x\""));
  CHECK_THAT(error("abs:-1"), Contains("0 or more"));
  CHECK_THAT(error("abs:nan"), Contains("\"abs:nan\""));
  CHECK_THAT(error("ulp:1,ulp:2"), Contains("given twice"));
  CHECK_THAT(error("ulp:1,"), Contains("an empty part"));
}
