#include "harness/cli/commands.hpp"

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/precision.hpp"
#include "harness/core/search.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/isolated.hpp"
#include "harness/core/user_function.hpp"
#include "harness/core/vk_context.hpp"

namespace criminowl::cli {

namespace h = criminowl::harness;

namespace {

const h::FunctionSpec& find_function(const std::string& name) {
  if (const auto* spec = h::library_registry().find(name)) return *spec;
  throw UsageError("unknown function \"" + name + "\" (criminowl eval --list shows the functions)");
}

// The function a command works on: a user's, read from --source, or the library's of that name.
h::FunctionSpec resolve_function(const std::string& name, const SourceArgs& source) {
  if (source.file.empty()) {
    if (!source.include_dirs.empty() || !source.signature.empty())
      throw UsageError("--include-dir and --signature need --source FILE");
    return find_function(name);
  }
  if (name.empty()) throw UsageError("--source " + source.file + " needs --function NAME");
  h::UserSource user{source.file, name, source.signature, {}};
  for (const auto& dir : source.include_dirs) user.include_dirs.emplace_back(dir);
  return h::load_user_function(user);
}

h::Backend to_backend(const std::string& name) {
  if (const auto backend = h::parse_backend(name)) return *backend;
  std::string names;
  for (const auto backend : h::all_backends()) names += (names.empty() ? "" : ", ") + h::backend_name(backend);
  throw UsageError("unknown backend \"" + name + "\" (expected one of " + names + ")");
}

// A function read from GLSL runs on the GPU only.
void require_backend(const h::FunctionSpec& spec, h::Backend backend) {
  if (!spec.has_mirror() && !h::backend_is_gpu(backend))
    throw UsageError(spec.name + " was read from its GLSL and has no C++ mirror: " + h::backend_name(backend) +
                     " needs one (use --backend gl, gl-frag or vk)");
}

bool any_gpu(const std::vector<h::Backend>& backends) {
  return std::any_of(backends.begin(), backends.end(), h::backend_is_gpu);
}

// make_gpu_runner, with a missing Vulkan driver as a usage error of --backend vk.
std::unique_ptr<h::GpuRunner> make_gpu(const std::vector<h::Backend>& backends, const h::ShaderLibrary& library,
                                       std::ostream& out) {
  try {
    return h::make_gpu_runner(backends, library, out);
  } catch (const h::VulkanUnavailable& e) {
    const bool plain = std::find(backends.begin(), backends.end(), h::Backend::Vk) != backends.end();
    throw UsageError(std::string(plain ? "--backend vk: " : "--backend vk-f16: ") + e.what());
  }
}

// Each field becomes the float (or int, or uint) the shader receives, parsed from its text once,
// so every backend sees the same bits and cpu64 is the exact reference for them. With
// `expected`, the output columns are read too, in double: the user's reference.
h::InputSet read_samples(const h::FunctionSpec& spec, std::istream& in, const std::string& source,
                         std::vector<double>* expected) {
  h::CsvReader reader(in, source);
  std::vector<std::string> columns = spec.input_columns();
  const size_t in_n = columns.size();
  if (expected) {
    const auto outputs = spec.output_columns();
    columns.insert(columns.end(), outputs.begin(), outputs.end());
  }
  const auto index = reader.require_columns(columns);
  const auto kinds = spec.input_kinds();
  h::InputSet inputs;
  inputs.components = spec.input_components();
  std::vector<double> sample(in_n);
  while (reader.next()) {
    for (size_t c = 0; c < in_n; ++c) {
      const auto field = reader.field(index[c]);
      switch (kinds[c]) {
        case h::ScalarKind::Float: sample[c] = double(h::parse_float(field)); break;
        case h::ScalarKind::Int: sample[c] = double(h::parse_int(field)); break;
        case h::ScalarKind::Uint: sample[c] = double(h::parse_uint(field)); break;
      }
    }
    if (expected)
      for (size_t c = in_n; c < columns.size(); ++c) expected->push_back(h::parse_double(reader.field(index[c])));
    inputs.add(sample.data(), h::SampleKind::User);
    inputs.lines.push_back(reader.line());
  }
  return inputs;
}

h::InputSet read_samples(const h::FunctionSpec& spec, const std::string& path, std::vector<double>* expected) {
  if (path == "-") return read_samples(spec, std::cin, "<stdin>", expected);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error("cannot read " + path + ": is a directory");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  return read_samples(spec, file, path, expected);
}

void write_results(const h::FunctionSpec& spec, h::Backend backend, const std::vector<double>& results,
                   std::ostream& out) {
  out << h::join_fields(spec.output_columns()) << '\n';
  const size_t n = size_t(spec.output_components());
  // cpu64 results are doubles; every other backend computes in float, whose shortest text is shorter.
  const bool in_double = backend == h::Backend::Cpu64;
  const bool integer = spec.result.kind != h::ScalarKind::Float;
  std::string line;
  for (size_t i = 0; i < results.size(); i += n) {
    line.clear();
    for (size_t k = 0; k < n; ++k) {
      if (k) line += ',';
      if (integer) {
        line += std::to_string(static_cast<long long>(results[i + k]));
      } else {
        line += in_double ? h::format_double(results[i + k]) : h::format_float(float(results[i + k]));
      }
    }
    line += '\n';
    out << line;
  }
}

}  // namespace

int list_functions(std::ostream& out) {
  for (const auto* spec : h::library_registry().all())
    out << spec->name << '\t' << h::join_fields(spec->input_columns()) << '\t' << h::join_fields(spec->output_columns())
        << '\t' << spec->summary << '\n';
  return exit_ok;
}

int eval(const EvalArgs& args) {
  if (args.function.empty())
    throw UsageError(args.source.file.empty() ? "eval needs a function NAME (or --list)"
                                              : "--source " + args.source.file + " needs --function NAME");
  const h::FunctionSpec spec = resolve_function(args.function, args.source);
  const auto backend = to_backend(args.backend.empty() ? (spec.has_mirror() ? "cpu64" : "gl") : args.backend);
  require_backend(spec, backend);
  h::AtomicFile output(args.out);  // first: an unwritable output fails before any work
  const auto inputs = read_samples(spec, args.in, nullptr);

  std::vector<double> results;
  if (inputs.size() == 0) {
    // Nothing to evaluate: the header alone is the answer, on any backend.
  } else if (h::backend_is_gpu(backend) && !spec.has_mirror()) {
    // A user's shader runs under the watchdog, in a child process of its own (which makes the GL
    // context or the Vulkan device: neither survives a fork).
    const auto payload = h::run_isolated(
        [&] {
          const h::ShaderLibrary library;
          std::ostringstream devices;
          const auto gpu = make_gpu({backend}, library, devices);
          h::Payload p;
          p.arrays.push_back(h::evaluate(spec, backend, inputs, gpu.get()));
          return p;
        },
        args.source.timeout, spec.name + " on " + h::backend_name(backend));
    results = payload.arrays.at(0);
  } else if (h::backend_is_gpu(backend)) {
    const h::ShaderLibrary library;
    std::ostringstream devices;  // eval's output is the results alone
    const auto gpu = make_gpu({backend}, library, devices);
    results = h::evaluate(spec, backend, inputs, gpu.get());
  } else {
    results = h::evaluate(spec, backend, inputs, nullptr);
  }
  if (results.size() != inputs.size() * size_t(spec.output_components()))
    throw std::logic_error(spec.name + " on " + h::backend_name(backend) + ": " + std::to_string(results.size()) +
                           " results for " + std::to_string(inputs.size()) + " inputs");

  write_results(spec, backend, results, output.stream());
  output.commit();
  return exit_ok;
}

namespace {

// `check --expected`: one function against the user's values, on the asked backends.
int check_expected(const CheckArgs& args, std::vector<h::Backend> backends, std::ostream& out) {
  if (args.functions.size() > 1 || (args.functions.size() == 1 && !args.source.function.empty()))
    throw UsageError("--expected checks one function");
  const std::string name = args.source.function.empty() ? args.functions.front() : args.source.function;
  const h::FunctionSpec spec = resolve_function(name, args.source);
  if (args.tolerance.empty() && !spec.has_mirror())
    throw UsageError("--expected for a --source function needs --tolerance (for example ulp:4 or abs:1e-6)");
  const h::Tolerance tolerance = args.tolerance.empty() ? spec.error_tolerance : h::parse_tolerance(args.tolerance);
  if (backends.empty()) {
    backends = {h::Backend::Gl, h::Backend::GlFrag};
    if (spec.has_mirror()) backends.insert(backends.begin(), {h::Backend::Cpu64, h::Backend::Cpu32});
  }
  for (const auto backend : backends) require_backend(spec, backend);
  std::optional<h::AtomicFile> csv;
  if (!args.csv.empty()) csv.emplace(args.csv);
  std::vector<double> expected;
  const h::InputSet inputs = read_samples(spec, args.expected, &expected);

  std::vector<h::CheckRow> rows;
  if (!spec.has_mirror()) {
    // A user's shader runs under the watchdog, in a child process of its own (all its backends
    // are GPU ones); the comparison is made here.
    const auto payload = h::run_isolated(
        [&] {
          const h::ShaderLibrary library;
          std::ostringstream devices;
          const auto gpu = make_gpu(backends, library, devices);
          h::Payload p;
          p.texts.push_back(devices.str());
          for (const auto backend : backends) {
            gpu->prepare(spec, backend);
            const auto start = std::chrono::steady_clock::now();
            p.arrays.push_back(h::evaluate(spec, backend, inputs, gpu.get()));
            p.arrays.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
          }
          return p;
        },
        args.source.timeout, spec.name + " (" + args.source.file + ") on the GPU");
    out << payload.texts.at(0) << std::flush;
    std::vector<std::vector<double>> outputs;
    std::vector<double> seconds;
    for (size_t b = 0; b < backends.size(); ++b) {
      outputs.push_back(payload.arrays.at(2 * b));
      seconds.push_back(payload.arrays.at(2 * b + 1).at(0));
    }
    rows = h::compare_expected(spec, inputs, expected, tolerance, backends, outputs, seconds);
  } else if (any_gpu(backends)) {
    const h::ShaderLibrary library;
    const auto gpu = make_gpu(backends, library, out);
    rows = h::check_expected(spec, inputs, expected, tolerance, backends, gpu.get());
  } else {
    rows = h::check_expected(spec, inputs, expected, tolerance, backends, nullptr);
  }
  out << h::format_table(rows);
  if (csv) {
    csv->stream() << h::format_csv(rows);
    csv->commit();
  }
  const bool pass = std::all_of(rows.begin(), rows.end(), [](const h::CheckRow& row) { return row.stats.pass; });
  return pass ? exit_ok : exit_check_failed;
}

}  // namespace

namespace {
// --search: for each function, the worst error on each float backend but cpu64, and the widest
// derived envelope; each worst case found is then judged as one sample by the function's
// tolerance. False when one fails it.
bool search_worst(const std::vector<const h::FunctionSpec*>& functions, const h::CheckOptions& options,
                  const CheckArgs& args, h::GpuRunner* gpu, std::ostream& out) {
  h::SearchOptions search;
  search.budget = args.search;
  search.seed = args.seed;
  bool pass = true;
  out << "\nworst-case search (" << args.search
      << " evaluations each: random sampling against a hill climb of 1-16 ULP moves from its worst draws)\n";
  for (const h::FunctionSpec* spec : functions) {
    std::vector<h::SearchFinding> findings;
    for (h::Backend backend : options.backends) {
      if (backend == h::Backend::Cpu64 || h::backend_is_half(backend)) continue;
      findings.push_back(h::search_error(*spec, backend, gpu, search));
      // The worst case as one sample, judged as the check judges.
      h::InputSet one;
      one.components = spec->input_components();
      one.add(findings.back().found_sample.data(), h::SampleKind::Random);
      const auto value = h::evaluate(*spec, backend, one, gpu);
      const auto reference = h::evaluate(*spec, h::Backend::Cpu64, one, nullptr);
      const h::ErrorStats s = spec->error_tolerance.envelope
                                  ? h::compare_derived(*spec, one, value, reference, h::derive_envelope(*spec, one))
                                  : h::compare(*spec, one, value, reference);
      out << h::format_search({findings.back()});
      if (!s.pass) {
        out << "    FAIL: " << s.worst_reason << " (tolerance " << spec->error_tolerance.describe() << ")\n";
        pass = false;
      }
    }
    if (spec->cpu_bound) out << h::format_search({h::search_width(*spec, search)});
  }
  return pass;
}
}  // namespace

int check(const CheckArgs& args, std::ostream& out) {
  std::vector<h::Backend> backends;
  for (const auto& name : args.backends) {
    const auto backend = to_backend(name);
    if (std::find(backends.begin(), backends.end(), backend) == backends.end()) backends.push_back(backend);
  }
  if (!args.tolerance.empty()) h::parse_tolerance(args.tolerance);  // a bad spec fails before any work
  if (!args.expected.empty()) return check_expected(args, backends, out);
  if (!args.source.file.empty())
    throw UsageError("--source " + args.source.file +
                     " needs --expected CSV: a function read from its GLSL has no C++ mirror to compare with");
  if (args.search > 0 && args.differential)
    throw UsageError("--search looks for the worst error against cpu64: not with --differential");

  // With --tolerance, each function is checked against that tolerance instead of its own.
  std::vector<h::FunctionSpec> overridden;
  std::vector<const h::FunctionSpec*> functions;
  for (const auto& name : args.functions) {
    const auto* spec = &find_function(name);
    if (std::find(functions.begin(), functions.end(), spec) == functions.end()) functions.push_back(spec);
  }
  if (functions.empty()) functions = h::library_registry().all();
  if (!args.tolerance.empty()) {
    overridden.reserve(functions.size());
    for (auto*& spec : functions) {
      overridden.push_back(*spec);
      overridden.back().error_tolerance = h::parse_tolerance(args.tolerance);
      spec = &overridden.back();
    }
  }

  h::CheckOptions options;
  options.inputs.random = args.samples;
  options.inputs.seed = args.seed;
  if (args.differential) {
    if (!args.expected.empty() || !args.source.file.empty())
      throw UsageError(
          "--differential compares the library's functions on two GPU paths: not with --expected or --source");
    if (backends.empty()) backends = {h::Backend::Gl, h::Backend::Vk};
    const bool gl = std::any_of(backends.begin(), backends.end(), h::backend_needs_gl);
    if (!gl || std::find(backends.begin(), backends.end(), h::Backend::Vk) == backends.end())
      throw UsageError("--differential needs vk and gl or gl-frag among the backends");
  }
  if (!backends.empty()) {
    options.backends = backends;
  } else {
    std::string note;
    options.backends = h::default_backends(&note);
    if (!note.empty()) std::cerr << "criminowl: note: " << note << '\n';
  }
  std::optional<h::AtomicFile> csv;
  if (!args.csv.empty()) csv.emplace(args.csv);  // before the run: a bad path fails in seconds

  std::vector<h::CheckRow> rows;
  std::vector<h::DifferentialRow> differential;
  bool search_failed = false;
  if (any_gpu(options.backends)) {
    const h::ShaderLibrary library;
    const auto gpu = make_gpu(options.backends, library, out);  // the devices, named before the long run
    rows = h::check(functions, options, gpu.get(), &differential);
    out << h::format_table(rows);
    out << h::format_differential(differential, args.differential);
    // Where float coordinates stop being usable, for the functions of a position (the noise).
    out << h::format_magnitude_sweeps(functions, options.backends, gpu.get(), args.seed);
    if (args.search > 0) search_failed = !search_worst(functions, options, args, gpu.get(), out);
  } else {
    rows = h::check(functions, options, nullptr);
    out << h::format_table(rows);
    if (args.search > 0) search_failed = !search_worst(functions, options, args, nullptr, out);
  }
  if (csv) {
    csv->stream() << h::format_csv(rows);
    csv->commit();
  }
  bool pass =
      !search_failed && std::all_of(rows.begin(), rows.end(), [](const h::CheckRow& row) { return row.stats.pass; });
  if (args.differential)
    pass = pass && std::all_of(differential.begin(), differential.end(),
                               [](const h::DifferentialRow& row) { return row.beyond_tolerance == 0; });
  return pass ? exit_ok : exit_check_failed;
}

int info(std::ostream& out) {
  auto& context = h::shared_headless_context();
  out << "context: " << context.describe() << '\n';
  out << "GL_VERSION: " << context.version() << '\n';
  const std::string why = h::vulkan_unavailable_reason();
  if (why.empty()) {
    const auto& vk = h::shared_vulkan_device().info();
    out << "vulkan: " << vk.describe() << '\n';
    out << "vulkan device: " << vk.type << ", shaderFloat16 " << (vk.float16 ? "yes" : "no") << ", shaderFloat64 "
        << (vk.float64 ? "yes" : "no") << '\n';
  } else {
    out << "vulkan: none (" << why << ")\n";
  }
  const h::ShaderLibrary library;
  for (const auto& dir : library.directories()) out << "glsl: " << dir.string() << '\n';
  return exit_ok;
}

}  // namespace criminowl::cli
