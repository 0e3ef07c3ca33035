// criminowl-bench-soak: long runs in one process. Three phases on the shared headless context:
//   checks:  harness::check of a few library functions at small sample counts, gl and gl-frag in
//            turn, a fresh GpuRunner every kChecksPerRunner checks (its programs compiled anew);
//   vk:      the same checks on the vk backend (SPIR-V pipelines on the Vulkan device, made anew
//            with each runner), where a Vulkan device exists (the summary says when it does not);
//   renders: the owl (harness/owl/render.hpp) at 64 x 48, a fresh OwlRenderer (programs, mesh,
//            IBL, AO, bake) every kRendersPerRenderer renders, live and baked wood, dense and sparse
//            bakes in turn;
//   ibl:     harness::run_ibl on a small builtin studio with small maps.
// Before the first phase, then every 5% of each phase (on a group boundary, so that no runner or
// renderer is alive) it samples the resident set (/proc/self/statm) and the live GL objects of each
// kind, counted by asking glIsBuffer, glIsTexture, ... of every name from 1 up (past twice the
// highest name seen): what the driver holds for this process's names, whatever code made them.
//
//   criminowl-bench-soak [--quick] [--out DIR] [--force] [--checks N] [--vk-checks N] [--renders N] [--ibl N]
//
// The bounds (kRssGrowthBoundMiB, flat GL objects) are the issue's: per phase, the resident set grows
// by less than 64 MiB from the sample at 10% of the phase to its end, and every sample of a phase
// counts the GL objects its first did. (Not the start's count: Mesa keeps the last program used on
// each stage referenced after its deletion, until another program takes the stage, so one deleted
// program's name stays alive between samples; a leak grows, that does not.) Results:
// DIR/soak.csv (every sample) and DIR/soak.md (the summary), written together; a --quick run refuses a folder holding a
// full run's results unless
// --force (bench/results_folder.hpp). Exit 0 when every bound holds and every check passed, 1 when
// one did not (the summary says which), 2 for a bad option or an error.
#include <epoxy/gl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "bench/command_line.hpp"
#include "bench/results_folder.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/vk_context.hpp"
#include "harness/gpu/environment.hpp"
#include "harness/gpu/ibl.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/owl/owl_mesh.hpp"
#include "harness/owl/render.hpp"

namespace fs = std::filesystem;
namespace h = criminowl::harness;
using namespace criminowl::bench;
using Clock = std::chrono::steady_clock;

namespace {

const char* const kProgram = "criminowl-bench-soak";

// The bound: generous against allocator noise (glibc's arenas, Mesa's caches warming up),
// far below what a leak of one render target per render (64 x 48 RGBA32F x 4 samples = 192 KiB x 100
// renders) or of one IBL build's maps per build adds up to.
constexpr double kRssGrowthBoundMiB = 64.0;
// Groups: a runner's and a renderer's lifetime. Samples fall on group boundaries.
constexpr int kChecksPerRunner = 10;
constexpr int kRendersPerRenderer = 5;
// Names probed at least up to this (the driver hands out the lowest free name, so a process that
// frees what it makes stays far below).
constexpr GLuint kMinProbedNames = 4096;

const std::vector<std::string> kCheckFunctions = {"safesmoothstep", "gradientnoise", "fbm", "woodBaseDefault"};

struct Args {
  bool quick = false, force = false;
  int checks = 1000, vk_checks = 1000, renders = 100, ibl = 100;
  std::string out;
};

// ---- what is sampled -----------------------------------------------------------------------------

struct GlKind {
  const char* name;
  std::function<bool(GLuint)> is;
};

const std::vector<GlKind>& gl_kinds() {
  static const std::vector<GlKind> kinds = {
      {"buffers", [](GLuint n) { return glIsBuffer(n) == GL_TRUE; }},
      {"textures", [](GLuint n) { return glIsTexture(n) == GL_TRUE; }},
      {"framebuffers", [](GLuint n) { return glIsFramebuffer(n) == GL_TRUE; }},
      {"renderbuffers", [](GLuint n) { return glIsRenderbuffer(n) == GL_TRUE; }},
      {"vertex_arrays", [](GLuint n) { return glIsVertexArray(n) == GL_TRUE; }},
      {"programs", [](GLuint n) { return glIsProgram(n) == GL_TRUE; }},
      {"shaders", [](GLuint n) { return glIsShader(n) == GL_TRUE; }},
      {"queries", [](GLuint n) { return glIsQuery(n) == GL_TRUE; }},
      {"samplers", [](GLuint n) { return glIsSampler(n) == GL_TRUE; }},
  };
  return kinds;
}

struct GlCount {
  std::vector<int> per_kind;
  GLuint highest = 0;  // the highest live name of any kind
  int total() const {
    int t = 0;
    for (int c : per_kind) t += c;
    return t;
  }
};

GlCount count_gl_objects(GLuint& probe_limit) {
  // A deleted program lives on while it is the current one (GL 4.5 section 7.3): not a leak, so
  // it is let go first. Nothing relies on the binding: every pass binds its program.
  glUseProgram(0);
  GlCount count;
  count.per_kind.assign(gl_kinds().size(), 0);
  for (GLuint name = 1; name <= probe_limit; ++name)
    for (size_t k = 0; k < gl_kinds().size(); ++k)
      if (gl_kinds()[k].is(name)) {
        ++count.per_kind[k];
        count.highest = std::max(count.highest, name);
        probe_limit = std::max(probe_limit, 2 * name);
      }
  return count;
}

double rss_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Sample {
  std::string phase;
  int iteration = 0;   // iterations of the phase done
  double seconds = 0;  // since the phase began
  double rss = 0;      // MiB
  GlCount gl;
};

class Sampler {
 public:
  Sample take(const std::string& phase, int iteration, double seconds) {
    Sample s{phase, iteration, seconds, rss_mib(), count_gl_objects(probe_limit_)};
    std::cerr << "soak: " << phase << " " << iteration << ": rss " << fixed(s.rss, 1) << " MiB, " << s.gl.total()
              << " GL objects, " << fixed(seconds, 1) << " s\n";
    samples_.push_back(s);
    return s;
  }
  const std::vector<Sample>& samples() const { return samples_; }

 private:
  GLuint probe_limit_ = kMinProbedNames;
  std::vector<Sample> samples_;
};

// ---- the phases ----------------------------------------------------------------------------------

struct PhaseResult {
  std::string name;
  int iterations = 0;
  double seconds = 0;
  double first_ms = 0, last_ms = 0;  // mean ms per iteration over the first and the last group
  int failed_checks = 0;             // checks phase: rows that did not pass
};

// Runs `iterations` iterations in groups of `group`, step(i, last of its group); samples after the
// group boundaries that are multiples of `every`, and after the last.
template <class Step>
PhaseResult run_phase(Sampler& sampler, const std::string& name, int iterations, int group, int every, Step step) {
  PhaseResult r;
  r.name = name;
  r.iterations = iterations;
  const auto start = Clock::now();
  auto group_start = start;
  std::vector<double> group_ms;
  for (int i = 0; i < iterations; ++i) {
    const bool group_end = (i + 1) % group == 0 || i + 1 == iterations;
    step(i, group_end);
    if (!group_end) continue;
    const int in_group = (i % group) + 1;
    group_ms.push_back(1000.0 * seconds_since(group_start) / in_group);
    if ((i + 1) % every == 0 || i + 1 == iterations) sampler.take(name, i + 1, seconds_since(start));
    group_start = Clock::now();
  }
  r.seconds = seconds_since(start);
  if (!group_ms.empty()) r.first_ms = group_ms.front(), r.last_ms = group_ms.back();
  return r;
}

// `vulkan`: the "vk" phase, every check on vk with a runner that has no GL context.
PhaseResult checks_phase(Sampler& sampler, h::GlContext& gl, const h::ShaderLibrary& library, int iterations, int every,
                         bool vulkan) {
  std::vector<const h::FunctionSpec*> specs;
  for (const auto& name : kCheckFunctions) {
    const h::FunctionSpec* spec = h::library_registry().find(name);
    if (!spec) throw std::runtime_error("the soak's function " + name + " is not registered");
    specs.push_back(spec);
  }
  h::CheckOptions options;
  options.inputs.random = 256;
  options.inputs.grid = 64;
  std::unique_ptr<h::GpuRunner> runner;
  int failed = 0;
  PhaseResult r =
      run_phase(sampler, vulkan ? "vk" : "checks", iterations, kChecksPerRunner, every, [&](int i, bool group_end) {
        if (!runner)
          runner = vulkan ? std::make_unique<h::GpuRunner>(library) : std::make_unique<h::GpuRunner>(gl, library);
        options.backends = {vulkan ? h::Backend::Vk : i % 2 ? h::Backend::GlFrag : h::Backend::Gl};
        options.inputs.seed = uint64_t(i) + 1;
        for (const auto& row : h::check({specs[size_t(i / 2) % specs.size()]}, options, runner.get()))
          if (!row.stats.pass) ++failed;
        if (group_end) runner.reset();
      });
  r.failed_checks = failed;
  return r;
}

h::RenderOptions render_options(int renderer_index) {
  h::RenderOptions o;
  o.env = "builtin";
  o.ibl.face_size = 32;
  o.ibl.prefilter_mips = 6;
  o.ibl.prefilter_samples = 64;
  o.ibl.irradiance_size = 16;
  o.ibl.irradiance_source_size = 16;
  o.ibl.lut_size = 32;
  o.ibl.lut_samples = 512;
  o.ao_settings.directions = 16;
  o.ao_settings.map_size = 128;
  // Live, baked dense, live, baked sparse, ...: every path that makes GL objects.
  o.texture = renderer_index % 2 ? h::TextureSource::Baked : h::TextureSource::Live;
  o.sparse = renderer_index % 4 == 3;
  o.bake_res = 24;
  return o;
}

PhaseResult renders_phase(Sampler& sampler, const h::ShaderLibrary& library, int iterations, int every) {
  h::OwlOptions owl_options;
  owl_options.triangles = 2000;
  owl_options.frames = 3;
  const h::MorphMesh mesh = h::generate_owl(owl_options);
  const h::RenderParams params = h::preset("paper");
  std::unique_ptr<h::OwlRenderer> owl;
  return run_phase(sampler, "renders", iterations, kRendersPerRenderer, every, [&](int i, bool group_end) {
    if (!owl) {
      owl = std::make_unique<h::OwlRenderer>(library);
      owl->set_mesh(mesh);
      owl->prepare(render_options(i / kRendersPerRenderer), params);
    }
    const h::Image image = owl->render(params, float(i % 3), 64, 48);
    if (image.width != 64 || image.height != 48) throw std::runtime_error("a render came back the wrong size");
    if (group_end) owl.reset();
  });
}

PhaseResult ibl_phase(Sampler& sampler, h::GlContext& gl, const h::ShaderLibrary& library, int iterations, int every) {
  const h::Environment env = h::load_environment("builtin", 128);
  h::IblParams params = render_options(0).ibl;
  return run_phase(sampler, "ibl", iterations, 1, every, [&](int i, bool) {
    params.filtered = i % 2 == 0;  // both prefilter paths
    const h::IblMaps maps = h::run_ibl(gl, library, env.image.width, env.image.height, env.image.texels, params);
    if (maps.prefiltered.empty()) throw std::runtime_error("an IBL build made no prefiltered maps");
  });
}

// ---- the verdict ---------------------------------------------------------------------------------

struct Verdict {
  std::string phase;
  double rss_at_tenth = 0, rss_end = 0, growth = 0;
  int gl_first = 0, gl_end = 0, gl_min = 0, gl_max = 0;
  bool rss_ok = false, gl_ok = false;
};

Verdict judge(const std::vector<Sample>& samples, const PhaseResult& phase) {
  std::vector<const Sample*> of;
  for (const auto& s : samples)
    if (s.phase == phase.name) of.push_back(&s);
  Verdict v;
  v.phase = phase.name;
  if (of.empty()) return v;
  // The first sample at or after 10% of the phase: the warm-up (first JIT, caches) is behind it.
  const int tenth = std::max(1, int(std::ceil(0.1 * phase.iterations)));
  const Sample* base = of.back();
  for (const Sample* s : of)
    if (s->iteration >= tenth) {
      base = s;
      break;
    }
  v.rss_at_tenth = base->rss;
  v.rss_end = of.back()->rss;
  v.growth = v.rss_end - v.rss_at_tenth;
  v.gl_first = of.front()->gl.total();
  v.gl_end = of.back()->gl.total();
  v.gl_min = v.gl_max = v.gl_first;
  for (const Sample* s : of) v.gl_min = std::min(v.gl_min, s->gl.total()), v.gl_max = std::max(v.gl_max, s->gl.total());
  v.rss_ok = v.growth < kRssGrowthBoundMiB;
  v.gl_ok = v.gl_min == v.gl_max;
  return v;
}

// ---- the results ---------------------------------------------------------------------------------

std::string mode_line(const Args& a) {
  return std::string(a.quick ? "quick" : "full") + ", " + std::to_string(a.checks) + " checks, " +
         std::to_string(a.vk_checks) + " vk checks, " + std::to_string(a.renders) + " renders, " +
         std::to_string(a.ibl) + " IBL builds";
}

void write_csv(std::ostream& s, const std::vector<Sample>& samples, const Device& d, const Args& a) {
  s << "# Soak: resident set and live GL objects in one process\n# device: " << device_line(d)
    << "\n# mode: " << mode_line(a) << "\nphase,iteration,seconds,rss_mib";
  for (const auto& k : gl_kinds()) s << "," << k.name;
  s << ",gl_total,highest_name\n";
  for (const auto& x : samples) {
    s << x.phase << "," << x.iteration << "," << fixed(x.seconds, 2) << "," << fixed(x.rss, 2);
    for (int c : x.gl.per_kind) s << "," << c;
    s << "," << x.gl.total() << "," << x.gl.highest << "\n";
  }
}

void write_summary(std::ostream& s, const std::vector<PhaseResult>& phases, const std::vector<Verdict>& verdicts,
                   const std::vector<Sample>& samples, const Device& d, const Args& a, double seconds) {
  s << "# criminowl-bench-soak results\n\n"
    << "- GPU: " << d.renderer << "\n- GL: " << d.gl_version << "\n- Vulkan: "
    << (h::vulkan_unavailable_reason().empty() ? h::shared_vulkan_device().info().describe()
                                               : "none (" + h::vulkan_unavailable_reason() + ")")
    << "\n- CPU: " << d.cpu << ", " << d.cores << " hardware threads\n- mode: " << mode_line(a)
    << "\n- date: " << utc_now() << "\n- run time: " << fixed(seconds, 1) << " s\n- start: resident set "
    << fixed(samples.front().rss, 1) << " MiB, " << samples.front().gl.total()
    << " live GL objects (the context made, before any work)\n\n"
    << "Generated by criminowl-bench-soak (bench/soak/soak.cpp); every sample in soak.csv. GL objects are "
       "counted by probing every name with glIsBuffer, glIsTexture, glIsFramebuffer, glIsRenderbuffer, "
       "glIsVertexArray, glIsProgram, glIsShader, glIsQuery and glIsSampler, every 5% of a phase at a group "
       "boundary (no runner or renderer alive). Bounds per phase: resident set growth from the sample at 10% of "
       "the phase to its end under "
    << fixed(kRssGrowthBoundMiB, 0)
    << " MiB; every sample of a phase counts the GL objects its first did. (Mesa keeps the last program "
       "used on each stage referenced after its deletion, until another program takes the stage: one "
       "deleted program's name stays alive between samples.)\n\n"
    << "| phase | iterations | s | ms/iteration, first group | ms/iteration, last group | RSS at 10% (MiB) | "
       "RSS at end (MiB) | growth (MiB) | GL objects first..end (min..max) | verdict |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (size_t i = 0; i < phases.size(); ++i) {
    const auto& p = phases[i];
    const auto& v = verdicts[i];
    std::string verdict = v.rss_ok && v.gl_ok ? "flat" : "";
    if (!v.rss_ok) verdict += "RSS grew past the bound ";
    if (!v.gl_ok) verdict += "GL objects changed ";
    if (p.failed_checks > 0) verdict += "; " + std::to_string(p.failed_checks) + " check rows failed";
    s << "| " << p.name << " | " << p.iterations << " | " << fixed(p.seconds, 1) << " | " << fixed(p.first_ms, 1)
      << " | " << fixed(p.last_ms, 1) << " | " << fixed(v.rss_at_tenth, 1) << " | " << fixed(v.rss_end, 1) << " | "
      << fixed(v.growth, 1) << " | " << v.gl_first << ".." << v.gl_end << " (" << v.gl_min << ".." << v.gl_max << ") | "
      << verdict << " |\n";
  }
}

void print_table(const std::vector<Sample>& samples) {
  std::printf("%-8s %9s %9s %9s", "phase", "iteration", "seconds", "rss MiB");
  for (const auto& k : gl_kinds()) std::printf(" %8.8s", k.name);
  std::printf(" %8s\n", "gl total");
  for (const auto& x : samples) {
    std::printf("%-8s %9d %9.1f %9.1f", x.phase.c_str(), x.iteration, x.seconds, x.rss);
    for (int c : x.gl.per_kind) std::printf(" %8d", c);
    std::printf(" %8d\n", x.gl.total());
  }
}

int run(const Args& args) {
  Options folder_rules;  // refuse_to_overwrite_full_run's view of this run
  folder_rules.quick = args.quick;
  folder_rules.force = args.force;
  if (!args.out.empty()) refuse_to_overwrite_full_run(args.out, folder_rules);
  const auto start = Clock::now();
  h::GlContext& gl = h::shared_headless_context();
  gl.make_current();
  const Device device = detect_device(gl);
  const fs::path dir = args.out.empty() ? default_results_folder(device) : fs::path(args.out);
  refuse_to_overwrite_full_run(dir, folder_rules);
  std::cerr << "soak: " << device_line(device) << "\nsoak: results go to " << dir.string() << "\n";
  const h::ShaderLibrary library;

  // Sampled every 5% of each phase, on its group boundaries.
  const auto every = [](int iterations, int group) {
    const int step = std::max(1, iterations / 20);
    return (step + group - 1) / group * group;
  };
  Sampler sampler;
  sampler.take("start", 0, 0.0);
  std::vector<PhaseResult> phases;
  phases.push_back(checks_phase(sampler, gl, library, args.checks, every(args.checks, kChecksPerRunner), false));
  const std::string no_vulkan = h::vulkan_unavailable_reason();
  if (no_vulkan.empty())
    phases.push_back(checks_phase(sampler, gl, library, args.vk_checks, every(args.vk_checks, kChecksPerRunner), true));
  else
    std::cerr << "soak: no vk phase: " << no_vulkan << "\n";
  phases.push_back(renders_phase(sampler, library, args.renders, every(args.renders, kRendersPerRenderer)));
  phases.push_back(ibl_phase(sampler, gl, library, args.ibl, every(args.ibl, 1)));
  const double seconds = seconds_since(start);

  std::vector<Verdict> verdicts;
  bool pass = true;
  for (const auto& p : phases) {
    verdicts.push_back(judge(sampler.samples(), p));
    pass = pass && verdicts.back().rss_ok && verdicts.back().gl_ok && p.failed_checks == 0;
  }
  print_table(sampler.samples());

  fs::create_directories(dir);
  h::AtomicFileSet files;
  write_csv(files.add((dir / "soak.csv").string()).stream(), sampler.samples(), device, args);
  std::ostringstream summary;
  write_summary(summary, phases, verdicts, sampler.samples(), device, args, seconds);
  files.add((dir / "soak.md").string()).stream() << summary.str();
  files.commit();
  std::cout << "\n" << summary.str() << "\nwrote " << (dir / "soak.csv").string() << " and soak.md\n";
  if (!pass) std::cerr << kProgram << ": a bound did not hold (see the verdict column)\n";
  return pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Long runs in one process: checks, renders and IBL builds, with the resident set and the live GL "
      "objects sampled as they go.",
      kProgram};
  Args args;
  auto* quick = app.add_flag("--quick", args.quick,
                             "50 checks, 50 vk checks, 10 renders, 5 IBL builds (explicit counts still win)");
  app.add_flag("--force", args.force, "With --quick: write even over a full run's results")->needs(quick);
  app.add_option("--checks", args.checks, "Checks on gl and gl-frag (default 1000)")->check(count_in(1, 1000000));
  app.add_option("--vk-checks", args.vk_checks, "Checks on vk, where a Vulkan device exists (default 1000)")
      ->check(count_in(1, 1000000));
  app.add_option("--renders", args.renders, "Renders (default 100)")->check(count_in(1, 100000));
  app.add_option("--ibl", args.ibl, "IBL builds (default 100)")->check(count_in(1, 100000));
  app.add_option("--out", args.out, "Results folder (default: ./criminowl-bench-results/<device-slug>/)")
      ->check(results_folder());
  if (const auto code = parse_or_exit(app, argc, argv)) return *code;
  if (args.quick) {
    if (app.count("--checks") == 0) args.checks = 50;
    if (app.count("--vk-checks") == 0) args.vk_checks = 50;
    if (app.count("--renders") == 0) args.renders = 10;
    if (app.count("--ibl") == 0) args.ibl = 5;
  }
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << kProgram << ": error: " << e.what() << "\n";
    return kExitUsage;
  }
}
