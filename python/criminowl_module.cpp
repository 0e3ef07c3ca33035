// criminowl's Python module (docs/python.md): the registry, eval and check of the harness on numpy
// arrays, for library functions and for a user's own GLSL function.
//
//   import criminowl, numpy as np
//   out = criminowl.eval("safelength", {"p": np.random.rand(1000, 3)}, backend="gl")
//
// Errors arrive as Python exceptions: std::invalid_argument (a bad column, backend, function or
// tolerance) as ValueError, harness::ShaderError (a compile error, an include not found) as
// criminowl.ShaderError, a RuntimeError subclass whose message names the user's file and line.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/registry.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/user_function.hpp"
#include "harness/core/vk_context.hpp"
#include "python/gpu_worker.hpp"
#include "python/numpy_columns.hpp"

namespace py = pybind11;
namespace h = criminowl::harness;
namespace fs = std::filesystem;
using criminowl::python::GpuWorker;

namespace {

using Paths = std::vector<fs::path>;

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

h::Backend to_backend(const std::string& name) {
  if (const auto backend = h::parse_backend(name)) return *backend;
  std::vector<std::string> names;
  for (const h::Backend b : h::all_backends()) names.push_back(h::backend_name(b));
  throw std::invalid_argument("unknown backend \"" + name + "\" (expected one of " + joined(names) + ")");
}

// A backend name or a sequence of them, without repeats; `fallback` when None.
std::vector<h::Backend> to_backends(py::handle backends, const std::vector<h::Backend>& fallback) {
  if (backends.is_none()) return fallback;
  std::vector<std::string> names;
  try {
    names = py::isinstance<py::str>(backends) ? std::vector{backends.cast<std::string>()}
                                              : backends.cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw py::type_error("backends must be a backend name or a list of them, got " + std::string(py::repr(backends)));
  }
  if (names.empty()) throw std::invalid_argument("backends is empty");
  std::vector<h::Backend> out;
  for (const auto& name : names)
    if (const h::Backend b = to_backend(name); std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
  return out;
}

bool any_gpu(const std::vector<h::Backend>& backends) {
  return std::any_of(backends.begin(), backends.end(), h::backend_is_gpu);
}

// The library's four backends, without probing for Vulkan.
const std::vector<h::Backend> kFourBackends = {h::Backend::Cpu64, h::Backend::Cpu32, h::Backend::Gl,
                                               h::Backend::GlFrag};

const h::FunctionSpec& library_function(const std::string& name) {
  if (const auto* spec = h::library_registry().find(name)) return *spec;
  throw std::invalid_argument("unknown function \"" + name +
                              "\" (criminowl.functions() lists them; source= names a GLSL file of your own)");
}

// The function to run: `name` from the registry, or the GLSL function `name` of the user's `source`.
h::FunctionSpec resolve(const std::string& name, const std::optional<fs::path>& source, const Paths& include_dirs,
                        const std::optional<std::string>& signature) {
  if (source) {
    const py::gil_scoped_release release;  // reads and parses files
    return h::load_user_function({*source, name, signature.value_or(""), include_dirs});
  }
  if (signature)
    throw std::invalid_argument("signature= picks an overload in a GLSL source (source=); library function \"" + name +
                                "\" has one");
  if (!include_dirs.empty()) throw std::invalid_argument("include_dirs= applies to a GLSL source (source=)");
  return library_function(name);
}

void refuse_cpu_without_mirror(const h::FunctionSpec& spec, const std::vector<h::Backend>& backends) {
  if (spec.has_mirror()) return;
  for (const h::Backend b : backends)
    if (!h::backend_is_gpu(b))
      throw std::invalid_argument(spec.name +
                                  " is read from its GLSL and has no C++ mirror: it runs on gl, "
                                  "gl-frag and vk, not on " +
                                  h::backend_name(b));
}

py::object number_or_none(bool known, double value) { return known ? py::object(py::float_(value)) : py::none(); }

py::dict row_dict(const h::CheckRow& row) {
  const h::ErrorStats& s = row.stats;
  const bool worst = s.worst.has_value();
  py::dict d;
  d["function"] = row.function;
  d["backend"] = h::backend_name(row.backend);
  d["reference"] = row.reference.empty() ? "cpu64" : row.reference;
  d["samples"] = s.samples;
  d["checked"] = s.checked;
  d["max_ulp"] = s.max_ulp;
  d["mean_ulp"] = s.mean_ulp;
  d["max_abs"] = s.max_abs;
  d["max_rel"] = s.max_rel;
  d["max_ulp_nonzero"] = s.max_ulp_nonzero;
  d["max_tolerance_ratio"] = s.max_tolerance_ratio;
  d["max_abs_vs_cpu32"] = number_or_none(s.max_abs_vs_cpu32 >= 0, s.max_abs_vs_cpu32);
  d["nan"] = s.nan;
  d["inf"] = s.inf;
  d["out_of_range"] = s.out_of_range;
  d["over_tolerance"] = s.over_tolerance;
  d["tolerance"] = row.tolerance;
  d["pass"] = s.pass;
  // The derived envelope's figures (tolerance "derived"), None otherwise.
  d["derived_max_width"] = number_or_none(s.derived, s.derived_max_width);
  d["derived_median_width"] = number_or_none(s.derived, s.derived_median_width);
  d["derived_max_width_ulp"] = number_or_none(s.derived, s.derived_max_width_ulp);
  d["derived_median_width_ulp"] = number_or_none(s.derived, s.derived_median_width_ulp);
  d["tightness"] = number_or_none(h::derived_tightness(s) >= 0, h::derived_tightness(s));
  d["undecided"] = s.derived ? py::object(py::int_(s.undecided)) : py::none();
  d["outside_envelope"] = s.derived ? py::object(py::int_(s.outside_envelope)) : py::none();
  d["ill_conditioned"] = s.derived ? py::object(py::int_(s.ill_conditioned)) : py::none();
  // The tolerance's widening at decisions (Tolerance::widened), None without one.
  d["widened"] = s.widening ? py::object(py::int_(s.widened)) : py::none();
  d["widened_needed"] = s.widening ? py::object(py::int_(s.widened_needed)) : py::none();
  // What makes the widest envelope wide: {allowance class: share of its width}.
  if (s.derived) {
    py::dict shares;
    for (const auto& [name, share] : s.derived_widest_shares) shares[py::str(name)] = share;
    d["widest_cause"] = shares;
  } else {
    d["widest_cause"] = py::none();
  }
  d["worst_index"] = worst ? py::object(py::int_(*s.worst)) : py::none();
  d["worst_reason"] = worst ? py::object(py::str(s.worst_reason)) : py::none();
  d["worst_input"] = worst ? py::object(py::str(row.worst_input)) : py::none();
  d["worst_value"] = number_or_none(worst, s.worst_value);
  d["worst_reference"] = number_or_none(worst, s.worst_reference);
  d["seconds"] = row.seconds;
  return d;
}

py::list row_list(const std::vector<h::CheckRow>& rows) {
  py::list list;
  for (const auto& row : rows) list.append(row_dict(row));
  return list;
}

// ---- the module's functions ------------------------------------------------------------------------

py::list functions() {
  py::list list;
  for (const auto* spec : h::library_registry().all()) {
    py::dict d;
    d["name"] = spec->name;
    d["inputs"] = spec->input_columns();
    d["outputs"] = spec->output_columns();
    d["summary"] = spec->summary;
    d["tolerance"] = spec->error_tolerance.describe();
    list.append(d);
  }
  return list;
}

std::string renderer() {
  std::string text;
  const py::gil_scoped_release release;
  GpuWorker::instance().run([&](h::GlContext& context) { text = context.describe(); });
  return text;
}

py::array eval(const std::string& name, py::handle inputs, const std::string& backend_name,
               const std::optional<fs::path>& source, const Paths& include_dirs,
               const std::optional<std::string>& signature) {
  const h::FunctionSpec spec = resolve(name, source, include_dirs, signature);
  const h::Backend backend = to_backend(backend_name);
  refuse_cpu_without_mirror(spec, {backend});
  const h::InputSet in = h::inputs_from_columns(spec, criminowl::python::columns_from_mapping(spec, inputs));
  std::vector<double> out;
  {
    const py::gil_scoped_release release;
    if (h::backend_is_gpu(backend)) {
      GpuWorker::instance().run(spec, [&](h::GpuRunner& gpu) { out = h::evaluate(spec, backend, in, &gpu); });
    } else {
      out = h::evaluate(spec, backend, in, nullptr);
    }
  }
  return criminowl::python::result_array(spec, backend, out);
}

// Mode (b): the user's inputs against the user's expected values.
py::list check_against_expected(const std::string& name, py::handle inputs, py::handle expected,
                                const std::optional<std::string>& tolerance, py::handle backends,
                                const std::optional<fs::path>& source, const Paths& include_dirs,
                                const std::optional<std::string>& signature) {
  if (inputs.is_none())
    throw std::invalid_argument("expected= needs inputs=, the samples the expected values belong to");
  const h::FunctionSpec spec = resolve(name, source, include_dirs, signature);
  if (!tolerance && !spec.has_mirror())
    throw std::invalid_argument(spec.name + " (from " + spec.glsl_include +
                                ") has no registered tolerance: give one, for example tolerance=\"ulp:4,abs:1e-6\"");
  const h::Tolerance tol = tolerance ? h::parse_tolerance(*tolerance) : spec.error_tolerance;
  const std::vector<h::Backend> chosen =
      to_backends(backends, spec.has_mirror() ? kFourBackends : std::vector{h::Backend::Gl, h::Backend::GlFrag});
  refuse_cpu_without_mirror(spec, chosen);
  const h::InputSet in = h::inputs_from_columns(spec, criminowl::python::columns_from_mapping(spec, inputs));
  const std::vector<double> want = criminowl::python::expected_values(spec, expected, in.size());
  std::vector<h::CheckRow> rows;
  {
    const py::gil_scoped_release release;
    if (any_gpu(chosen)) {
      GpuWorker::instance().run(
          spec, [&](h::GpuRunner& gpu) { rows = h::check_expected(spec, in, want, tol, chosen, &gpu); });
    } else {
      rows = h::check_expected(spec, in, want, tol, chosen, nullptr);
    }
  }
  return row_list(rows);
}

// Mode (a): library functions on generated samples against their cpu64 mirror.
py::list check_library(py::handle name, const std::optional<std::string>& tolerance, py::handle backends,
                       size_t samples, uint64_t seed) {
  std::vector<const h::FunctionSpec*> found;
  if (name.is_none()) {
    found = h::library_registry().all();
  } else {
    std::vector<std::string> names;
    try {
      names =
          py::isinstance<py::str>(name) ? std::vector{name.cast<std::string>()} : name.cast<std::vector<std::string>>();
    } catch (const py::cast_error&) {
      throw py::type_error("name must be a function name or a list of them, got " + std::string(py::repr(name)));
    }
    for (const auto& n : names)
      if (const auto* spec = &library_function(n); std::find(found.begin(), found.end(), spec) == found.end())
        found.push_back(spec);
  }
  // A tolerance given replaces the registered one, on copies of the entries.
  std::vector<h::FunctionSpec> specs;
  for (const auto* spec : found) specs.push_back(*spec);
  if (tolerance) {
    const h::Tolerance tol = h::parse_tolerance(*tolerance);
    for (auto& spec : specs) spec.error_tolerance = tol;
  }
  std::vector<const h::FunctionSpec*> pointers;
  for (const auto& spec : specs) pointers.push_back(&spec);
  h::CheckOptions options;
  options.inputs.random = samples;
  options.inputs.seed = seed;
  options.backends = to_backends(backends, backends.is_none() ? h::default_backends() : kFourBackends);
  std::vector<h::CheckRow> rows;
  {
    const py::gil_scoped_release release;
    if (any_gpu(options.backends)) {
      GpuWorker::instance().run_library([&](h::GpuRunner& gpu) { rows = h::check(pointers, options, &gpu); });
    } else {
      rows = h::check(pointers, options, nullptr);
    }
  }
  return row_list(rows);
}

py::list check(py::handle name, py::handle inputs, py::handle expected, const std::optional<std::string>& tolerance,
               py::handle backends, const std::optional<fs::path>& source, const Paths& include_dirs,
               const std::optional<std::string>& signature, size_t samples, uint64_t seed) {
  if (!expected.is_none()) {
    if (!py::isinstance<py::str>(name))
      throw std::invalid_argument("expected= checks one function: give its name as a str");
    return check_against_expected(name.cast<std::string>(), inputs, expected, tolerance, backends, source, include_dirs,
                                  signature);
  }
  if (source)
    throw std::invalid_argument(
        "a function from a GLSL source has no mirror to check against: give inputs= and "
        "expected=");
  if (!inputs.is_none())
    throw std::invalid_argument(
        "inputs= needs expected=, the values they should give (without both, check draws "
        "its own samples and compares with the cpu64 mirror)");
  if (signature || !include_dirs.empty())
    throw std::invalid_argument("signature= and include_dirs= apply to a GLSL source (source=)");
  return check_library(name, tolerance, backends, samples, seed);
}

// ---- docstrings ------------------------------------------------------------------------------------

constexpr const char* kModuleDoc = R"doc(criminowl: GLSL shader math, evaluated and checked on the GPU from Python.

functions()  the library's functions, their input and output columns
eval()       one function on one backend, numpy in and numpy out
check()      the accuracy table: against the cpu64 mirror, or against your expected values
backends()   the backend names; renderer() the GL renderer in use

Backends: cpu64 (the double C++ mirror, the reference), cpu32 (the float mirror), gl (a compute
shader) and gl-frag (a fragment shader). A GLSL function of your own (source=) has no mirror and
runs on gl and gl-frag. See docs/python.md.)doc";

constexpr const char* kFunctionsDoc = R"doc(The library's functions, in registration order.

Returns a list of dicts: name (str), inputs (the input column names, list of str: "p.x", "k"),
outputs (the output column names: "out" or "out.x", ...), summary (one line), tolerance (the
registered tolerance as text: "4 ulp", "abs 2e-06", "4 ulp | abs 1e-06").)doc";

constexpr const char* kEvalDoc = R"doc(Evaluates a function on one backend.

name      a library function (see functions()), or with source= the GLSL function's name in it
inputs    a dict from input column name to a 1-D array of N values; a vector argument may also be
          given by its name as an (N, k) array ("p": shape (N, 3) is p.x, p.y, p.z). Floats are
          rounded to float32, as the shader receives them; int and uint columns must hold integers.
backend   "gl" (default), "gl-frag", "vk", "vk-f16", "cpu32", "cpu64" or "cpu16" (a GLSL source: the
          GPU ones only; vk-f16 and cpu16 round the inputs to half)
source    path (str or os.PathLike) of your GLSL file; its #includes resolve against its own
          directory, then include_dirs, then criminowl's GLSL library
include_dirs  directories searched for the source's #includes
signature picks one overload of an overloaded name: "float(vec3,float)"

Returns a numpy array of shape (N,) for a scalar result, (N, k) for a vector: float64 on cpu64,
else float32 (int32 or uint32 for an int or uint result).
Raises ValueError (unknown function or backend, missing or unknown columns, a bad value, no such
GLSL function or an ambiguous one), criminowl.ShaderError (the source does not compile, an include
is not found: the message names the file and line), RuntimeError (no GL context).)doc";

constexpr const char* kCheckDoc = R"doc(Checks a function's accuracy and returns the table's rows.

Without expected: library functions (name: one, a list, or None for all) on `samples` seeded
random samples plus a grid and the extremes, each backend compared with the cpu64 mirror and held
to the registered tolerance (or to `tolerance`, text such as "ulp:4,abs:1e-6", if given).

With inputs and expected: one function, a library one or the GLSL function `name` of source=,
evaluated at `inputs` (as eval takes them) and compared with `expected` (shape (N,) or (N, k): your
reference, in float64). `tolerance` is required for a GLSL source and defaults to the registered one
for a library function. An expected NaN or Inf is met by the same NaN or Inf only.

backends  a list of backend names. By default: for library functions, the four and vk where a
          Vulkan device exists; against expected values, the four (gl and gl-frag for a GLSL source)
samples, seed  the generated samples (without expected only)

Returns a list of dicts, one per function and backend: function, backend, reference ("cpu64" or
"expected"), samples, checked, max_ulp, mean_ulp, max_abs, max_rel, max_ulp_nonzero (max_ulp
where |reference| >= 2^-20), max_tolerance_ratio (the error over the tolerance: <= 1 passes),
max_abs_vs_cpu32 (None unless measured), nan, inf, out_of_range, over_tolerance, tolerance (text), pass (bool),
derived_max_width, derived_median_width, derived_max_width_ulp, derived_median_width_ulp, tightness,
undecided, outside_envelope, ill_conditioned, widest_cause (with tolerance="derived": the GLSL precision envelope's
figures, docs/derived.md; None otherwise), worst_index
(the worst sample's row, or None), worst_reason, worst_input, worst_value, worst_reference (None
when there is no worst sample), seconds.
Raises ValueError (bad tolerance text, unknown function or backend, missing or unknown columns,
expected of the wrong shape), criminowl.ShaderError, RuntimeError, as eval does.)doc";

}  // namespace

PYBIND11_MODULE(criminowl, m) {
  m.doc() = kModuleDoc;
  m.attr("__version__") = CRIMINOWL_VERSION;
  // ShaderError is a std::runtime_error: without this it would arrive as a plain RuntimeError.
  py::register_exception<h::ShaderError>(m, "ShaderError", PyExc_RuntimeError);

  m.def("functions", &functions, kFunctionsDoc);
  m.def(
      "backends",
      [] {
        std::vector<std::string> names;
        for (const h::Backend b : h::all_backends()) names.push_back(h::backend_name(b));
        return names;
      },
      "The backend names: cpu64, cpu32, gl, gl-frag, vk, cpu16, vk-f16 (vk and vk-f16 need a Vulkan "
      "device: vulkan(); cpu16 is the mirror in half, vk-f16 the GLSL in float16_t).");
  m.def("renderer", &renderer, "The GL context's renderer, version and platform (makes the context).");
  m.def(
      "vulkan",
      []() -> py::object {
        const std::string why = h::vulkan_unavailable_reason();
        if (!why.empty()) return py::none();
        return py::str(h::shared_vulkan_device().info().describe());
      },
      "The Vulkan device of the vk backend, \"<name> | Vulkan <version> | <driver>\", or None without one.");
  m.def("eval", &eval, kEvalDoc, py::arg("name"), py::arg("inputs"), py::arg("backend") = "gl",
        py::arg("source") = py::none(), py::arg("include_dirs") = py::tuple(), py::arg("signature") = py::none());
  m.def("check", &check, kCheckDoc, py::arg("name") = py::none(), py::arg("inputs") = py::none(),
        py::arg("expected") = py::none(), py::arg("tolerance") = py::none(), py::arg("backends") = py::none(),
        py::arg("source") = py::none(), py::arg("include_dirs") = py::tuple(), py::arg("signature") = py::none(),
        py::arg("samples") = 100000, py::arg("seed") = 1);

  // The GL context and programs are released on their own thread while the process is whole.
  py::module_::import("atexit").attr("register")(py::cpp_function([] { GpuWorker::instance().stop(); }));
  // A forked child (multiprocessing) has no worker thread: it makes its own.
  py::module_::import("os").attr("register_at_fork")(py::arg("after_in_child") =
                                                         py::cpp_function([] { GpuWorker::forget_after_fork(); }));
}
