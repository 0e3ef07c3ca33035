// harness/io/interrupt_cleanup.hpp: a SIGINT or SIGTERM removes the temporaries of every live
// AtomicFile and ends the process as the signal's; a signal inside an InterruptDeferral waits for
// its end. Each case runs in a forked child (the signal ends it), the parent reads what is left.
// POSIX.
#include <catch2/catch.hpp>

#include <signal.h>
#include <stdlib.h>  // mkdtemp
#include <sys/wait.h>
#include <unistd.h>

#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include "harness/io/atomic_file.hpp"
#include "harness/io/interrupt_cleanup.hpp"

namespace fs = std::filesystem;
namespace h = criminowl::harness;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string name = (fs::temp_directory_path() / "criminowl-interrupt-XXXXXX").string();
    REQUIRE(mkdtemp(name.data()) != nullptr);
    path = name;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.insert(e.path().filename().string());
    return names;
  }
};

// Runs `body` in a child with the cleanup installed and SIGINT/SIGTERM at their default first (the
// test runner's dispositions do not matter); returns the child's wait status. A body that returns
// exits 0.
int in_child(const std::function<void()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    h::install_interrupt_cleanup();
    try {
      body();
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  REQUIRE(pid > 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

bool ended_by(int status, int signo) { return WIFSIGNALED(status) && WTERMSIG(status) == signo; }

}  // namespace

TEST_CASE("interrupt_cleanup: a signal removes every temporary, more than one registry block of them",
          "[harness][interrupt_cleanup]") {
  for (const int signo : {SIGINT, SIGTERM}) {
    TempDir dir;
    const int status = in_child([&] {
      h::AtomicFileSet set;
      for (int i = 0; i < 150; ++i)
        set.add((dir.path / ("frame_" + std::to_string(i) + ".png")).string()).stream() << i;
      h::AtomicFile single((dir.path / "table.csv").string());
      single.stream() << "x\n1\n";
      raise(signo);
    });
    CHECK(ended_by(status, signo));
    CHECK(dir.files().empty());
  }
}

TEST_CASE("interrupt_cleanup: committed files stay, only the temporaries go", "[harness][interrupt_cleanup]") {
  TempDir dir;
  const int status = in_child([&] {
    h::AtomicFile done((dir.path / "done.txt").string());
    done.stream() << "whole\n";
    done.commit();
    h::AtomicFile pending((dir.path / "pending.txt").string());
    pending.stream() << "half";
    raise(SIGTERM);
  });
  CHECK(ended_by(status, SIGTERM));
  CHECK(dir.files() == std::set<std::string>{"done.txt"});
}

TEST_CASE("interrupt_cleanup: a signal inside a deferral waits for its end, then acts",
          "[harness][interrupt_cleanup]") {
  TempDir dir;
  const int status = in_child([&] {
    h::AtomicFile pending((dir.path / "pending.txt").string());
    {
      const h::interrupt::InterruptDeferral defer;
      raise(SIGINT);
      std::ofstream(dir.path / "after-raise") << "still running\n";  // reached: the signal waits
    }
    std::ofstream(dir.path / "after-deferral") << "not reached\n";
  });
  CHECK(ended_by(status, SIGINT));
  CHECK(dir.files() == std::set<std::string>{"after-raise"});
}

TEST_CASE("interrupt_cleanup: a signal that was ignored stays ignored", "[harness][interrupt_cleanup]") {
  TempDir dir;
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGINT, SIG_IGN);
    h::install_interrupt_cleanup();
    h::AtomicFile file((dir.path / "kept.txt").string());
    file.stream() << "written\n";
    raise(SIGINT);
    file.commit();
    _exit(0);
  }
  REQUIRE(pid > 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(dir.files() == std::set<std::string>{"kept.txt"});
}
