// Fuzz target cli: the command line's parse (harness/cli/cli_app.hpp, build_app and CLI11's
// App::parse) as main.cpp runs it, for every command, without running the command: what `--help`
// would print is formatted too (into a string).
//
// Input: the arguments after "criminowl", separated by NUL or newline. Documented errors:
// CLI::ParseError (CLI::CallForHelp and its kin included).
#pragma once

#include <CLI/CLI.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "harness/cli/cli_app.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

inline int fuzz_cli(const uint8_t* data, size_t size) {
  std::vector<std::string> words = split(as_text(data, size), std::string_view("\0\n", 2));
  words.insert(words.begin(), "criminowl");
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  CLI::App app;
  cli::CliArgs args;
  (void)cli::build_app(app, args);
  try {
    app.parse(int(words.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;
    (void)app.exit(e, out, err);  // main's answer: the help, or the message
  }
  return 0;
}

}  // namespace criminowl::fuzz
