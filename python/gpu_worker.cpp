#include "python/gpu_worker.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "harness/core/shader.hpp"

namespace criminowl::python {

namespace h = criminowl::harness;

namespace {

// A user function's runner, with the expanded source its programs were compiled from.
struct UserRunner {
  std::string source;
  std::unique_ptr<h::GpuRunner> runner;
};

// A user function by its file and its GLSL signature (the runners key their programs by file and
// name alone, which two overloads share).
std::string user_key(const h::FunctionSpec& spec) {
  std::string key = spec.glsl_include + '\n' + spec.glsl_function() + '(';
  for (size_t i = 0; i < spec.args.size(); ++i) key += (i ? "," : "") + spec.args[i].type.glsl();
  return key + ')';
}

}  // namespace

struct GpuWorker::State {
  // Declared first, so destroyed last: the runners delete their GL objects in it.
  std::unique_ptr<h::GlContext> context;
  std::unique_ptr<h::ShaderLibrary> library;
  std::unique_ptr<h::GpuRunner> shared;
  std::map<std::string, UserRunner> user;

  void open() {
    if (context) {
      context->make_current();
      return;
    }
    context = h::create_headless_context();
    library = std::make_unique<h::ShaderLibrary>();
    shared = std::make_unique<h::GpuRunner>(*context, *library);
  }

  h::GpuRunner& runner_for(const h::FunctionSpec& spec) {
    open();
    if (spec.has_mirror()) return *shared;
    // The text the wrappers will include (the user's directories before criminowl's, as the runner
    // searches): when it differs from the last one compiled, the shader was edited.
    std::vector<std::filesystem::path> dirs = spec.glsl_dirs;
    dirs.insert(dirs.end(), library->directories().begin(), library->directories().end());
    std::string text = h::ShaderLibrary(std::move(dirs))
                           .expand("#version 450 core\n#include \"" + spec.glsl_include + "\"\n", spec.glsl_include)
                           .text;
    UserRunner& entry = user[user_key(spec)];
    if (!entry.runner || entry.source != text) {
      entry.runner = std::make_unique<h::GpuRunner>(*context, *library);
      entry.source = std::move(text);
    }
    return *entry.runner;
  }
};

GpuWorker*& GpuWorker::current() {
  // Never destroyed: a thread of a static object would outlive the interpreter's teardown order.
  static GpuWorker* worker = new GpuWorker;
  return worker;
}

GpuWorker& GpuWorker::instance() { return *current(); }

void GpuWorker::forget_after_fork() {
  const bool parent_had_gl = current()->made_context_;
  current() = new GpuWorker;
  current()->forked_after_gl_ = parent_had_gl;
}

void GpuWorker::run(const h::FunctionSpec& spec, const std::function<void(h::GpuRunner&)>& task) {
  post([&](State& state) { task(state.runner_for(spec)); });
}

void GpuWorker::run_library(const std::function<void(h::GpuRunner&)>& task) {
  post([&](State& state) {
    state.open();
    task(*state.shared);
  });
}

void GpuWorker::run(const std::function<void(h::GlContext&)>& task) {
  post([&](State& state) {
    state.open();
    task(*state.context);
  });
}

void GpuWorker::post(std::function<void(State&)> job) {
  if (forked_after_gl_)
    throw std::runtime_error(
        "criminowl: this process was forked after its parent made a GL context, which does not work in "
        "the child; start worker processes with multiprocessing's \"spawn\" or \"forkserver\" method, or "
        "fork before the first GPU call (the CPU backends work in the child)");
  std::packaged_task<void(State&)> task(std::move(job));
  std::future<void> done = task.get_future();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) {
      running_ = true;
      stopping_ = false;
      thread_ = std::thread([this] { loop(); });
    }
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  done.get();
}

void GpuWorker::loop() {
  State state;
  for (;;) {
    std::packaged_task<void(State&)> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) {
        running_ = false;  // a task posted from now on starts a new thread
        break;
      }
      task = std::move(jobs_.front());
      jobs_.pop_front();
    }
    task(state);  // an exception is kept in the task's future
    if (state.context) made_context_ = true;
  }
}

void GpuWorker::stop() {
  std::thread thread;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
    stopping_ = true;
    thread = std::move(thread_);
  }
  wake_.notify_all();
  thread.join();
}

}  // namespace criminowl::python
