// criminowl-bench: the speed/accuracy trade of every knob of the library, measured on whatever GL
// the machine has, as CSVs (one per table), summary.md, run.json and, through bench/plot.py, PNG
// plots. The sections and the options are in the usage below (kFooter, add_options); where the
// results go, and why a quick run never writes over a full one, in bench/results_folder.hpp.
// Progress goes to stderr; exit 0 when every section ran (and for --help), 2 with
// "criminowl-bench: error: ..." otherwise (a bad option before any work; a failed section leaves
// the folder as it was).
#include <fstream>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "bench/bench.hpp"
#include "bench/command_line.hpp"
#include "bench/results_folder.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/shader.hpp"
#include "harness/gpu/environment.hpp"

namespace fs = std::filesystem;
using namespace criminowl::bench;
namespace h = criminowl::harness;

namespace {

const std::vector<std::pair<std::string, Section>>& sections() {
  static const std::vector<std::pair<std::string, Section>> all = {
      {"datasheet", datasheet_section}, {"ibl", ibl_section},       {"cpu", cpu_section},
      {"bake", bake_section},           {"render", render_section}, {"aa", aa_section}};
  return all;
}

std::string section_list() {
  std::string s;
  for (const auto& [name, fn] : sections()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

// The studio HDRI the published figures used, where this build ships it: beside the GLSL library
// (an install's share/criminowl/hdri/, a checkout's tests/data/hdri/); else the procedural studio,
// so that the binary needs no source tree.
std::string default_environment() {
  fs::path glsl;
  try {
    glsl = h::default_glsl_directory().lexically_normal();
  } catch (const std::exception&) {
    return "builtin";  // the GLSL library's own error comes, with its advice, when a section needs it
  }
  if (glsl.filename().empty()) glsl = glsl.parent_path();
  std::error_code ec;
  for (const fs::path& studio :
       {glsl.parent_path() / "hdri" / "studio.exr", glsl.parent_path() / "tests" / "data" / "hdri" / "studio.exr"})
    if (fs::is_regular_file(studio, ec)) return studio.string();
  return "builtin";
}

const CLI::Validator kSection(
    [](std::string& name) -> std::string {
      const bool known =
          std::any_of(sections().begin(), sections().end(), [&](const auto& s) { return s.first == name; });
      return known ? std::string() : "unknown section \"" + name + "\" (expected " + section_list() + ")";
    },
    "SECTION");

// harness/gpu/environment.hpp reads the spec; here only whether a file spec names an existing file.
const CLI::Validator kEnvironment(
    [](std::string& spec) -> std::string {
      if (spec == "builtin" || spec.rfind("uniform:", 0) == 0) return {};
      std::error_code ec;
      return fs::is_regular_file(spec, ec)
                 ? std::string()
                 : "expected an existing image file, builtin or uniform:R,G,B, got \"" + spec + "\"";
    },
    "SPEC");

const char* const kFooter =
    R"(Sections: datasheet (GPU ns per evaluation and max ULP of every function), ibl (prefilter samples,
plain vs filtered IS, LUT size, irradiance vs SH9), cpu (Google Benchmark Msamples/s; CPU vs GPU
bake), bake (resolution x format x layout) and render (the owl's frame time and image error).

Results: DIR/<table>.csv, DIR/summary.md and DIR/run.json (mode, date, device, renderer, ...).
A --quick run refuses a folder holding a full run's results unless --force. The committed figures
of a device are rewritten only on purpose, by a full run from the checkout's root:
  criminowl-bench --out bench/results/<device-slug> --env tests/data/hdri/studio.exr
(<device-slug> as in the default folder's name, from GL_RENDERER: llvmpipe-llvm15.) The published
figures use the studio HDRI, which is the default wherever one is found beside the GLSL library;
summary.md and run.json name the environment each run used.
)";

void add_options(CLI::App& app, Options& o) {
  auto* quick =
      app.add_flag("--quick", o.quick,
                   "Small sizes (every function at 2^16 inputs, 32^3 bakes, a tiny render): < 2 min on llvmpipe");
  app.add_flag("--force", o.force, "With --quick: write even over a full run's results")->needs(quick);
  app.add_option("--only", o.only, "Comma-separated sections: " + section_list() + " (default: all)")
      ->allow_extra_args(false)
      ->delimiter(',')
      ->check(kSection);
  app.add_option("--out", o.out, "Results folder (default: ./criminowl-bench-results/<device-slug>/)")
      ->check(results_folder());
  app.add_option("--repeats", o.repeats, "Timed repetitions after one warm-up (default 5; with --quick 3)")
      ->check(count_in(1, 1000));
  app.add_option("--env", o.env,
                 "IBL environment: FILE.exr, builtin or uniform:R,G,B (default: studio.exr beside the GLSL library, "
                 "share/criminowl/hdri/ or a checkout's tests/data/hdri/; else builtin)")
      ->check(kEnvironment);
  app.add_option("--fastnoiselite", o.fastnoiselite,
                 "FastNoiseLite.h (Cpp/FastNoiseLite.h of github.com/Auburn/FastNoiseLite): the cpu section adds its "
                 "Perlin 3D to the side-by-side noise table (built with this build's compiler, -O3 and -O3 "
                 "-march=native)")
      ->check(CLI::ExistingFile);
  app.footer(kFooter);
}

// The defaults that depend on other options or on where this build lives.
void finish_options(const CLI::App& app, Options& o) {
  if (o.quick && app.count("--repeats") == 0) o.repeats = 3;
  if (o.env.empty()) o.env = default_environment();
  if (!o.fastnoiselite.empty()) {
    // Named in a -D string and included: a quote, a backslash or a newline would end it early.
    if (o.fastnoiselite.find_first_of("\"\\\n") != std::string::npos)
      throw UsageError("--fastnoiselite: \"" + o.fastnoiselite + "\": a path with a quote, backslash or newline");
    std::ifstream in(o.fastnoiselite);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("class FastNoiseLite") == std::string::npos)
      throw UsageError("--fastnoiselite: " + o.fastnoiselite + " is not FastNoiseLite.h (no class FastNoiseLite)");
  }
  // A bad file or spec fails here, before any work.
  try {
    h::load_environment(o.env, 64);
  } catch (const std::exception& e) {
    throw UsageError(std::string("--env: ") + e.what());
  }
}

int run(const Options& options) {
  // An explicit folder is checked before the GL context is made; the default one needs the device.
  if (!options.out.empty()) refuse_to_overwrite_full_run(options.out, options);
  // Mesa's on-disk shader cache stays on: a bake or a renderer builds its programs on each call,
  // and after the warm-up the cache hands them back as an application that builds once sees.
  const auto start = std::chrono::steady_clock::now();
  h::GlContext& gl = h::shared_headless_context();
  gl.make_current();
  const Device device = detect_device(gl);
  const fs::path dir = options.out.empty() ? default_results_folder(device) : fs::path(options.out);
  refuse_to_overwrite_full_run(dir, options);
  progress("device", device_line(device));
  progress("device", "results go to " + dir.string() + " (" + (options.quick ? "quick" : "full") + " run)");

  h::ShaderLibrary library;
  std::map<std::string, double> figures;
  Context context{options, device, gl, library, figures};
  std::vector<Table> tables;
  for (const auto& [name, section] : sections()) {
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), name) == options.only.end())
      continue;
    const auto section_start = std::chrono::steady_clock::now();
    progress(name, "start");
    auto produced = section(context);
    progress(name, "done in " + fixed(seconds_since(section_start), 1) + " s");
    for (auto& t : produced) tables.push_back(std::move(t));
  }
  if (auto pairs = pairs_table(figures); !pairs.rows.empty()) tables.push_back(std::move(pairs));
  if (auto headline = headline_table(figures); !headline.rows.empty()) tables.push_back(std::move(headline));
  // Written only once every section ran: a failure leaves the previous results intact.
  write_results(dir, tables, device, options, seconds_since(start));
  progress("done", std::to_string(tables.size()) + " tables, summary.md and run.json in " + dir.string() + " (" +
                       fixed(seconds_since(start), 1) + " s)");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"criminowl-bench: the speed/accuracy trade of every knob of criminowl, on this machine's GL.",
               "criminowl-bench"};
  Options options;
  add_options(app, options);
  if (const auto code = parse_or_exit(app, argc, argv)) return *code;
  try {
    finish_options(app, options);
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "criminowl-bench: error: " << e.what() << "\n";
    return kExitUsage;
  }
}
