// criminowl-bench datasheet: every registered function's GPU cost per evaluation next to its error
// against cpu64, the same registry and comparison `criminowl check` uses.
//
// Cost: the generated compute wrapper (harness/core/codegen.hpp) dispatched over N seeded random
// inputs already in an SSBO, the dispatch alone timed (no upload, no read-back). The overhead,
// the same dispatch of a kernel that reads the same input words and writes the same output words
// without calling the function, is timed the same way and subtracted: what is left is the
// function's own arithmetic, in ns per evaluation.
#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>

#include "bench/bench.hpp"
#include "harness/core/codegen.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/vk_context.hpp"

namespace criminowl::bench {

namespace h = criminowl::harness;

namespace {

// Same bindings, uniforms and memory traffic as compute_wrapper, no function call.
std::string trivial_kernel(const h::FunctionSpec& spec) {
  const int in_n = spec.input_components(), out_n = spec.output_components();
  std::string s = "#version 450 core\n// criminowl-bench: the dispatch overhead of \"" + spec.name + "\"'s wrapper.\n" +
                  "layout(local_size_x = " + std::to_string(h::kComputeGroupSize) + ") in;\n" +
                  "layout(std430, binding = 0) readonly buffer Inputs { uint words[]; } inputs;\n"
                  "layout(std430, binding = 1) writeonly buffer Outputs { uint words[]; } outputs;\n"
                  "uniform uint uFirst;\nuniform uint uCount;\nvoid main() {\n"
                  "  uint i = gl_GlobalInvocationID.x;\n  if (i >= uCount) return;\n"
                  "  uint at = (uFirst + i) * " +
                  std::to_string(in_n) + "u;\n  uint x = 0u;\n";
  for (int k = 0; k < in_n; ++k) s += "  x ^= inputs.words[at + " + std::to_string(k) + "u];\n";
  s += "  uint to = (uFirst + i) * " + std::to_string(out_n) + "u;\n";
  for (int c = 0; c < out_n; ++c) s += "  outputs.words[to + " + std::to_string(c) + "u] = x;\n";
  return s + "}\n";
}

h::Program compute_program(const h::ShaderLibrary& library, const std::string& text, const std::string& what) {
  const h::ShaderSource src = library.expand(text, "<" + what + ">");
  return h::Program(h::link_program({h::compile_shader(GL_COMPUTE_SHADER, src, what)}, what));
}

uint32_t to_word(double v, h::ScalarKind kind) {
  uint32_t word;
  if (kind == h::ScalarKind::Float) {
    const float f = float(v);
    std::memcpy(&word, &f, sizeof word);
  } else {
    const int32_t i = int32_t(v);
    std::memcpy(&word, &i, sizeof word);
  }
  return word;
}

struct Buffers {
  GLuint ids[2] = {0, 0};
  Buffers() { glCreateBuffers(2, ids); }
  ~Buffers() { glDeleteBuffers(2, ids); }
};

std::string topic_of(const h::FunctionSpec& spec) {
  // "criminowl/<topic>/<name>.glsl"
  const auto a = spec.glsl_include.find('/'), b = spec.glsl_include.find('/', a + 1);
  return a == std::string::npos || b == std::string::npos ? "user" : spec.glsl_include.substr(a + 1, b - a - 1);
}

// The half columns' random samples: a tenth of the GPU's (cpu16 is a software half, about 30 times
// slower than float), at least 2^16.
size_t half_samples(size_t samples) { return std::max(samples / 10, size_t(1) << 16); }

// The derived columns' random samples: the mirror on bound::Derived runs hundreds of affine
// operations a sample for the noise and wood (eye's few dozen take 3.4 us), so 2^16 (2^12 quick),
// plus the grid.
size_t derived_samples(bool quick) { return quick ? size_t(1) << 12 : size_t(1) << 16; }

// Where the hand tolerance stands against the envelope (h::envelope_over_hand).
std::string hand_verdict(double over_hand) {
  if (over_hand < 0) return "-";
  return over_hand > 1 ? "tighter" : "looser";
}

}  // namespace

std::vector<Table> datasheet_section(Context& context) {
  const size_t samples = context.options.quick ? size_t(1) << 16 : size_t(1) << 20;
  const int repeats = context.options.repeats;
  Table t;
  t.name = "datasheet";
  t.title = "Datasheet: GPU cost per evaluation and error against cpu64, every registered function";
  t.note =
      "ns/eval: the compute wrapper dispatched over " + std::to_string(samples) +
      " seeded random inputs already on the GPU, dispatch only, median of " + std::to_string(repeats) +
      " after a warm-up, minus the same dispatch of a kernel that moves the same words without calling the "
      "function (overhead column). noise_ns: the overhead's own spread (max - min) per evaluation; resolved = no where "
      "ns_per_eval is below it (the function costs less than the run-to-run variation of moving its words: read "
      "it as an upper bound). Error: `criminowl check` on "
      "the gl backend (the same random inputs plus the grid; extremes count for finiteness only), against cpu64 "
      "on the exact float inputs. vk_*: the same check on the vk backend (SPIR-V through glslang on the Vulkan "
      "device), and gl_vk_max_abs the largest difference between the two GPU paths on the checked samples "
      "(`criminowl check --differential`). half_*: `criminowl check --backend cpu16 --backend vk-f16` on " +
      std::to_string(half_samples(samples)) +
      " random samples (the mirror in criminowl::half, the GLSL in float16_t), at the inputs rounded to half, "
      "against cpu64 at those inputs, judged against 1/255 (absolute, or relative past 1); half_over is the share "
      "of checked values over it on either, half_verdict `keeps` when both pass, else `range` where the worst "
      "failure is a NaN, an Inf or a cpu64 value past half's 65504, `precision` otherwise. ULP zero threshold: "
      "max_ulp_nonzero is max_ulp over the results with |cpu64| >= 2^-20 (about 1e-6); nearer 0 a float's spacing "
      "vanishes and a result is judged on max_abs alone (max_ulp keeps every result). error_over_tolerance: the "
      "worst checked result's error in units of the function's own tolerance (the smallest of error / bound over "
      "its bounds; <= 1 passes), the accuracy axis of the datasheet plot. derived_*: `criminowl check --tolerance "
      "derived` on gl over " +
      std::to_string(derived_samples(context.options.quick)) +
      " random samples and the grid: the GLSL 4.60 precision envelope's max width (hi - lo, docs/derived.md), its "
      "tightness (that width over the observed max abs error), the undecided samples, and what makes the widest "
      "envelope (the share of its width each allowance of the model makes). envelope_over_hand: the envelope's "
      "farthest reach from cpu64 over what the hand tolerance allows there, the worst sample's; above 1 the hand "
      "tolerance is tighter than GLSL promises (a claim about llvmpipe), below 1 looser (it could be that factor "
      "tighter and still pass every conforming GPU).";
  t.columns = {"function",
               "topic",
               "samples",
               "ns_per_eval",
               "ns_min",
               "ns_max",
               "gross_ns",
               "overhead_ns",
               "noise_ns",
               "resolved",
               "clock",
               "max_ulp",
               "mean_ulp",
               "max_abs",
               "tolerance",
               "pass",
               "vk_max_ulp",
               "vk_max_abs",
               "vk_pass",
               "gl_vk_max_abs",
               "cpu16_max_abs",
               "vkf16_max_abs",
               "half_over",
               "half_verdict",
               "max_ulp_nonzero",
               "error_over_tolerance",
               "derived_max_width",
               "derived_tightness",
               "derived_undecided",
               "envelope_over_hand",
               "hand_vs_derived",
               "widest_cause"};
  const std::string no_vk = h::vulkan_unavailable_reason();
  if (!no_vk.empty()) t.note += " No Vulkan device here (" + no_vk + "): the vk and vk-f16 columns are -.";

  h::GpuRunner gpu(context.gl, context.library);
  const auto specs = h::library_registry().all();
  size_t done = 0;
  for (const h::FunctionSpec* spec : specs) {
    context.gl.make_current();
    const h::Program fn = compute_program(context.library, h::compute_wrapper(*spec), spec->name + " (datasheet)");
    const h::Program trivial = compute_program(context.library, trivial_kernel(*spec), spec->name + " (overhead)");

    h::InputOptions input_options;
    input_options.random = samples;
    input_options.grid = 0;
    input_options.extremes = false;
    const h::InputSet inputs = h::make_inputs(*spec, input_options);
    const int in_n = spec->input_components(), out_n = spec->output_components();
    const auto kinds = spec->input_kinds();
    std::vector<uint32_t> words(inputs.size() * size_t(in_n));
    for (size_t i = 0; i < inputs.size(); ++i)
      for (int k = 0; k < in_n; ++k)
        words[i * size_t(in_n) + size_t(k)] = to_word(inputs.sample(i)[k], kinds[size_t(k)]);

    Buffers buffers;
    glNamedBufferData(buffers.ids[0], GLsizeiptr(words.size() * 4), words.data(), GL_STATIC_DRAW);
    glNamedBufferData(buffers.ids[1], GLsizeiptr(inputs.size() * size_t(out_n) * 4), nullptr, GL_DYNAMIC_COPY);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers.ids[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers.ids[1]);
    const GLuint groups = GLuint((inputs.size() + h::kComputeGroupSize - 1) / h::kComputeGroupSize);
    const auto dispatch = [&](const h::Program& p) {
      return [&p, groups, count = GLuint(inputs.size())] {
        glUseProgram(p.id());
        glUniform1ui(p.uniform("uFirst"), 0u);
        glUniform1ui(p.uniform("uCount"), count);
        glDispatchCompute(groups, 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
      };
    };
    // Both with the same clock: the query where it reads the work, else the wall clock.
    const GpuTimes gross_times = time_gpu(dispatch(fn), 1, repeats);
    const GpuTimes overhead_times = time_gpu(dispatch(trivial), 1, repeats);
    const bool query = gross_times.query_valid && overhead_times.query_valid;
    const Timing& gross = query ? gross_times.query : gross_times.wall;
    const Timing& overhead = query ? overhead_times.query : overhead_times.wall;
    glUseProgram(0);
    const double per = 1e9 / double(inputs.size());

    h::CheckOptions check_options;
    check_options.inputs.random = samples;
    // gl and, on the same inputs, the second compiler path (vk) and the two GPU paths compared.
    check_options.backends = {h::Backend::Gl};
    if (no_vk.empty()) check_options.backends.push_back(h::Backend::Vk);
    std::vector<h::DifferentialRow> differential;
    const auto rows = h::check({spec}, check_options, &gpu, &differential);
    const h::ErrorStats& e = rows.front().stats;

    std::string vk_ulp = "-", vk_abs = "-", vk_pass = "-", gl_vk = "-";
    if (rows.size() > 1) {
      const h::ErrorStats& v = rows.back().stats;
      vk_ulp = num(v.max_ulp, 3);
      vk_abs = num(v.max_abs, 3);
      vk_pass = v.pass ? "pass" : "FAIL";
      if (!differential.empty()) gl_vk = num(differential.front().max_abs, 3);
    }
    // Half precision: the mirror in half and, with a Vulkan device, the GLSL in float16_t.
    h::CheckOptions half_options;
    half_options.inputs.random = half_samples(samples);
    half_options.backends = {h::Backend::Cpu16};
    if (no_vk.empty()) half_options.backends.push_back(h::Backend::VkF16);
    const auto half_rows = h::check({spec}, half_options, &gpu);
    bool half_pass = true, half_range = false;
    size_t half_over = 0, half_values = 0;
    for (const h::CheckRow& r : half_rows) {
      half_pass = half_pass && r.stats.pass;
      // The worst failure names the kind (scripts/gen_precision_table.py reads check_half.txt so).
      const std::string& why = r.stats.worst_reason;
      half_range = half_range ||
                   (!r.stats.pass && (why == "NaN" || why == "Inf" || why.find("past half's") != std::string::npos));
      half_over = std::max(half_over, r.stats.over_tolerance);
      half_values = r.stats.checked * size_t(spec->output_components());
    }
    const std::string half_verdict = half_pass ? "keeps" : half_range ? "range" : "precision";

    // The derived envelope on gl, and the hand tolerance against it.
    h::FunctionSpec derived_spec = *spec;
    derived_spec.error_tolerance = h::Tolerance::derived();
    h::InputOptions derived_options;
    derived_options.random = derived_samples(context.options.quick);
    const h::InputSet derived_inputs = h::make_inputs(derived_spec, derived_options);
    const h::Envelope envelope = h::derive_envelope(derived_spec, derived_inputs);
    const auto derived_reference = h::evaluate(derived_spec, h::Backend::Cpu64, derived_inputs, nullptr);
    const h::ErrorStats d = h::compare_derived(derived_spec, derived_inputs,
                                               h::evaluate(derived_spec, h::Backend::Gl, derived_inputs, &gpu),
                                               derived_reference, envelope);
    if (!d.pass) progress("datasheet", spec->name + " on gl is outside its derived envelope: " + d.worst_reason);
    const double over_hand =
        h::envelope_over_hand(*spec, derived_inputs, derived_reference, envelope, spec->error_tolerance);
    const double tightness = h::derived_tightness(d);

    const double net = (gross.median - overhead.median) * per;
    // What the subtraction can resolve: the spread of the overhead's own repetitions.
    const double noise = (overhead.max - overhead.min) * per;
    context.figures["ns:" + spec->name] = net;
    context.figures["noise:" + spec->name] = noise;
    context.figures["ulp:" + spec->name] = e.max_ulp;
    context.figures["abs:" + spec->name] = e.max_abs;
    context.figures["tolratio:" + spec->name] = e.max_tolerance_ratio;
    t.add({spec->name,
           topic_of(*spec),
           std::to_string(inputs.size()),
           num(net, 3),
           num((gross.min - overhead.median) * per, 3),
           num((gross.max - overhead.median) * per, 3),
           num(gross.median * per, 3),
           num(overhead.median * per, 3),
           num(noise, 3),
           net > noise ? "yes" : "no",
           gross.clock,
           num(e.max_ulp, 3),
           num(e.mean_ulp, 3),
           num(e.max_abs, 3),
           rows.front().tolerance,
           e.pass ? "pass" : "FAIL",
           vk_ulp,
           vk_abs,
           vk_pass,
           gl_vk,
           num(half_rows.front().stats.max_abs, 3),
           half_rows.size() > 1 ? num(half_rows.back().stats.max_abs, 3) : "-",
           num(half_values ? double(half_over) / double(half_values) : 0.0, 3),
           half_verdict,
           num(e.max_ulp_nonzero, 3),
           num(e.max_tolerance_ratio, 3),
           num(d.derived_max_width, 3),
           tightness < 0 ? "-" : num(tightness, 3),
           std::to_string(d.undecided),
           over_hand < 0 ? "-" : num(over_hand, 3),
           hand_verdict(over_hand),
           d.derived_widest_cause});
    ++done;
    progress("datasheet", std::to_string(done) + "/" + std::to_string(specs.size()) + " " + spec->name + ": " +
                              num(net, 3) + " ns/eval, max ulp " + num(e.max_ulp, 3));
  }
  return {t};
}

Table pairs_table(const std::map<std::string, double>& figures) {
  Table t;
  t.name = "pairs";
  t.title = "Fast and accurate variants side by side";
  t.note =
      "The same figures as the datasheet (ns per evaluation on the GPU, max ULP / max abs against cpu64), fast "
      "variant first. G_Smith is the Schlick-GGX product matched to Smith (Karis 2013); V_SmithGGXCorrelated the "
      "height-correlated Smith visibility (Heitz 2014), which includes 1/(4 NoL NoV); F_Dielectric the exact "
      "unpolarised Fresnel. The SH9 row compares the whole irradiance passes of the ibl section (ms per cube, max "
      "relative error against the double reference).";
  t.columns = {"fast",           "fast_cost", "fast_error", "accurate",  "accurate_cost",
               "accurate_error", "cost_unit", "error_unit", "cost_ratio"};
  const auto get = [&](const std::string& key, double& v) {
    const auto it = figures.find(key);
    if (it == figures.end()) return false;
    v = it->second;
    return true;
  };
  // A cost below the overhead's spread is shown as "< noise" and gets no ratio.
  const auto brdf = [&](const std::string& fast, const std::string& accurate) {
    double fc = 0, fe = 0, ac = 0, ae = 0, fn = 0, an = 0;
    if (!get("ns:" + fast, fc) || !get("ulp:" + fast, fe) || !get("ns:" + accurate, ac) ||
        !get("ulp:" + accurate, ae) || !get("noise:" + fast, fn) || !get("noise:" + accurate, an))
      return;
    const bool resolved = fc > fn && ac > an;
    const auto cost = [](double c, double n) { return c > n ? num(c, 3) : "< " + num(n, 2) + " (noise)"; };
    t.add({fast, cost(fc, fn), num(fe, 3), accurate, cost(ac, an), num(ae, 3), "ns/eval", "max ulp",
           resolved ? num(ac / fc, 3) : "-"});
  };
  brdf("G_SchlickGGX", "V_SmithGGXCorrelated_Perceptual");
  brdf("G_Smith", "V_SmithGGXCorrelated_Perceptual");
  brdf("F_Schlick", "F_Dielectric");
  double sc = 0, se = 0, ic = 0, ie = 0;
  if (get("ibl:sh9_ms", sc) && get("ibl:sh9_error", se) && get("ibl:irradiance_ms", ic) &&
      get("ibl:irradiance_error", ie))
    t.add({"SH9 irradiance", num(sc, 3), num(se, 3), "convolved irradiance", num(ic, 3), num(ie, 3), "ms per cube",
           "max rel", sc > 0 ? num(ic / sc, 3) : "-"});
  return t;
}

}  // namespace criminowl::bench
