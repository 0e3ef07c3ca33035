// What a SIGINT or SIGTERM leaves behind: no temporary of an AtomicFile (harness/io/atomic_file.hpp)
// and no half-renamed AtomicFileSet. A program's main() installs the handler once:
//
// use:  criminowl::harness::install_interrupt_cleanup();   // before any AtomicFile is made
//
// On either signal the handler unlinks the temporary of every live AtomicFile, restores the
// default action and raises the signal again, so that the process ends as the signal's (a shell
// reports 128 + signo). A signal that arrives while temporaries are being made, renamed or removed
// (an InterruptDeferral is alive on some thread) waits for that step to end: a set's renames are
// never cut in half, so a set is there whole or not at all. A signal that was ignored when the
// handler is installed (a background job of a non-interactive shell ignores SIGINT) stays ignored.
//
// The handler is async-signal-safe: it reads a registry of fixed-size path buffers (blocks of slots
// that are never freed) through lock-free atomics and calls only unlink, signal and raise.
#pragma once

#include <string>

namespace criminowl::harness {

// Installs the handler for SIGINT and SIGTERM (a second call does nothing). POSIX only; elsewhere
// it does nothing.
void install_interrupt_cleanup();

namespace interrupt {

// The registry AtomicFile keeps: a temporary that exists on the disk, by its path as opened. Call
// both inside an InterruptDeferral, together with the creation or removal they record.
void track(const std::string& temp_path);
void untrack(const std::string& temp_path);

// While one is alive (on any thread), SIGINT and SIGTERM wait; the last one to end acts on a signal
// that came meanwhile (removes the temporaries, ends the process). Nests.
class InterruptDeferral {
 public:
  InterruptDeferral() noexcept;
  ~InterruptDeferral();
  InterruptDeferral(const InterruptDeferral&) = delete;
  InterruptDeferral& operator=(const InterruptDeferral&) = delete;
};

}  // namespace interrupt
}  // namespace criminowl::harness
