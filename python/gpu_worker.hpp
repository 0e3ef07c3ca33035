// criminowl's Python module: the one thread that does its GL work.
//
// A GL context is current on one thread at a time, and Python may call criminowl from any thread
// (the GIL is released while the GPU works), so every GPU call is handed to this thread, which owns
// the headless context, criminowl's GLSL library and the runners, and waits for it. Calls from
// several Python threads are thereby run one after the other, each on the same context.
//
// The runners cache compiled programs. Library functions share one runner. A user's function (read
// from its GLSL, no mirror) gets a runner of its own per file and signature, made anew when the
// text of the file or of anything it includes changes: an edited shader is recompiled, and two
// overloads of one name are two programs.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/registry.hpp"

namespace criminowl::python {

class GpuWorker {
 public:
  // The process's worker (never destroyed); its thread starts on the first task and makes the
  // context then.
  static GpuWorker& instance();

  // Runs task(runner for spec) on the worker thread and waits; rethrows what the task throws.
  void run(const harness::FunctionSpec& spec, const std::function<void(harness::GpuRunner&)>& task);
  // Runs task(the runner of library functions, those with a mirror) on the worker thread and waits.
  void run_library(const std::function<void(harness::GpuRunner&)>& task);
  // Runs task(context) on the worker thread and waits.
  void run(const std::function<void(harness::GlContext&)>& task);

  // Runs the queued tasks, then releases the runners and the context on the worker thread and
  // joins it (registered with atexit: GL is torn down while the process still has its libraries).
  // A later task starts the thread again.
  void stop();

  // In the child of a fork (os.register_at_fork): the parent's worker thread is not there, so its
  // queue would wait forever; the child gets a worker of its own (the old one, and whatever its
  // mutex held at the fork, is left untouched). When the parent had made its GL context, the
  // child's GL would hang (Mesa's llvmpipe keeps the parent's thread pool, absent in the child):
  // then every GPU task of the child throws, saying so, instead.
  static void forget_after_fork();

  GpuWorker(const GpuWorker&) = delete;
  GpuWorker& operator=(const GpuWorker&) = delete;

 private:
  struct State;  // the context, the library and the runners: the worker thread's alone

  GpuWorker() = default;
  static GpuWorker*& current();
  void post(std::function<void(State&)> job);  // queues the job and waits for it
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void(State&)>> jobs_;
  bool running_ = false, stopping_ = false;
  std::atomic<bool> made_context_{false};  // this process has had a GL context
  bool forked_after_gl_ = false;           // a fork's child whose parent had one
  std::thread thread_;
};

}  // namespace criminowl::python
