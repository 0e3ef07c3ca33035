// criminowl harness: the comparison engine.
//
// Inputs are exact floats (or ints) held in double. Every backend evaluates them: `cpu64` (the
// double mirror, the reference), `cpu32` (the float mirror: the formula's own float error), `gl`
// (compute shader, SSBO in and out) and `gl-frag` (fragment shader, GL 4.1: inputs in RGBA32UI
// textures, results in an RGBA32F framebuffer). Each result is compared with cpu64 on the same
// inputs: max and mean ULP, max abs, max rel, NaN/Inf counts, out-of-range count, worst input.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/core/registry.hpp"

namespace criminowl::harness {

class GlContext;
class ShaderLibrary;

// `vk` runs the compute wrapper as SPIR-V on a Vulkan device (harness/core/vk_context.hpp).
// The half backends: `cpu16` runs the mirror in half (criminowl::half), every operation rounded to
// half; `vk-f16` runs the GLSL rewritten in float16_t (half_glsl.hpp) on a Vulkan device with
// shaderFloat16. Both take the inputs rounded to half (half_inputs), are asked for by name only
// (no default list has them), and are judged by half_display_tolerance() against cpu64 at those
// same half inputs, so that the error is the arithmetic's, not the rounding of the inputs; their
// ULP are counted in half's spacing.
enum class Backend { Cpu64, Cpu32, Gl, GlFrag, Vk, Cpu16, VkF16 };
// Every backend, vk, cpu16 and vk-f16 included, in this order.
const std::vector<Backend>& all_backends();
// The backends a check runs when none is named: cpu64, cpu32, gl and gl-frag, then vk where a
// Vulkan device exists (the first call looks for one). `note`, when given, is set to why vk was
// left out (empty when it was not).
std::vector<Backend> default_backends(std::string* note = nullptr);
std::string backend_name(Backend b);  // "cpu64", "cpu32", "gl", "gl-frag", "vk", "cpu16", "vk-f16"
std::optional<Backend> parse_backend(const std::string& name);
bool backend_needs_gl(Backend b);      // gl and gl-frag: a GL context
bool backend_needs_vulkan(Backend b);  // vk and vk-f16
bool backend_is_gpu(Backend b);        // gl, gl-frag, vk, vk-f16: run by GpuRunner, no C++ mirror needed
bool backend_is_half(Backend b);       // cpu16 and vk-f16

// Where a sample came from. Random and grid samples lie in the domain and are held to the
// tolerance; extremes are held to finiteness and the documented range only (their accuracy is
// reported: float cannot represent, say, the phase of a pulse train at 1e30).
enum class SampleKind : uint8_t { Random, Grid, Extreme, User };

struct InputSet {
  int components = 0;
  std::vector<double> values;  // size() * components, each exactly a float (or an int)
  std::vector<SampleKind> kinds;
  std::vector<std::string> extreme_names;  // one per Extreme sample, in order
  // Where each sample was read from, when it was (the CSV's physical line, 1-based): reports name
  // the line of the worst sample. Empty for generated samples.
  std::vector<int> lines;
  size_t size() const { return kinds.size(); }
  const double* sample(size_t i) const { return values.data() + i * size_t(components); }
  void add(const double* v, SampleKind kind, std::string name = {});
};

struct InputOptions {
  size_t random = 1000000;  // seeded random samples over the domain
  uint64_t seed = 1;
  size_t grid = 4096;  // grid samples over the domain (about; spread over the arguments)
  bool extremes = true;
};

// Rounds every float component to float and every int component to an integer.
InputSet make_inputs(const FunctionSpec& spec, const InputOptions& options);

// What make_inputs does to a random draw from the domain's ranges: the domain's canonicalize,
// then each component rounded to its kind. `v` holds input_components() values.
void finish_sample(const FunctionSpec& spec, double* v);

// The same samples with every float component rounded to half (ties to even; past 65504, infinite):
// what the half backends compute on.
InputSet half_inputs(const FunctionSpec& spec, const InputSet& inputs);

// One named column of values (an input column such as "p.x", or an output column "out.y").
struct Column {
  std::string name;
  std::vector<double> values;
};

// The samples given as columns, one per input column of the function (spec.input_columns()), in
// any order. Floats are rounded to float (an error when finite past FLT_MAX, as in eval), ints and
// uints must be integers in their range. Throws std::invalid_argument naming the missing, extra or
// repeated columns, columns of different lengths, or the column and row of a bad value.
InputSet inputs_from_columns(const FunctionSpec& spec, const std::vector<Column>& columns);

// Runs the GPU backends. Programs are compiled once per function and backend and cached. The GL
// context is the one given; vk uses the process's Vulkan device (shared_vulkan_device), made on
// the first vk run, so a runner that never runs vk never touches Vulkan.
class GpuRunner {
 public:
  GpuRunner(GlContext& context, const ShaderLibrary& library);
  // Without a GL context: vk only (gl and gl-frag throw std::invalid_argument).
  explicit GpuRunner(const ShaderLibrary& library);
  ~GpuRunner();
  GpuRunner(const GpuRunner&) = delete;
  GpuRunner& operator=(const GpuRunner&) = delete;

  // Compiles (or fetches) the program: lets a caller time the compile apart from the run.
  void prepare(const FunctionSpec& spec, Backend backend);
  std::vector<double> run(const FunctionSpec& spec, Backend backend, const InputSet& inputs);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The runner for `backends`, null when none is a GPU backend: on the process's headless GL context
// when gl or gl-frag is among them, and with the Vulkan device made at once when vk is, so that a
// missing driver fails (VulkanUnavailable) before any work. Writes a "renderer: ..." line for the
// GL context and a "vulkan: ..." line for the Vulkan device to `devices`.
std::unique_ptr<GpuRunner> make_gpu_runner(const std::vector<Backend>& backends, const ShaderLibrary& library,
                                           std::ostream& devices);

// Evaluates on any backend; `gpu` may be null for the CPU ones.
std::vector<double> evaluate(const FunctionSpec& spec, Backend backend, const InputSet& inputs, GpuRunner* gpu);

// Where ULP stops meaning anything: results with |cpu64| below this are judged on absolute error
// (ErrorStats::max_ulp_nonzero). 2^-20, about 1e-6: 8 float ULP at 1, and below any display step.
constexpr double kUlpZeroThreshold = 0x1p-20;

// How many inputs a report lists (disagreements, ill-conditioned samples).
constexpr size_t kDifferentialInputs = 10;

struct ErrorStats {
  size_t samples = 0;
  size_t checked = 0;  // samples held to the tolerance (random and grid)
  double max_ulp = 0, mean_ulp = 0, max_abs = 0, max_rel = 0;
  // max_ulp over the result components whose cpu64 value is at least kUlpZeroThreshold from 0:
  // near 0 a float's spacing shrinks to nothing and any absolute error is a huge ULP count, so
  // those are judged on max_abs alone (0 when every component is near 0).
  double max_ulp_nonzero = 0;
  // The largest Tolerance::ratio of a checked component: <= 1 on a pass (0 when every result is
  // exact, inf with no bound); the error in units of the function's own tolerance.
  double max_tolerance_ratio = 0;
  // Max abs difference from cpu32 on the checked samples, filled by check() for the GPU backends
  // (-1 when not measured): the GPU's own share of the error, apart from the formula's float error.
  double max_abs_vs_cpu32 = -1;
  size_t nan = 0, inf = 0;
  size_t out_of_range = 0;  // results outside the documented range
  size_t over_tolerance = 0;
  // Half backends: checked result components whose cpu64 value is past half's largest, 65504
  // (no half result can be within 1/255 of it: the function breaks by range there).
  size_t past_half_range = 0;
  // The derived envelope (filled when the tolerance is Tolerance::derived(), on the float
  // backends; `derived` says whether it was). Widths are hi - lo over the checked result
  // components of the decided samples (neither undecided nor lost), absolute and in float ULP at the cpu64 value (where
  // |cpu64| >= kUlpZeroThreshold, as max_ulp_nonzero); `undecided` counts the samples whose envelope hulls the outcomes
  // of straddled decisions, `lost` those it could not follow (held to nothing: [-inf, inf]); `outside_envelope` the
  // checked components outside.
  bool derived = false;
  double derived_max_width = 0, derived_median_width = 0;
  double derived_max_width_ulp = 0, derived_median_width_ulp = 0;
  size_t undecided = 0, lost = 0, outside_envelope = 0;
  std::string derived_widest_input;  // the checked sample of the widest envelope, and the envelope
  // What makes that envelope wide: each allowance class of the model (bound::Allowance) with the
  // share of the width that goes when it alone is made exact, largest first (those above 0), and
  // as one line ("sin/cos's assumed 2^-11 92%, ...").
  std::vector<std::pair<std::string, double>> derived_widest_shares;
  std::string derived_widest_cause;
  // Every sample (extremes too) whose envelope is wider than its cpu64 value's magnitude (or than
  // kUlpZeroThreshold, nearer 0): no correct digit is left for a conforming implementation there
  // (ill_conditioned counts them;
  // ill_conditioned_inputs holds the first kDifferentialInputs, worst first).
  size_t ill_conditioned = 0;
  std::vector<std::string> ill_conditioned_inputs;
  // The tolerance's Widening (filled when it has one, Tolerance::widened): `widened` counts the
  // checked samples next to a decision, whose bound some component widens, and `widened_needed`
  // those of them with a component whose error passed by the widening alone (over the plain bound).
  bool widening = false;
  size_t widened = 0, widened_needed = 0;
  // The checked sample with the largest abs error (or the first NaN/Inf or out-of-range sample).
  std::optional<size_t> worst;
  std::string worst_reason;
  double worst_value = 0, worst_reference = 0;  // first result component of the worst sample
  bool pass = false;
};

// Distance between a float result and the double reference in units of float's spacing at the
// reference (a denormal spacing below FLT_MIN). Infinite when exactly one side is NaN or Inf.
double ulp_distance(double value, double reference);
// The same in units of half's spacing (2^-24 below 2^-14), the reference rounded to half first.
double half_ulp_distance(double value, double reference);

// What a half result is held to: one step of an 8-bit display, 1/255, absolute, or relative for
// results past 1 (a sample passes when either holds). It answers "does this function keep display
// accuracy in half?", not a precision claim: GLSL sets no precision for float16_t arithmetic.
// Non-finite results at the extreme samples (float inputs past half's 65504 are infinite in half)
// are counted and reported, not failures; in the domain they fail.
const Tolerance& half_display_tolerance();

// Each sample's extra absolute bounds from `tolerance`'s Widening (output_components() per sample,
// in order), computed on every hardware thread; empty when the tolerance has no Widening.
std::vector<double> widen(const FunctionSpec& spec, const Tolerance& tolerance, const InputSet& inputs);

ErrorStats compare(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& out,
                   const std::vector<double>& reference);

// What a conforming GLSL implementation may return for each sample: the mirror run on
// criminowl::bound::Interval (spec.cpu_bound), on every hardware thread.
struct Envelope {
  std::vector<double> lo, hi;  // inputs.size() * output_components()
  std::vector<uint8_t> flags;  // per sample: kUndecided, kLost
  static constexpr uint8_t kUndecided = 1, kLost = 2;
  size_t paths = 0;  // mirror runs in all (one per sample where nothing straddled)
};
// Throws std::invalid_argument when the function has no Interval instantiation of its mirror.
Envelope derive_envelope(const FunctionSpec& spec, const InputSet& inputs);

// compare() against the envelope: a component passes when it lies in [lo, hi] (or within the
// tolerance's own bounds, where it has any), and the derived columns of ErrorStats are filled.
ErrorStats compare_derived(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& out,
                           const std::vector<double>& reference, const Envelope& envelope);

// A hand tolerance against the envelope: the largest, over the checked decided samples, of the
// envelope's reach from the cpu64 value (the farthest conforming result) over what `hand` allows
// there (the largest of its ULP, absolute and relative bounds). Above 1, some conforming GPU
// fails the hand tolerance: it is a claim about the GPUs measured, not about GLSL. Below 1, it
// admits errors no conforming GPU makes, and could be that factor tighter. -1 where `hand` sets
// no bound or no sample is decided.
double envelope_over_hand(const FunctionSpec& spec, const InputSet& inputs, const std::vector<double>& reference,
                          const Envelope& envelope, const Tolerance& hand);

struct CheckRow {
  std::string function;
  Backend backend;
  ErrorStats stats;
  std::string tolerance;
  std::string worst_input;  // format_input of the worst sample, with its extreme's name or its line
  std::string reference;    // what the results are compared with: "cpu64" when empty, or "expected"
  double seconds = 0;       // evaluation wall time (GPU: generation excluded, read-back included)
};

struct CheckOptions {
  InputOptions inputs;
  std::vector<Backend> backends = {Backend::Cpu64, Backend::Cpu32, Backend::Gl, Backend::GlFrag};
};

// Two GPU compiler paths against each other on the same inputs, with no reference involved: the
// GL one (gl, or gl-frag when gl is not asked) and vk. A difference beyond the function's tolerance
// while each is close to cpu64 is a driver question, not the math's.
struct DifferentialRow {
  std::string function;
  Backend a = Backend::Gl, b = Backend::Vk;
  size_t samples = 0;                   // every sample, extremes included
  size_t differing = 0;                 // samples whose results differ in any bit (a NaN matches a NaN)
  size_t beyond_tolerance = 0;          // checked samples where the two differ beyond the tolerance (or one is NaN/Inf)
  double max_abs = 0, max_ulp = 0;      // over the checked samples where both are finite
  double a_max_abs = 0, b_max_abs = 0;  // each path's max abs error against cpu64
  std::string tolerance;
  std::string largest;  // the checked sample of the largest difference: "input -> a, b" (empty when none)
  // The first samples beyond the tolerance (at most kDifferentialInputs): "input -> a, b".
  std::vector<std::string> disagreements;
};

// Checks each function on each backend against cpu64; `gpu` may be null when no GPU backend is
// asked. With `differential`, and vk among the backends with gl or gl-frag, it also gets one
// DifferentialRow per function.
std::vector<CheckRow> check(const std::vector<const FunctionSpec*>& functions, const CheckOptions& options,
                            GpuRunner* gpu, std::vector<DifferentialRow>* differential = nullptr);

// Checks a function (with or without a mirror) against values computed elsewhere: `expected` holds
// output_components() values per sample of `inputs`, and is the reference of every backend. An
// expected NaN or Inf is met only by the same NaN or Inf (those samples are not failures then);
// every sample is held to `tolerance`. `gpu` may be null when no GL backend is asked.
std::vector<CheckRow> check_expected(const FunctionSpec& spec, const InputSet& inputs,
                                     const std::vector<double>& expected, const Tolerance& tolerance,
                                     const std::vector<Backend>& backends, GpuRunner* gpu);

// check_expected on results already computed (one output and its seconds per backend, in
// order): for results that come from elsewhere, such as a watchdog's child process.
std::vector<CheckRow> compare_expected(const FunctionSpec& spec, const InputSet& inputs,
                                       const std::vector<double>& expected, const Tolerance& tolerance,
                                       const std::vector<Backend>& backends,
                                       const std::vector<std::vector<double>>& outputs,
                                       const std::vector<double>& seconds);

// The derived envelope's max width over the max abs error (how much room the GLSL rules leave
// beyond what this backend used); -1 when not derived or the error is 0.
double derived_tightness(const ErrorStats& s);
// Past this tightness the table names the widest envelope's input: the goal is 10, room
// for a conforming implementation ten times the error this backend made.
constexpr double kLooseTightness = 10;

// The accuracy table as text (aligned columns) and as CSV.
std::string format_table(const std::vector<CheckRow>& rows);
std::string format_csv(const std::vector<CheckRow>& rows);
// The differential table; with `inputs`, each function's disagreeing inputs under it.
std::string format_differential(const std::vector<DifferentialRow>& rows, bool inputs);
// "p.x=0.5 p.y=-1e+30 fuzz=0" for a sample.
std::string format_input(const FunctionSpec& spec, const double* values);

}  // namespace criminowl::harness
