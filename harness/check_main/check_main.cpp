// criminowl::check_main: main() for a user's shader checks (harness/check_main/check_main.hpp).
// Parses the options (CLI11), fills a Registry through criminowl_register_checks(), runs check()
// and reports like `criminowl check`: the renderer, the accuracy table, the magnitude sweep of the
// functions that ask for one, and optionally the table as CSV.
#include "harness/check_main/check_main.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/precision.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"

namespace h = criminowl::harness;

namespace {

constexpr int exit_ok = 0;
constexpr int exit_check_failed = 1;
constexpr int exit_error = 2;

struct Args {
  std::vector<std::string> functions;
  std::vector<std::string> glsl_dirs;
  std::vector<std::string> backends;
  size_t samples = 100000;
  uint64_t seed = 1;
  std::string tolerance;
  std::string csv;
  bool list = false;
};

// CLI11 reads "-5" into an unsigned as a huge count: only plain digits are a count or a seed.
const CLI::Validator kUnsigned(
    [](std::string& text) {
      const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "expected a non-negative integer, got \"" + text + "\"";
    },
    "");

void add_options(CLI::App& app, Args& args) {
  app.add_option("functions", args.functions, "Registered functions to check (all when none are named)");
  app.add_option("--glsl-dir", args.glsl_dirs, "A directory of your GLSL, searched after criminowl's (repeatable)")
      ->allow_extra_args(false);
  // One value per --backend (repeat it, or separate with commas), so that it cannot swallow names.
  app.add_option("--backend,-b", args.backends,
                 "cpu64, cpu32, gl, gl-frag, vk, cpu16, vk-f16 (default: all but cpu16 and vk-f16, vk where a Vulkan "
                 "device exists)")
      ->allow_extra_args(false)
      ->delimiter(',');
  app.add_option("--samples,-n", args.samples, "Seeded random samples per function")
      ->capture_default_str()
      ->check(kUnsigned);
  app.add_option("--seed", args.seed, "Seed of the random samples")->capture_default_str()->check(kUnsigned);
  app.add_option(
      "--tolerance", args.tolerance,
      "Hold every function to this tolerance instead of its own: ulp:N, abs:X, rel:X or derived, joined by commas");
  app.add_option("--csv", args.csv, "Also write the table as CSV to this file (- is stdout)");
  app.add_flag("--list", args.list, "List the registered functions: name, inputs, outputs, GLSL file, tolerance");
  app.footer("Exit codes: 0 every check passed, 1 a check failed its tolerance, 2 bad usage or an error.\n");
}

std::string registered_names(const h::Registry& registry) {
  std::string names;
  for (const auto* spec : registry.all()) names += (names.empty() ? "" : ", ") + spec->name;
  return names;
}

// The named functions (all when none are named), each once, copied so that --tolerance can change
// them; every one must have a C++ mirror, the reference of the check.
std::vector<h::FunctionSpec> select_functions(const h::Registry& registry, const Args& args) {
  if (registry.size() == 0) throw std::invalid_argument("criminowl_register_checks() registered no function");
  std::vector<const h::FunctionSpec*> chosen;
  for (const auto& name : args.functions) {
    const auto* spec = registry.find(name);
    if (!spec)
      throw std::invalid_argument("no function \"" + name +
                                  "\" is registered (registered: " + registered_names(registry) + ")");
    if (std::find(chosen.begin(), chosen.end(), spec) == chosen.end()) chosen.push_back(spec);
  }
  if (chosen.empty()) chosen = registry.all();

  std::vector<h::FunctionSpec> functions;
  for (const auto* spec : chosen) {
    if (!spec->has_mirror())
      throw std::invalid_argument("function \"" + spec->name +
                                  "\" has no C++ mirror to check against (an entry read from its GLSL alone is "
                                  "checked against expected values: check_expected, harness/core/engine.hpp)");
    functions.push_back(*spec);
    if (!args.tolerance.empty()) functions.back().error_tolerance = h::parse_tolerance(args.tolerance);
  }
  return functions;
}

std::vector<h::Backend> select_backends(const std::vector<std::string>& names) {
  if (names.empty()) {
    std::string note;
    auto backends = h::default_backends(&note);
    if (!note.empty()) std::cerr << "note: " << note << '\n';
    return backends;
  }
  std::vector<h::Backend> backends;
  for (const auto& name : names) {
    const auto backend = h::parse_backend(name);
    if (!backend)
      throw std::invalid_argument("unknown backend \"" + name +
                                  "\" (expected cpu64, cpu32, gl, gl-frag, vk, cpu16 or vk-f16)");
    if (std::find(backends.begin(), backends.end(), *backend) == backends.end()) backends.push_back(*backend);
  }
  return backends;
}

// criminowl's GLSL library (found beside the harness library), then the user's directories.
h::ShaderLibrary shader_library(const std::vector<std::string>& dirs) {
  h::ShaderLibrary library;
  for (const auto& dir : dirs) {
    std::error_code error;
    if (!std::filesystem::is_directory(dir, error))
      throw std::invalid_argument("--glsl-dir " + dir + ": not a directory");
    library.add_directory(std::filesystem::absolute(dir));
  }
  return library;
}

int list_functions(const std::vector<h::FunctionSpec>& functions, std::ostream& out) {
  for (const auto& spec : functions)
    out << spec.name << '\t' << h::join_fields(spec.input_columns()) << '\t' << h::join_fields(spec.output_columns())
        << '\t' << spec.glsl_include << '\t' << spec.error_tolerance.describe() << '\n';
  return exit_ok;
}

int run(const Args& args, std::ostream& out) {
  h::Registry registry;
  criminowl_register_checks(registry);
  const std::vector<h::FunctionSpec> functions = select_functions(registry, args);
  if (args.list) return list_functions(functions, out);
  std::vector<const h::FunctionSpec*> specs;
  for (const auto& spec : functions) specs.push_back(&spec);

  h::CheckOptions options;
  options.inputs.random = args.samples;
  options.inputs.seed = args.seed;
  options.backends = select_backends(args.backends);
  const h::ShaderLibrary library = shader_library(args.glsl_dirs);  // a bad directory fails before any work
  std::optional<h::AtomicFile> csv;
  if (!args.csv.empty()) csv.emplace(args.csv);  // so does a bad CSV path

  std::vector<h::CheckRow> rows;
  if (std::any_of(options.backends.begin(), options.backends.end(), h::backend_is_gpu)) {
    const auto gpu = h::make_gpu_runner(options.backends, library, out);  // the devices, before the long run
    rows = h::check(specs, options, gpu.get());
    out << h::format_table(rows);
    out << h::format_magnitude_sweeps(specs, options.backends, gpu.get(), args.seed);
  } else {
    rows = h::check(specs, options, nullptr);
    out << h::format_table(rows);
  }
  if (csv) {
    csv->stream() << h::format_csv(rows);
    csv->commit();
  }
  const bool pass = std::all_of(rows.begin(), rows.end(), [](const h::CheckRow& row) { return row.stats.pass; });
  return pass ? exit_ok : exit_check_failed;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "check";
  auto report = [&](const std::string& message) {
    std::cerr << program << ": error: " << message << '\n';
    return exit_error;
  };
  CLI::App app{"Check the registered shader functions against their C++ mirrors on cpu64, cpu32, gl, gl-frag and vk.",
               program};
  Args args;
  add_options(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    return report(std::string(e.what()) + " (see " + program + " --help)");
  }
  try {
    return run(args, std::cout);
  } catch (const std::bad_alloc&) {
    return report("out of memory (fewer --samples will fit)");
  } catch (const std::exception& e) {
    return report(e.what());
  } catch (...) {
    return report("unexpected non-standard exception");
  }
}
