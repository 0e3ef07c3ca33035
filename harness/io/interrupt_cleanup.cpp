// The interrupt cleanup (see interrupt_cleanup.hpp).
#include "harness/io/interrupt_cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <new>

#if defined(__unix__) || defined(__APPLE__)
#include <signal.h>
#include <unistd.h>
#define CRIMINOWL_HAS_SIGACTION 1
#endif

namespace criminowl::harness {

namespace {

// A temporary's path as opened (Linux's PATH_MAX: a longer one cannot have been opened).
constexpr std::size_t kPathCapacity = 4096;
// A turntable holds one temporary per frame until its commit: the registry grows by blocks.
constexpr std::size_t kSlotsPerBlock = 64;

enum SlotState : int { kFree = 0, kLive = 1 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathCapacity] = {};
};

struct Block {
  Slot slots[kSlotsPerBlock];
  std::atomic<Block*> next{nullptr};
};

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<Block*>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

// Constant-initialised static storage (the further blocks are never freed): the handler may run
// before main's first AtomicFile and during exit.
Block first_block;
std::mutex registry_mutex;  // between threads that track; the handler never takes it
std::atomic<int> deferrals{0};
std::atomic<int> pending_signal{0};
std::atomic<bool> installed{false};

void remove_temporaries() noexcept {
#ifdef CRIMINOWL_HAS_SIGACTION
  for (Block* block = &first_block; block != nullptr; block = block->next.load())
    for (Slot& slot : block->slots)
      if (slot.state.load() == kLive) ::unlink(slot.path);
#endif
}

#ifdef CRIMINOWL_HAS_SIGACTION
// In the handler: the re-raised signal is blocked until the handler returns, then ends the process.
void remove_and_reraise(int signo) noexcept {
  remove_temporaries();
  ::signal(signo, SIG_DFL);
  ::raise(signo);
}

extern "C" void on_interrupt(int signo) {
  const int saved_errno = errno;
  // Recorded first, then the deferrals read: the last deferral to end either sees this signal or
  // has ended before the read below (and then the handler acts).
  pending_signal.store(signo);
  if (deferrals.load() == 0 && pending_signal.exchange(0) != 0) remove_and_reraise(signo);
  errno = saved_errno;
}
#endif

}  // namespace

void install_interrupt_cleanup() {
#ifdef CRIMINOWL_HAS_SIGACTION
  if (installed.exchange(true)) return;
  for (const int signo : {SIGINT, SIGTERM}) {
    struct sigaction previous = {};
    if (::sigaction(signo, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    struct sigaction action = {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);  // one handler at a time
    sigaddset(&action.sa_mask, SIGTERM);
    action.sa_flags = SA_RESTART;  // a deferred signal lets the interrupted call go on
    ::sigaction(signo, &action, nullptr);
  }
#endif
}

namespace interrupt {

void track(const std::string& temp_path) {
  if (temp_path.size() >= kPathCapacity) return;  // cannot be a path that was opened
  const std::lock_guard<std::mutex> lock(registry_mutex);
  Block* block = &first_block;
  for (;;) {
    for (Slot& slot : block->slots)
      if (slot.state.load() == kFree) {
        std::memcpy(slot.path, temp_path.c_str(), temp_path.size() + 1);
        slot.state.store(kLive);  // after the path: the handler reads a live slot's path whole
        return;
      }
    if (block->next.load() == nullptr) {
      Block* more = new (std::nothrow) Block;
      if (more == nullptr) return;  // untracked: only a signal would leave this temporary behind
      block->next.store(more);
    }
    block = block->next.load();
  }
}

void untrack(const std::string& temp_path) {
  const std::lock_guard<std::mutex> lock(registry_mutex);
  for (Block* block = &first_block; block != nullptr; block = block->next.load())
    for (Slot& slot : block->slots)
      if (slot.state.load() == kLive && temp_path == slot.path) {
        slot.state.store(kFree);
        return;
      }
}

InterruptDeferral::InterruptDeferral() noexcept { deferrals.fetch_add(1); }

InterruptDeferral::~InterruptDeferral() {
  if (deferrals.fetch_sub(1) != 1) return;
#ifdef CRIMINOWL_HAS_SIGACTION
  const int signo = pending_signal.exchange(0);
  if (signo == 0) return;
  remove_temporaries();
  ::signal(signo, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signo);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signo);
  ::_exit(128 + signo);  // not reached: the default action of SIGINT and SIGTERM ends the process
#endif
}

}  // namespace interrupt
}  // namespace criminowl::harness
