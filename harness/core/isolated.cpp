#include "harness/core/isolated.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#if defined(__unix__) || defined(__APPLE__)
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#define CRIMINOWL_HAS_FORK 1
#endif
#ifdef __linux__
#include <sys/prctl.h>
#endif

namespace criminowl::harness {

#ifdef CRIMINOWL_HAS_FORK

namespace {

// The wire format, child to parent: a status byte (0 results, 1 an error message), then
// u64-length-prefixed texts and arrays.
void put(std::string& out, const void* data, size_t bytes) { out.append(static_cast<const char*>(data), bytes); }
void put_u64(std::string& out, uint64_t v) { put(out, &v, sizeof v); }

std::string encode(const Payload& p) {
  std::string out(1, '\0');
  put_u64(out, p.texts.size());
  for (const auto& t : p.texts) {
    put_u64(out, t.size());
    put(out, t.data(), t.size());
  }
  put_u64(out, p.arrays.size());
  for (const auto& a : p.arrays) {
    put_u64(out, a.size());
    put(out, a.data(), a.size() * sizeof(double));
  }
  return out;
}

struct Reader {
  const std::string& in;
  size_t at = 1;
  uint64_t u64() {
    uint64_t v = 0;
    take(&v, sizeof v);
    return v;
  }
  void take(void* out, size_t bytes) {
    if (bytes > in.size() - at) throw IsolationError("the child's answer is truncated");
    if (bytes == 0) return;  // an empty array's data() may be null, which memcpy must not get
    std::memcpy(out, in.data() + at, bytes);
    at += bytes;
  }
};

Payload decode(const std::string& in) {
  Reader r{in};
  Payload p;
  const uint64_t texts = r.u64();
  for (uint64_t i = 0; i < texts; ++i) {
    std::string t(r.u64(), '\0');
    r.take(t.data(), t.size());
    p.texts.push_back(std::move(t));
  }
  const uint64_t arrays = r.u64();
  for (uint64_t i = 0; i < arrays; ++i) {
    const uint64_t n = r.u64();
    if (n > (in.size() - r.at) / sizeof(double)) throw IsolationError("the child's answer is truncated");
    std::vector<double> a(n);
    r.take(a.data(), n * sizeof(double));
    p.arrays.push_back(std::move(a));
  }
  return p;
}

bool write_all(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

Payload run_isolated(const std::function<Payload()>& work, double timeout_seconds, const std::string& what) {
  if (!(timeout_seconds > 0) || !std::isfinite(timeout_seconds))
    throw std::invalid_argument("the timeout of " + what + " must be a positive number of seconds");
  const pid_t parent = ::getpid();
  int fds[2];
  if (::pipe(fds) != 0) throw IsolationError(what + ": cannot make a pipe: " + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw IsolationError(what + ": cannot fork: " + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    // The parent's SIGINT and SIGTERM handler (harness/io/interrupt_cleanup.hpp) removes the
    // parent's temporary files: the child's signals end the child alone.
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
#ifdef __linux__
    // A parent that dies (killed, or ended by a signal the child did not get) takes the child with
    // it, instead of leaving a shader that never ends running on its own. The parent may have died
    // before the request was made: then the child has been handed to another process.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(4);
#else
    (void)parent;
#endif
    std::string answer;
    try {
      answer = encode(work());
    } catch (const std::exception& e) {
      answer = std::string(1, '\1') + e.what();
    } catch (...) {
      answer = std::string(1, '\1') + "unexpected non-standard exception";
    }
    const bool sent = write_all(fds[1], answer);
    ::close(fds[1]);
    ::_exit(sent ? 0 : 3);  // no atexit handlers, no destructors of the parent's objects
  }
  ::close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_seconds);
  std::string answer;
  char buffer[1 << 16];
  bool timed_out = false;
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, int(std::ceil(std::min(left, 3600.0) * 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline is checked at the top
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end: finished or died
    answer.append(buffer, size_t(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    throw IsolationError(what + " did not finish within " + seconds_text(timeout_seconds) +
                         " s (--timeout) and was stopped: a shader that never ends?");
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM))
    throw IsolationError(what + " was interrupted (signal " + std::to_string(WTERMSIG(status)) + ", " +
                         strsignal(WTERMSIG(status)) + ")");
  if (WIFSIGNALED(status))
    throw IsolationError(what + " crashed (signal " + std::to_string(WTERMSIG(status)) + ", " +
                         strsignal(WTERMSIG(status)) + ") in its own process: the driver or the shader failed");
  if (answer.empty())
    throw IsolationError(what + " ended without an answer (exit status " +
                         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  if (answer[0] == '\1') throw IsolationError(answer.substr(1));
  return decode(answer);
}

#else

Payload run_isolated(const std::function<Payload()>& work, double, const std::string&) { return work(); }

#endif

}  // namespace criminowl::harness
