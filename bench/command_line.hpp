// What the three bench executables share around CLI11, with the CLI's policy (harness/cli/main.cpp):
// --help prints the usage on stdout and exits 0; bad usage exits 2 with
// "<program>: error: <message naming the option> (see <program> --help)" on stderr.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace criminowl::bench {

inline constexpr int kExitUsage = 2;

// A count in [lo, hi] written as plain decimal digits. CLI11 alone reads "-5" into an unsigned as a
// huge count; digits only also keeps "0x10" and "1e3" from meaning what nobody typed.
inline CLI::Validator count_in(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::string expected = "expected an integer " + range + ", got \"" + text + "\"";
        // 19 digits always fit in 64 bits, so stoull below cannot overflow.
        if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos)
          return expected;
        const std::uint64_t v = std::stoull(text);
        return v < lo || v > hi ? expected : std::string();
      },
      range);
}

// A results folder: a path that is a directory or nothing yet (the run makes it).
inline CLI::Validator results_folder() {
  return CLI::Validator(
      [](std::string& dir) -> std::string {
        if (dir.empty()) return "expected a directory, got an empty path";
        std::error_code ec;
        return std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)
                   ? dir + " exists and is not a directory"
                   : std::string();
      },
      "DIR");
}

// Reports a bad usage on stderr, "<program>: error: <message> (see <program> --help)"; returns 2.
inline int report_usage(const CLI::App& app, const std::string& message) {
  std::cerr << app.get_name() << ": error: " << message << " (see " << app.get_name() << " --help)\n";
  return kExitUsage;
}

// Parses argv into `app`. Returns the exit code when main is to stop there (0 once --help is
// printed, 2 once a bad usage is reported), nothing when the run goes on.
inline std::optional<int> parse_or_exit(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    return report_usage(app, e.what());
  }
}

}  // namespace criminowl::bench
