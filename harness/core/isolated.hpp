// criminowl harness: GPU work of a user's shader in a child process, under a watchdog.
//
// A user's GLSL may loop forever or crash the driver. run_isolated() forks, runs the work in the
// child (which makes its own GL context: the parent must not have one, since a context does not
// survive fork), and reads the child's results back through a pipe while a deadline runs. Past
// the deadline the child is killed and IsolationError names the timeout; a child that dies of a
// signal is reported with it, and the parent, with everything it holds, is unaffected. The child
// ends on SIGINT and SIGTERM without the parent's handlers, and (Linux) dies with its parent.
//
//   Payload got = run_isolated([&] { Payload p; p.arrays.push_back(evaluate(...)); return p; },
//                              60.0, "falloff on gl");
//
// POSIX (fork, pipe, poll, waitpid). Elsewhere the work runs in the calling process, unguarded.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace criminowl::harness {

struct IsolationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the child sends back: text (a renderer string, say) and arrays of doubles.
struct Payload {
  std::vector<std::string> texts;
  std::vector<std::vector<double>> arrays;
};

// Runs `work` in a child process with `timeout_seconds` to finish (> 0). An exception in the child
// comes back as IsolationError with its message; a timeout, a crash or a child that exits without
// an answer too, each saying which, with `what` naming the work.
Payload run_isolated(const std::function<Payload()>& work, double timeout_seconds, const std::string& what);

}  // namespace criminowl::harness
