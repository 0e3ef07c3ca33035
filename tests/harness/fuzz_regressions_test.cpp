// The fuzz targets' kept inputs, replayed without libFuzzer: every file of
// tests/fuzz/regressions/<target>/ (each an input that once crashed, hung or leaked; docs/fuzzing.md)
// and of tests/fuzz/corpus/<target>/ (the seeds) through the target's entry, the same function the
// fuzz binary calls. An entry aborts on a broken invariant, and any exception it does not expect
// fails the case; under CRIMINOWL_SANITIZE the sanitizers watch it too.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/cli_entry.hpp"
#include "tests/fuzz/csv_entry.hpp"
#include "tests/fuzz/environment_entry.hpp"
#include "tests/fuzz/glsl_entry.hpp"
#include "tests/fuzz/obj_entry.hpp"
#include "tests/fuzz/obj_sequence_entry.hpp"
#include "tests/fuzz/params_entry.hpp"

namespace fs = std::filesystem;

namespace {

using Entry = int (*)(const uint8_t*, size_t);

// The files kept for `target`, regressions first, in name order.
std::vector<fs::path> kept_inputs(const std::string& target) {
  std::vector<fs::path> files;
  for (const char* kind : {"regressions", "corpus"}) {
    const fs::path dir = fs::path(CRIMINOWL_SOURCE_DIR) / "tests" / "fuzz" / kind / target;
    std::vector<fs::path> here;
    if (fs::is_directory(dir))
      for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file()) here.push_back(entry.path());
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

// Runs every kept input of `target` through `entry`; returns how many.
size_t replay(const std::string& target, Entry entry) {
  const auto files = kept_inputs(target);
  for (const auto& file : files) {
    INFO(file.string());
    std::ifstream in(file, std::ios::binary);
    REQUIRE(in.is_open());
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(entry(bytes.data(), bytes.size()) == 0);
  }
  return files.size();
}

}  // namespace

// A committed seed corpus has a handful of files at least: fewer means the path is wrong.
constexpr size_t kSeedsAtLeast = 5;

TEST_CASE("fuzz_regressions: the csv target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("csv", criminowl::fuzz::fuzz_csv) >= kSeedsAtLeast);
}

TEST_CASE("fuzz_regressions: the obj target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("obj", criminowl::fuzz::fuzz_obj) >= kSeedsAtLeast);
}

TEST_CASE("fuzz_regressions: the obj_sequence target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("obj_sequence", criminowl::fuzz::fuzz_obj_sequence) >= kSeedsAtLeast);
}

TEST_CASE("fuzz_regressions: the params target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("params", criminowl::fuzz::fuzz_params) >= kSeedsAtLeast);
}

TEST_CASE("fuzz_regressions: the glsl target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("glsl", criminowl::fuzz::fuzz_glsl) >= kSeedsAtLeast);
}

TEST_CASE("fuzz_regressions: the environment target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("environment", criminowl::fuzz::fuzz_environment) >= kSeedsAtLeast);
}

TEST_CASE("fuzz_regressions: the cli target's kept inputs run clean", "[harness][fuzz_regressions]") {
  CHECK(replay("cli", criminowl::fuzz::fuzz_cli) >= kSeedsAtLeast);
}
