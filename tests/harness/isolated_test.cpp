// The watchdog (harness/core/isolated.hpp): work in a child process comes back whole, and a child
// that never ends, crashes, throws or exits without an answer is reported, the caller unaffected.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>
#include <stdexcept>
#include <string>

#include "harness/core/isolated.hpp"

using namespace criminowl::harness;
using Catch::Matchers::Contains;

namespace {
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const IsolationError& e) {
    return e.what();
  }
  return "no IsolationError";
}
}  // namespace

TEST_CASE("isolated: texts and arrays come back bit for bit, tens of megabytes through the pipe", "[isolated]") {
  const Payload got = run_isolated(
      [] {
        Payload p;
        p.texts = {"renderer", std::string("\0binary\n", 8)};
        p.arrays.push_back(std::vector<double>(4 << 20));  // 32 MiB: the parent reads while the child writes
        for (size_t i = 0; i < p.arrays[0].size(); ++i) p.arrays[0][i] = double(i) * 0.5;
        p.arrays.push_back({-0.0, 1e-310, INFINITY});
        p.arrays.emplace_back();
        return p;
      },
      60, "a payload");
  REQUIRE(got.texts.size() == 2);
  CHECK(got.texts[1] == std::string("\0binary\n", 8));
  REQUIRE(got.arrays.size() == 3);
  REQUIRE(got.arrays[0].size() == size_t(4 << 20));
  CHECK(got.arrays[0][12345] == 6172.5);
  CHECK(std::signbit(got.arrays[1][0]));
  CHECK(got.arrays[1][1] == 1e-310);
  CHECK(got.arrays[2].empty());
}

TEST_CASE("isolated: work past the timeout is stopped, and the caller goes on", "[isolated]") {
  const auto start = std::chrono::steady_clock::now();
  const std::string error = error_of([] {
    run_isolated(
        [] {
          for (;;) ::pause();
          return Payload{};
        },
        0.5, "endless work");
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK_THAT(error, Contains("endless work did not finish within 0.5 s (--timeout) and was stopped"));
  CHECK(seconds < 5);
  // The next run is unaffected.
  CHECK(run_isolated([] { return Payload{{"fine"}, {}}; }, 10, "after").texts.at(0) == "fine");
}

TEST_CASE("isolated: a crash, an exception and a silent exit are each reported", "[isolated]") {
  CHECK_THAT(error_of([] {
               run_isolated(
                   [] {
                     ::raise(SIGSEGV);
                     return Payload{};
                   },
                   10, "crashing work");
             }),
             Contains("crashing work crashed (signal 11"));
  CHECK_THAT(error_of([] {
               run_isolated([]() -> Payload { throw std::runtime_error("shader.glsl:3: syntax error"); }, 10, "w");
             }),
             Contains("shader.glsl:3: syntax error"));
  CHECK_THAT(error_of([] {
               run_isolated(
                   [] {
                     ::_exit(0);
                     return Payload{};
                   },
                   10, "silent work");
             }),
             Contains("silent work ended without an answer"));
  CHECK_THROWS_AS(run_isolated([] { return Payload{}; }, 0, "zero"), std::invalid_argument);
}

TEST_CASE("isolated: the child dies with its parent, and its signals are its own", "[isolated]") {
  // A parent (forked here) runs endless work under a watchdog of an hour, the child writes its pid
  // down, and the parent is killed: the child must not go on running.
  char path[] = "/tmp/criminowl-isolated-XXXXXX";
  const int fd = ::mkstemp(path);
  REQUIRE(fd >= 0);
  ::close(fd);
  const pid_t parent = ::fork();
  REQUIRE(parent >= 0);
  if (parent == 0) {
    try {
      run_isolated(
          [&] {
            const std::string pid = std::to_string(::getpid()) + "\n";
            const int out = ::open(path, O_WRONLY | O_TRUNC);
            if (out >= 0 && ::write(out, pid.data(), pid.size()) == ssize_t(pid.size())) ::close(out);
            for (;;) ::pause();
            return Payload{};
          },
          3600, "endless work");
    } catch (...) {
    }
    ::_exit(0);
  }
  auto read_pid = [&] {
    std::ifstream in(path);
    long pid = 0;
    in >> pid;
    return pid_t(pid);
  };
  // Alive: a /proc entry that is not a zombie (the reaper of an orphan may be slow, or absent in a
  // container, so a dead child can linger as a zombie).
  auto alive = [](pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return false;
    const size_t close = line.rfind(')');
    return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  pid_t child = 0;
  while ((child = read_pid()) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(child > 0);
  CHECK(alive(child));
  ::kill(parent, SIGKILL);
  int status = 0;
  ::waitpid(parent, &status, 0);
  while (alive(child) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK_FALSE(alive(child));
  if (alive(child)) ::kill(child, SIGKILL);
  ::unlink(path);

  // A SIGTERM to the child alone is named as an interruption, not as a crash.
  CHECK_THAT(error_of([] {
               run_isolated(
                   [] {
                     ::kill(::getpid(), SIGTERM);
                     for (;;) ::pause();
                     return Payload{};
                   },
                   10, "terminated work");
             }),
             Contains("terminated work was interrupted (signal 15"));
}
