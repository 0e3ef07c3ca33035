// SIGINT and SIGTERM while `criminowl render --turntable`, `bake --out` and `ibl --out` write their
// files (harness/io/interrupt_cleanup.hpp): the process ends as the signal's, and its folder holds
// no temporary and no output of the interrupted set (or, should the signal come during the set's
// renames, which it waits for, the whole set). The signal is sent as soon as the first temporary
// (".<stem>.tmp-...") appears, so that it lands while the command writes. POSIX.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/cli_support.hpp"
#include "tests/support/gl_skip.hpp"

using namespace criminowl::test;

namespace {

// Long enough for the slowest machine (the sanitized build on two cores) to reach its first file.
constexpr auto kStartTimeout = std::chrono::seconds(240);
constexpr auto kPoll = std::chrono::milliseconds(1);

// The CLI, started in dir.work with stdout and stderr beside it; SIGINT and SIGTERM at their
// default action in the child whatever the test runner ignores (a background job ignores SIGINT).
pid_t start_cli(const Scratch& dir, const std::vector<std::string>& args) {
  std::vector<std::string> argv_text = {CRIMINOWL_CLI};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string work = dir.work.string(), out = (dir.root / "stdout.txt").string(),
                    err = (dir.root / "stderr.txt").string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || chdir(work.c_str()) != 0) _exit(127);
    dup2(o, 1);
    dup2(e, 2);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  REQUIRE(pid > 0);
  return pid;
}

bool is_temporary(const fs::path& path) { return path.filename().string().find(".tmp-") != std::string::npos; }

// Every file under dir.work, as paths relative to it.
std::vector<std::string> files_under(const Scratch& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir.work, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec)) files.push_back(fs::relative(it->path(), dir.work).string());
  return files;
}

bool any_temporary(const Scratch& dir) {
  for (const auto& f : files_under(dir))
    if (is_temporary(f)) return true;
  return false;
}

struct Interrupted {
  bool saw_temporary = false;  // false: the command ended (or the wait timed out) before writing
  int status = 0;
};

// Starts the command, waits for its first temporary, sends `signo`, waits for the end.
Interrupted interrupt_while_writing(const Scratch& dir, const std::vector<std::string>& args, int signo) {
  const pid_t pid = start_cli(dir, args);
  Interrupted r;
  const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (any_temporary(dir)) {
      r.saw_temporary = true;
      break;
    }
    if (waitpid(pid, &r.status, WNOHANG) == pid) return r;  // ended before writing anything
    std::this_thread::sleep_for(kPoll);
  }
  kill(pid, r.saw_temporary ? signo : SIGKILL);
  REQUIRE(waitpid(pid, &r.status, 0) == pid);
  return r;
}

std::string describe(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  return "status " + std::to_string(status);
}

// What the command writes when nothing stops it.
std::vector<std::string> whole_output(const std::vector<std::string>& args) {
  Scratch dir;
  int status = 0;
  REQUIRE(waitpid(start_cli(dir, args), &status, 0) > 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return files_under(dir);
}

// A loaded machine can let the command finish between two polls: it is run again, up to this often.
constexpr int kAttempts = 3;

void check_interrupted(const std::vector<std::string>& args) {
  for (const int signo : {SIGINT, SIGTERM}) {
    for (int attempt = 1;; ++attempt) {
      Scratch dir;
      const Interrupted r = interrupt_while_writing(dir, args, signo);
      INFO(strsignal(signo) << ", attempt " << attempt << ": " << describe(r.status)
                            << "\nstderr: " << contents(dir.root / "stderr.txt"));
      REQUIRE(r.saw_temporary);
      if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0 && attempt < kAttempts) continue;  // too late
      // What a shell reports as 128 + signo: the process ended as the signal's, by its default action.
      CHECK(WIFSIGNALED(r.status));
      CHECK(WTERMSIG(r.status) == signo);
      // No temporary, and no file of the interrupted set: all of it was still in temporaries, unless
      // the signal came during the set's renames, which it waits for (then the set is whole).
      const auto left = files_under(dir);
      std::string listing;
      for (const auto& f : left) listing += " " + f;
      INFO("left behind:" << listing);
      for (const auto& f : left) CHECK_FALSE(is_temporary(f));
      if (!left.empty()) CHECK(left == whole_output(args));
      break;
    }
  }
}

}  // namespace

TEST_CASE("signal cli: SIGINT or SIGTERM during a turntable leaves no frame and no temporary", "[cli][signal][gpu]") {
  if (!gl_context_or_skip()) return;
  // 120 small frames: seconds of frames after the first one's temporary appears.
  check_interrupted(
      {"render", "--width",    "64",    "--height",      "48",          "--triangles", "2000", "--targets",
       "3",      "--ibl-face", "32",    "--ibl-samples", "64",          "--lut-size",  "32",   "--lut-samples",
       "512",    "--no-ao",    "--out", "spin.png",      "--turntable", "120"});
}

TEST_CASE("signal cli: SIGINT or SIGTERM during bake --out leaves an empty folder", "[cli][signal][gpu]") {
  if (!gl_context_or_skip()) return;
  // 128^3 rgba32f: 32 MiB per texture written after the temporaries are made.
  check_interrupted(
      {"bake", "--triangles", "2000", "--points", "100", "--res", "128", "--format", "rgba32f", "--out", "vol"});
}

TEST_CASE("signal cli: SIGINT or SIGTERM during ibl --out leaves an empty folder", "[cli][signal][gpu]") {
  if (!gl_context_or_skip()) return;
  // Eight EXRs, the largest 1536 x 256 RGB float, encoded one after the other.
  check_interrupted(
      {"ibl", "--env", "builtin", "--out", "maps", "--size", "256", "--samples", "16", "--lut-size", "64"});
}
