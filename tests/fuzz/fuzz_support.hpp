// criminowl fuzz targets: what every entry shares. Each tests/fuzz/<target>_entry.hpp holds one
// target's body, `int fuzz_<target>(const uint8_t* data, size_t size)`, which the libFuzzer binary
// (tests/fuzz/<target>_fuzz.cpp) and the plain replay of the regression inputs
// (tests/harness/fuzz_regressions_test.cpp) both call. An entry catches the errors its parser
// documents; anything else (another exception, a broken invariant, a sanitizer report) ends the
// process, which libFuzzer reports as a crash and keeps the input of.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace criminowl::fuzz {

// The fuzz input as text (it may hold any byte, NUL included).
inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// An invariant of a parser's result or of its error: a violation ends the process (a crash to
// libFuzzer, a failure to ctest) naming what broke.
inline void require(bool holds, const std::string& what) {
  if (holds) return;
  std::fprintf(stderr, "criminowl fuzz: invariant broken: %s\n", what.c_str());
  std::abort();
}

// An error message names where it comes from: `message` must contain `where`.
inline void require_names(const std::string& message, std::string_view where) {
  require(message.find(where) != std::string::npos,
          "the error \"" + message + "\" does not name " + std::string(where));
}

// A directory of this process's own under the system's temporary directory, created on first use
// and removed at exit, for the parsers that read files (a pid in its name: targets may run side by
// side).
inline const std::filesystem::path& scratch_dir() {
  struct Scratch {
    std::filesystem::path path;
    Scratch() {
      path = std::filesystem::temp_directory_path() / ("criminowl-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Scratch scratch;
  return scratch.path;
}

inline void write_file(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), std::streamsize(text.size()));
  require(bool(out.flush()), "cannot write the scratch file " + path.string());
}

// `text` cut at each `separator` character (the pieces, empty ones included).
inline std::vector<std::string> split(std::string_view text, std::string_view separators) {
  std::vector<std::string> pieces;
  for (;;) {
    const size_t at = text.find_first_of(separators);
    pieces.emplace_back(text.substr(0, at));
    if (at == std::string_view::npos) return pieces;
    text.remove_prefix(at + 1);
  }
}

}  // namespace criminowl::fuzz
