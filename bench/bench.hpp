// criminowl-bench: the pieces the sections share. A section measures one family of knobs and
// returns its tables; main.cpp writes each table as a CSV (device named in its header) and all of
// them into summary.md; bench/plot.py draws the trade curves from the CSVs.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace criminowl::owl {
struct MorphMesh;
}  // namespace criminowl::owl

namespace criminowl::harness {
class GlContext;
class ShaderLibrary;
struct RenderOptions;
using owl::MorphMesh;
}  // namespace criminowl::harness

namespace criminowl::bench {

// A bad option or value: main prints "criminowl-bench: error: <what>" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The machine every figure came from.
struct Device {
  std::string renderer, gl_version, cpu;
  unsigned cores = 0;
  std::string slug;  // results folder name: "llvmpipe-llvm15", "nvidia-geforce-rtx-4090"
};

// The current context's renderer and this machine's CPU (bench/device.cpp).
Device detect_device(const harness::GlContext& gl);

// "<renderer> | <GL version> | <CPU> (<n> threads)": the device line of each CSV and of the progress.
std::string device_line(const Device& d);

// A table of one section: one CSV (name.csv) and one markdown table in the summary.
struct Table {
  std::string name;   // file stem, also the plot's key: "datasheet", "ibl_prefilter"
  std::string title;  // summary heading
  std::string note;   // one paragraph under the heading: what was measured and how
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  void add(std::vector<std::string> row);  // throws std::logic_error on a wrong field count
};

struct Options {
  bool quick = false;
  bool force = false;             // a --quick run may write over a full run's results
  int repeats = 5;                // timed repetitions after one warm-up
  std::vector<std::string> only;  // sections to run; empty: all
  std::string out;                // results folder; empty: default_results_folder (bench/results_folder.hpp)
  std::string env;                // IBL environment spec (harness/gpu/environment.hpp)
  std::string fastnoiselite;      // FastNoiseLite.h for the cpu section's side-by-side noise; empty: none
};

// What a section gets. `figures` is a blackboard for numbers one section's table quotes from
// another's (the pairs table takes the SH9 and irradiance figures of the IBL section).
struct Context {
  const Options& options;
  const Device& device;
  harness::GlContext& gl;
  const harness::ShaderLibrary& library;
  std::map<std::string, double>& figures;
};

using Section = std::function<std::vector<Table>(Context&)>;

// ---- timing ---------------------------------------------------------------------------------------

// Median and spread of repeated timings, in seconds.
struct Timing {
  double median = 0, min = 0, max = 0;
  int runs = 0;
  std::string clock;  // "timer-query" or "glfinish-wall" (GPU), "wall" (CPU)
};

Timing summarize(std::vector<double> seconds, std::string clock);

// GPU work timed both ways: a GL_TIME_ELAPSED query and glFinish-bracketed wall time.
struct GpuTimes {
  Timing query, wall;
  // Every query read at least 1 us: llvmpipe reads 0 (compute) or 1 ns (anything), which times
  // nothing; a real GPU's timer reads the work.
  bool query_valid = false;
  const Timing& best() const { return query_valid ? query : wall; }
};

// Times GPU work: `warmup` untimed runs, then `repeats` timed ones, each bracketed by the query
// and by glFinish on the wall clock.
GpuTimes time_gpu(const std::function<void()>& work, int warmup, int repeats);

// Times CPU work on the wall clock (work that ends in a read-back is CPU-visible time too).
Timing time_wall(const std::function<void()>& work, int warmup, int repeats);

double seconds_since(std::chrono::steady_clock::time_point start);

// Progress to stderr: "bench: <section>: <text>".
void progress(const std::string& section, const std::string& text);

// Number formatting for the tables: %.4g, fixed digits, and MiB.
std::string num(double v, int significant = 4);
std::string fixed(double v, int digits);
std::string mib(double bytes);

// The procedural owl (one target, the rest pose) every bake and render of the run uses, made once:
// the default 40000-triangle budget, 6000 for --quick.
const harness::MorphMesh& owl_rest_mesh(bool quick);
// The owl renders' scene options: the run's --env, and for --quick small IBL maps and AO.
harness::RenderOptions owl_render_options(const Options& options);

// ---- sections -------------------------------------------------------------------------------------
std::vector<Table> datasheet_section(Context& context);
std::vector<Table> ibl_section(Context& context);
std::vector<Table> cpu_section(Context& context);
std::vector<Table> bake_section(Context& context);
std::vector<Table> render_section(Context& context);
std::vector<Table> aa_section(Context& context);
// The fast and accurate variants side by side, from the figures the datasheet and ibl sections
// left (a pair whose figures are missing is left out).
Table pairs_table(const std::map<std::string, double>& figures);
// The headline comparisons from the figures: filtered IS at 64 samples against plain at
// 1024, sparse against dense memory per bake resolution (rows whose figures are missing are left out).
Table headline_table(const std::map<std::string, double>& figures);

// The Google Benchmark half of the cpu section (bench/cpu_micro.cpp, built at -O3 for this CPU).
struct CpuRate {
  std::string kernel;  // "gradientnoise", "fbm6", "wood"
  std::string path;    // "scalar", "batch"
  std::string scalar;  // "float", "double"
  int threads = 1;
  double msamples_per_s = 0;  // median over the repetitions
  double min = 0, max = 0;
  int repetitions = 0;
};
std::vector<CpuRate> run_cpu_micro(bool quick, int repeats, int cores);

// The side-by-side CPU noise (bench/section_cpu_peers.cpp): bench/peer/noise_peers.cpp built with
// this build's compiler at -O3 and at -O3 -march=native (with FastNoiseLite when
// options.fastnoiselite names it) and run; its rates and the hash statistics as two tables
// ("cpu_noise_peers", "noise_hash"), and the ratios to FastNoiseLite as figures for the headline.
// No table (a progress line says why) where the source tree or the compiler is not there.
std::vector<Table> noise_peer_tables(Context& context);

}  // namespace criminowl::bench
