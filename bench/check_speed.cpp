// criminowl-bench-check-speed: how long checking one function over N inputs on a backend takes,
// generation, dispatch, read-back and error analysis together, with the shader compile timed
// apart. The foundation's goal: 1e6 inputs on `gl` within 2 s on llvmpipe on the 2-core machine,
// and the same 2 s on `vk`. For vk, the time glslang takes to make the SPIR-V and the SPIR-V's size
// are printed apart from the compile (which there includes the driver's pipeline build).
// With --derived, the same check against the derived envelope (Tolerance::derived(): the mirror on
// criminowl::bound::Derived for every sample, then compare_derived) is timed beside it, in the same
// run: issue 15's goal is at most 5 times the plain check's time for a pattern function.
//
//   criminowl-bench-check-speed [--samples N] [--repeats R] [--function NAME]... [--backend B]... [--derived] [--quick]
//
// Exit 0 (and for --help), 2 with "criminowl-bench-check-speed: error: ..." for a bad option or a
// failure (bench/command_line.hpp).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "bench/command_line.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/codegen.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/spirv.hpp"
#include "harness/core/vk_context.hpp"

using namespace criminowl::harness;
using criminowl::bench::count_in;
using criminowl::bench::kExitUsage;
using Clock = std::chrono::steady_clock;

namespace {

const char* const kProgram = "criminowl-bench-check-speed";

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Args {
  size_t samples = 1000000, repeats = 5;
  bool quick = false, derived = false;
  std::vector<std::string> functions, backends;
};

const CLI::Validator kFunction(
    [](std::string& name) -> std::string {
      return library_registry().find(name) ? std::string()
                                           : "unknown function \"" + name + "\" (criminowl eval --list names them)";
    },
    "NAME");

const CLI::Validator kBackend(
    [](std::string& name) -> std::string {
      return parse_backend(name) ? std::string()
                                 : "unknown backend \"" + name + "\" (expected gl, gl-frag, vk, cpu32 or cpu64)";
    },
    "B");

void add_options(CLI::App& app, Args& a) {
  // 1e8 inputs is 100 times the goal's count and still fits in memory with its cpu64 reference.
  app.add_option("--samples", a.samples,
                 "Seeded random inputs per function and backend (default 1000000; --quick 100000)")
      ->check(count_in(1, 100000000));
  app.add_option("--repeats", a.repeats, "Timed repetitions, the median reported (default 5; --quick 3)")
      ->check(count_in(1, 1000));
  app.add_option("--function", a.functions, "A function to time, repeatable (default: every registered function)")
      ->allow_extra_args(false)
      ->check(kFunction);
  app.add_option("--backend", a.backends,
                 "gl, gl-frag, vk, cpu32 or cpu64, repeatable or comma-separated (default: gl, gl-frag, cpu32, and vk "
                 "where a Vulkan device exists)")
      ->allow_extra_args(false)
      ->delimiter(',')
      ->check(kBackend);
  app.add_flag(
      "--derived", a.derived,
      "Also time the check against the derived envelope (--tolerance derived): deriving it, and the comparison, "
      "beside the plain check, and their ratio");
  app.add_flag("--quick", a.quick, "Fewer inputs and repetitions (explicit --samples and --repeats still win)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Time checking each function over N inputs on each backend: compile, generate, evaluate, compare.",
               kProgram};
  Args args;
  add_options(app, args);
  if (const auto code = criminowl::bench::parse_or_exit(app, argc, argv)) return *code;
  if (args.quick && app.count("--samples") == 0) args.samples = 100000;
  if (args.quick && app.count("--repeats") == 0) args.repeats = 3;
  const size_t samples = args.samples, repeats = args.repeats;
  std::vector<Backend> backends;
  for (const auto& b : args.backends) backends.push_back(*parse_backend(b));
  std::string no_vulkan;
  if (backends.empty()) {
    backends = {Backend::Gl, Backend::GlFrag, Backend::Cpu32};
    no_vulkan = vulkan_unavailable_reason();
    if (no_vulkan.empty()) backends.push_back(Backend::Vk);
  }
  const Registry& registry = library_registry();
  std::vector<const FunctionSpec*> specs;
  if (args.functions.empty()) specs = registry.all();
  for (const auto& n : args.functions) specs.push_back(registry.find(n));

  // Mesa's on-disk shader cache would make every compile after the first look free.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  try {
    GlContext& context = shared_headless_context();
    ShaderLibrary library;
    std::printf("device: %s\n", context.describe().c_str());
    if (std::find(backends.begin(), backends.end(), Backend::Vk) != backends.end())
      std::printf("vulkan: %s\n", shared_vulkan_device().info().describe().c_str());
    else if (!no_vulkan.empty())
      std::printf("vulkan: none (%s): vk left out\n", no_vulkan.c_str());
    std::printf("samples: %zu, repeats: %zu (median reported)\n\n", samples, repeats);
    std::printf("%-18s %-8s %12s %12s %12s %12s %10s %10s %10s", "function", "backend", "compile ms", "generate ms",
                "evaluate ms", "compare ms", "total s", "spirv ms", "spirv KiB");
    if (args.derived) std::printf(" %12s %12s %12s %10s", "derive ms", "d-compare ms", "derived s", "ratio");
    std::printf("\n");
    for (const FunctionSpec* spec : specs) {
      for (Backend backend : backends) {
        GpuRunner gpu(context, library);  // fresh: the compile is measured each time
        // Compile: link, then one single-sample run, since drivers (llvmpipe among them) JIT the
        // program at its first dispatch or draw rather than at link time.
        // vk: glslang's SPIR-V alone, timed and weighed apart (prepare below makes it again, with the
        // pipeline, inside the compile time).
        std::string spirv_ms = "-", spirv_kib = "-";
        if (backend == Backend::Vk) {
          const auto s0 = Clock::now();
          const auto words = compile_compute_spirv(
              library.expand(compute_wrapper(*spec, ComputeTarget::Vulkan), "<vulkan compute wrapper>"), spec->name);
          char text[32];
          std::snprintf(text, sizeof text, "%.1f", seconds_since(s0) * 1e3);
          spirv_ms = text;
          std::snprintf(text, sizeof text, "%.1f", double(words.size() * 4) / 1024.0);
          spirv_kib = text;
        }
        auto t0 = Clock::now();
        gpu.prepare(*spec, backend);
        InputOptions one;
        one.random = 1;
        one.grid = 0;
        one.extremes = false;
        evaluate(*spec, backend, make_inputs(*spec, one), &gpu);
        const double compile = seconds_since(t0);
        std::vector<double> gen, eval, cmp, total, derive, derived_cmp, derived_total;
        FunctionSpec derived_spec = *spec;
        derived_spec.error_tolerance = Tolerance::derived();
        InputOptions options;
        options.random = samples;
        options.grid = 0;
        options.extremes = false;
        for (size_t r = 0; r < repeats; ++r) {
          t0 = Clock::now();
          const InputSet inputs = make_inputs(*spec, options);
          const double g = seconds_since(t0);
          auto t1 = Clock::now();
          const auto out = evaluate(*spec, backend, inputs, &gpu);
          const double e = seconds_since(t1);
          t1 = Clock::now();
          const auto ref = evaluate(*spec, Backend::Cpu64, inputs, nullptr);
          const ErrorStats stats = compare(*spec, inputs, out, ref);
          const double c = seconds_since(t1);
          if (!stats.pass)
            std::fprintf(stderr, "warning: %s on %s does not pass\n", spec->name.c_str(),
                         backend_name(backend).c_str());
          gen.push_back(g);
          eval.push_back(e);
          cmp.push_back(c);
          total.push_back(g + e + c);
          if (!args.derived) continue;
          // The derived check on the same inputs and GPU results: the envelope, then the cpu64
          // reference and the comparison against the envelope (what check --tolerance derived does
          // beyond the plain check: generating and evaluating are the same).
          t1 = Clock::now();
          const Envelope envelope = derive_envelope(derived_spec, inputs);
          const double d = seconds_since(t1);
          t1 = Clock::now();
          const auto derived_ref = evaluate(derived_spec, Backend::Cpu64, inputs, nullptr);
          const ErrorStats derived_stats = compare_derived(derived_spec, inputs, out, derived_ref, envelope);
          const double dc = seconds_since(t1);
          if (!derived_stats.pass)
            std::fprintf(stderr, "warning: %s on %s is outside its derived envelope\n", spec->name.c_str(),
                         backend_name(backend).c_str());
          derive.push_back(d);
          derived_cmp.push_back(dc);
          derived_total.push_back(g + e + d + dc);
        }
        std::printf("%-18s %-8s %12.1f %12.1f %12.1f %12.1f %10.3f %10s %10s", spec->name.c_str(),
                    backend_name(backend).c_str(), compile * 1e3, median(gen) * 1e3, median(eval) * 1e3,
                    median(cmp) * 1e3, median(total), spirv_ms.c_str(), spirv_kib.c_str());
        // The ratio of the medians of one run's repetitions (each repetition times both).
        if (args.derived)
          std::printf(" %12.1f %12.1f %12.3f %10.2f", median(derive) * 1e3, median(derived_cmp) * 1e3,
                      median(derived_total), median(derived_total) / median(total));
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory (fewer --samples will fit)\n", kProgram);
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", kProgram, e.what());
    return kExitUsage;
  }
  return 0;
}
