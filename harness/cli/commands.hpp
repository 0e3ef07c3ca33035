// criminowl CLI: the commands, apart from their argument parsing (main.cpp), so that each reads as
// what it does. Every command returns the process exit code; errors are thrown (main.cpp reports
// them and exits 2).
#pragma once

#include <cstdint>
#include <cstddef>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace criminowl::cli {

// A request the CLI cannot carry out as asked: unknown function or backend, missing argument.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Exit codes: 0 success, 1 a check failed its tolerance, 2 any error (usage, input, GL).
constexpr int exit_ok = 0;
constexpr int exit_check_failed = 1;
constexpr int exit_error = 2;

// A user's GLSL function (--source FILE --function NAME [--signature S] [--include-dir DIR...]).
struct SourceArgs {
  std::string file;  // none when empty: the function is the library's
  std::string function;
  std::string signature;
  std::vector<std::string> include_dirs;
  // The GPU work of a --source function runs in a child process that is stopped after this many
  // seconds: a shader that never ends, or crashes the driver, cannot take the CLI with it.
  double timeout = 60;
};

struct EvalArgs {
  bool list = false;
  std::string function;
  std::string backend;  // cpu64 for a library function, gl for a --source one, when empty
  std::string in = "-";
  std::string out = "-";
  SourceArgs source;
};

struct CheckArgs {
  std::vector<std::string> functions;  // all when empty
  size_t samples = 1000000;
  uint64_t seed = 1;
  std::vector<std::string> backends;  // default_backends() when empty (gl and gl-frag for --source)
  bool differential = false;          // list the inputs where gl (or gl-frag) and vk disagree; fail on any
  std::string csv;                    // no CSV when empty
  std::string expected;               // a CSV of inputs and expected outputs: the reference
  std::string tolerance;              // "ulp:N,abs:X,rel:X": overrides the registered one
  size_t search = 0;                  // --search N: hill-climb N evaluations for the worst cases (0: none)
  SourceArgs source;
};

// `eval --list`: name TAB input columns TAB output columns TAB summary, one line per function.
int list_functions(std::ostream& out);
// `eval NAME` or `eval --source FILE --function NAME`: evaluates the function on every row of a
// CSV and writes the results as CSV.
int eval(const EvalArgs& args);
// `check`: the accuracy table of the functions on the backends, against cpu64, or against the
// values of an --expected CSV (a library function's, or a --source function's).
int check(const CheckArgs& args, std::ostream& out);
// `info`: the headless GL context and where the GLSL sources are found.
int info(std::ostream& out);

}  // namespace criminowl::cli
