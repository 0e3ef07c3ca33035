// `criminowl eval --source` and `criminowl check --source --expected`: a user's GLSL function tested
// from its source file and a CSV of expected values, run as a user runs the CLI.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "harness/io/csv.hpp"
#include "tests/support/cli_support.hpp"

using namespace criminowl::harness;
using namespace criminowl::test;
using Catch::Matchers::Contains;

namespace {

// The user's function: a uint hash and an int offset, so that every parameter kind travels, and a
// float result whose double reference is easy to write here.
const char* const kUserGlsl =
    "#include \"criminowl/math/constants.glsl\"\n"
    "// scale * p.x + p.y, plus a term that only integers reach\n"
    "float blend(vec2 p, float scale, int offset, uint mask) {\n"
    "  return scale * p.x + p.y + float(offset) + float(mask & 1u);\n"
    "}\n"
    "uvec2 split(uint word) { return uvec2(word & 0xFFFFu, word >> 16u); }\n";

double blend(double x, double y, double scale, int offset, unsigned mask) {
  return scale * x + y + offset + double(mask & 1u);
}

// A CSV of inputs and the double reference; `wrong_row` (0-based), when >= 0, is off by 1e-3.
std::string expected_csv(int rows, int wrong_row = -1) {
  std::ostringstream csv;
  csv << "# made by the test's own reference\n"
      << "p.x,p.y,scale,offset,mask,out\n";
  for (int i = 0; i < rows; ++i) {
    const float x = float(i % 101) * 0.37f - 3.0f, y = float(i % 7) * 0.25f, scale = 1.5f;
    const int offset = i % 5 - 2;
    const unsigned mask = unsigned(i) * 2654435761u;
    double out = blend(x, y, scale, offset, mask);
    if (i == wrong_row) out += 1e-3;
    csv << format_float(x) << "," << format_float(y) << "," << format_float(scale) << "," << offset << "," << mask
        << "," << format_double(out) << "\n";
  }
  return csv.str();
}

}  // namespace

TEST_CASE("eval --source: a user's function on gl and gl-frag, columns named after its parameters", "[gpu][cli]") {
  Scratch dir;
  dir.write("user.glsl", kUserGlsl);
  dir.write("in.csv", "mask,offset,scale,p.y,p.x\n3,-2,2,0.5,1\n4294967295,7,0,0,0\n");
  for (const char* backend : {"gl", "gl-frag"}) {
    const Run run = run_cli(dir, std::string("eval --source user.glsl --function blend --in in.csv -b ") + backend);
    INFO(run.err);
    REQUIRE(run.code == 0);
    CHECK(run.out == "out\n1.5\n8\n");  // 2*1 + 0.5 - 2 + 1, and 0 + 0 + 7 + 1
  }
  // gl is the default for a function read from GLSL; a uint result comes back as integers.
  dir.write("words.csv", "word\n4294901761\n65538\n");
  const Run words = run_cli(dir, "eval --source user.glsl -f split --in words.csv");
  INFO(words.err);
  REQUIRE(words.code == 0);
  CHECK(words.out == "out.x,out.y\n1,65535\n2,1\n");
}

TEST_CASE("check --source --expected: passes within the tolerance, fails naming the worst row's line", "[gpu][cli]") {
  Scratch dir;
  dir.write("user.glsl", kUserGlsl);
  dir.write("good.csv", expected_csv(2000));
  // |scale * p.x| <= 51 and every partial sum stays below 64, so each of the four roundings (the
  // product and three sums, fused or not) is at most half a float ulp of 64, 3.8e-6: 1e-5 bounds
  // the total where the result cancels towards 0, and 2 ulp where it does not.
  const Run pass =
      run_cli(dir, "check --source user.glsl --function blend --expected good.csv --tolerance ulp:2,abs:1e-5");
  INFO(pass.out << pass.err);
  REQUIRE(pass.code == 0);
  CHECK_THAT(pass.out, Contains("renderer: "));
  CHECK_THAT(pass.out, Contains("blend     gl  "));
  CHECK_THAT(pass.out, Contains("blend     gl-frag"));
  CHECK_THAT(pass.out, Contains("2 ulp | abs 1e-05"));

  // Row 1234 of the data is physical line 1234 + 3 (the comment and the header come first).
  dir.write("wrong.csv", expected_csv(2000, 1234));
  const Run fail =
      run_cli(dir, "check --source user.glsl -f blend -e wrong.csv -t ulp:2,abs:1e-5 -b gl --csv table.csv");
  INFO(fail.out << fail.err);
  CHECK(fail.code == 1);
  CHECK_THAT(fail.out, Contains("FAIL"));
  CHECK_THAT(fail.out, Contains("over tolerance at sample 1234"));
  CHECK_THAT(fail.out, Contains("(line 1237)"));
  CHECK_THAT(fail.out, Contains(", expected "));
  CHECK_THAT(contents(dir.work / "table.csv"), Contains("blend,gl,2000,2000,"));
}

TEST_CASE("check NAME --tolerance overrides a library function's tolerance", "[gpu][cli]") {
  Scratch dir;
  // safelength's own bound passes; a bound no float result can meet fails.
  const Run own = run_cli(dir, "check safelength -n 2000 -b gl");
  INFO(own.out << own.err);
  CHECK(own.code == 0);
  const Run tight = run_cli(dir, "check safelength -n 2000 -b gl --tolerance rel:1e-12");
  CHECK(tight.code == 1);
  CHECK_THAT(tight.out, Contains("rel 1e-12"));
  // And a library function against the user's own expected values, on cpu64 too.
  dir.write("e.csv", "p.x,p.y,out\n3,4,5\n0,0,0\n");
  const Run expected = run_cli(dir, "check safelength --expected e.csv -b cpu64 -b gl");
  INFO(expected.out << expected.err);
  CHECK(expected.code == 0);
  CHECK_THAT(expected.out, Contains("safelength  cpu64"));
}

TEST_CASE("eval and check --source: bad input exits 2, names what is wrong, writes nothing", "[gpu][cli]") {
  Scratch dir;
  dir.write("user.glsl", kUserGlsl);
  dir.write("broken.glsl", "float ok(float x) { return x; }\nfloat bad(float x) { return x + nope; }\n");
  dir.write("overloads.glsl", "float f(float x) { return x; }\nfloat f(vec2 x) { return x.x; }\n");
  dir.write("in.csv", "p.x,p.y,scale,offset,mask\n1,2,3,4,5\n");
  dir.write("expected.csv", expected_csv(3));
  dir.write("malformed.csv", "p.x,p.y,scale,offset,mask,out\n1,2,3,4,5,6\n1,2,abc,4,5,6\n");
  dir.write("missing.csv", "p.x,p.y,scale,offset,out\n1,2,3,4,5\n");
  dir.write("fraction.csv", "p.x,p.y,scale,offset,mask,out\n1,2,3,4.5,5,6\n");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"check --source user.glsl -f blend -e malformed.csv -t ulp:1 --csv t.csv",
       "malformed.csv:3: column \"scale\": \"abc\" is not a number"},
      {"check --source user.glsl -f blend -e missing.csv -t ulp:1 --csv t.csv", "missing column \"mask\""},
      {"check --source user.glsl -f blend -e fraction.csv -t ulp:1 --csv t.csv",
       "fraction.csv:2: column \"offset\": \"4.5\" is not an integer"},
      {"check --source user.glsl -f blend -e expected.csv -t ulps:1 --csv t.csv", "\"ulps\" is not ulp, abs or rel"},
      {"check --source user.glsl -f blend -e expected.csv --csv t.csv", "needs --tolerance"},
      {"check --source user.glsl -f blend -t ulp:1 --csv t.csv", "needs --expected CSV"},
      {"check --source user.glsl -f nothing -e expected.csv -t ulp:1 --csv t.csv", "no function \"nothing\""},
      {"eval --source broken.glsl -f ok --in in.csv -o out.csv", "broken.glsl:2:33: 'nope' : undeclared identifier"},
      {"eval --source overloads.glsl -f f --in in.csv -o out.csv", "\"f\" is overloaded"},
      {"eval --source overloads.glsl -f f --signature \"int(int)\" --in in.csv -o out.csv", "no overload of \"f\""},
      {"eval --source user.glsl -f blend -b cpu64 --in in.csv -o out.csv", "no C++ mirror: cpu64 needs one"},
      {"eval --source user.glsl --in in.csv -o out.csv", "needs --function NAME"},
      {"eval --source absent.glsl -f blend --in in.csv -o out.csv", "absent.glsl"},
      {"eval --source user.glsl -f blend -I nowhere --in in.csv -o out.csv", "nowhere"},
      {"eval safelength --signature \"float(vec2)\" --in in.csv -o out.csv", "need --source FILE"},
  };
  for (const auto& c : cases) {
    const Run run = run_cli(dir, c.args);
    INFO(c.args << "\n" << run.err);
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Contains(c.message));
    CHECK(dir.files() == std::set<std::string>{"user.glsl", "broken.glsl", "overloads.glsl", "in.csv", "expected.csv",
                                               "malformed.csv", "missing.csv", "fraction.csv"});
  }
}

TEST_CASE("eval and check --source: a shader that runs past --timeout is stopped, exit 2, nothing written",
          "[gpu][cli]") {
  Scratch dir;
  // Endless in intent. llvmpipe ends any shader loop after 65535 iterations, so the loop is made
  // heavy instead: 20000 samples of 65535 x 8 sines take about 30 s on two cores.
  dir.write("slow.glsl",
            "float forever(float x) {\n"
            "  float y = x;\n"
            "  for (int i = 0; i >= 0; ++i) {\n"
            "    y = sin(y * 1.37 + 0.1); y = sin(y * 1.37 + 0.1); y = sin(y * 1.37 + 0.1); y = sin(y * 1.37 + 0.1);\n"
            "    y = sin(y * 1.37 + 0.1); y = sin(y * 1.37 + 0.1); y = sin(y * 1.37 + 0.1); y = sin(y * 1.37 + 0.1);\n"
            "  }\n"
            "  return y;\n"
            "}\n");
  std::string in = "x\n", expected = "x,out\n";
  for (int i = 0; i < 20000; ++i) {
    in += std::to_string(i) + "\n";
    expected += std::to_string(i) + ",0\n";
  }
  dir.write("in.csv", in);
  dir.write("expected.csv", expected);
  for (const char* args : {"eval --source slow.glsl -f forever --in in.csv --out out.csv --timeout 1.5",
                           "check --source slow.glsl -f forever -e expected.csv -t abs:1 --csv t.csv --timeout 1.5"}) {
    const auto start = std::chrono::steady_clock::now();
    const Run run = run_cli(dir, args);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(args << "\n" << run.err);
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Contains("did not finish within 1.5 s (--timeout) and was stopped"));
    CHECK(seconds < 15);  // the timeout, plus start-up and glslang on a loaded machine
    CHECK(dir.files() == std::set<std::string>{"slow.glsl", "in.csv", "expected.csv"});
  }
}
