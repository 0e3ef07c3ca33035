// criminowl harness: the function registry. One table drives everything.
//
// A function is registered once: its name, the GLSL file that defines it, its signature (written
// as a C++ function type in GLSL terms: float, int, unsigned, glm::vec2..4, glm::ivec2..4,
// glm::uvec2..4), the C++ mirror as
// one generic callable that the registry instantiates for float and for double, the input domain
// (ranges per argument component, an optional canonicalizer, the named extreme inputs), the result
// range it documents, and its tolerance with the reason. From that entry the harness generates the
// compute and fragment wrappers, `criminowl eval` and `criminowl check` read and run it, and the
// tests sweep it on every backend.
//
//   registry.add(criminowl::harness::define<float(float, float)>(
//                    "falloff", "user/falloff.glsl", {"x", "k"},
//                    [](auto x, auto k) { return user::falloff(x, k); })
//                    .domain({{-10, 10}, {0.1, 5}})
//                    .result_range(0, 1)
//                    .tolerance(Tolerance::absolute(2e-6, "why this bound holds")));
#pragma once

#include <glm/glm.hpp>

#include "criminowl/scalar.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

namespace criminowl::harness {

enum class ScalarKind { Float, Int, Uint };

// A GLSL value type: float, int, uint, vecN, ivecN, uvecN.
struct ValueType {
  ScalarKind kind = ScalarKind::Float;
  int components = 1;
  std::string glsl() const;  // "float", "vec3", "ivec2", "uint", ...
  bool operator==(const ValueType& other) const { return kind == other.kind && components == other.components; }
};

struct Arg {
  std::string name;
  ValueType type;
};

struct Range {
  double lo = 0, hi = 0;
};

// One named input, a value per argument component (for example "p at FLT_MAX").
struct NamedInput {
  std::string name;
  std::vector<double> values;
};

struct Domain {
  // One range per argument component, in order: where seeded random samples and grids are drawn
  // and where the tolerance is asserted.
  std::vector<Range> ranges;
  // Optional: maps a sample drawn uniformly from `ranges` into the valid set of the domain (for
  // example: sort the pulse edges). Gets the sample's components, in double, to change in place.
  std::function<void(double*)> canonicalize;
  // Function-specific extremes, checked for finiteness and range (not accuracy) with the generic set.
  std::vector<NamedInput> extremes;
  // Also generate the generic extreme set of docs/design.md (0, -0, denormals, +-FLT_MIN, +-0.5, +-1,
  // +-2, 1e4..1e30, +-FLT_MAX) on each component. Int components never get them.
  bool generic_extremes = true;
};

// A function's widening of its tolerance at its decisions, sample by sample (Tolerance::widened).
// A comparison whose two sides give results a jump apart (the sign of an octave's noise in
// turbulence's gradient, a clamp that sets a gradient to 0) is a decision a float evaluation may
// take the other way from the double reference wherever the compared value lies within the float
// error of the threshold; there the result may be off by the jump, which no bound on rounding
// covers. Given a sample's components (the exact float inputs, in double), the widening writes one
// extra absolute bound per result component into `extra`: the jump of each decision the float
// evaluation may take the other way, computed in double, and 0 where no decision is that close. It
// must be sound: a float path of a conforming GPU is within the plain bound plus the extra of the
// double path. It must be a pure function (check calls it from every hardware thread at once).
using Widening = std::function<void(const double* in, double* extra)>;

// A sample passes when any one bound holds: ulp <= ulp, or abs <= abs, or rel <= rel. A bound of 0
// is not used (except that an exact result always passes).
//
// Tolerance::derived() sets no number: a result passes when it lies inside the envelope that the
// mirror on criminowl::bound::Derived derives from the GLSL 4.60 precision rules for the same
// float inputs (criminowl/bound.hpp); outside, no conforming implementation could have returned
// it. Combined with bounds ("derived,abs:1e-6"), a sample passes when it is inside or within one.
//
// Tolerance::absolute_each() sets one absolute bound per result component, for a vec4 of a value
// and its gradient whose scales are far apart. widened() adds a Widening: component c passes when
// its absolute error is within its absolute bound plus the sample's extra bound there.
struct Tolerance {
  double ulp = 0;
  double abs = 0;
  double rel = 0;
  std::string reason;
  bool envelope = false;  // the derived envelope (Tolerance::derived())
  // One absolute bound per result component, in place of `abs` (empty: `abs` for each).
  std::vector<double> abs_each{};
  Widening widening{};  // empty: no sample is widened

  static Tolerance absolute(double abs, std::string reason) { return {0, abs, 0, std::move(reason)}; }
  static Tolerance absolute_each(std::vector<double> abs, std::string reason) {
    Tolerance t{0, 0, 0, std::move(reason)};
    t.abs_each = std::move(abs);
    return t;
  }
  static Tolerance ulps(double ulp, std::string reason) { return {ulp, 0, 0, std::move(reason)}; }
  static Tolerance derived(std::string reason = "the GLSL 4.60 precision envelope of the mirror's operations") {
    return {0, 0, 0, std::move(reason), true};
  }
  Tolerance& or_ulps(double u) {
    ulp = u;
    return *this;
  }
  Tolerance& or_relative(double r) {
    rel = r;
    return *this;
  }
  Tolerance& or_absolute(double a) {
    abs = a;
    return *this;
  }
  Tolerance& widened(Widening w) {
    widening = std::move(w);
    return *this;
  }

  // The absolute bound of result component `component` (abs_each's, or abs).
  double abs_bound(size_t component) const {
    return abs_each.empty() ? abs : component < abs_each.size() ? abs_each[component] : 0;
  }
  // The hand-set bounds (not the envelope, which compare() applies per sample), for result
  // component `component`, its absolute bound widened by `extra` (the sample's Widening there).
  bool accepts(double ulp_error, double abs_error, double rel_error, size_t component = 0, double extra = 0) const;
  bool has_bounds() const;
  // How far into the tolerance an error goes: the smallest of error / bound over the bounds set
  // (a sample passes when one holds), so <= 1 passes, and 0 for an exact result; infinite when no
  // bound is set. The datasheet's accuracy axis: comparable across functions where raw ULP is not.
  double ratio(double ulp_error, double abs_error, double rel_error, size_t component = 0, double extra = 0) const;
  // "abs 2e-06", "4 ulp | abs 1e-06", "derived", "derived | abs 1e-06", "abs 0.0013/0.25/0.25/0.25",
  // and " + decisions" after any of them where a Widening is set.
  std::string describe() const;
};

// A tolerance from its text: "ulp:N", "abs:X", "rel:X" or "derived", or several joined by commas ("ulp:4,abs:1e-6");
// a sample passes when any one holds. Throws std::invalid_argument naming the part that is wrong.
// The reason recorded is "given as <text>".
Tolerance parse_tolerance(const std::string& text);

// Evaluates one sample: `in` holds the argument components, `out` receives the result components.
using Cpu32Fn = std::function<void(const float* in, float* out)>;
using Cpu64Fn = std::function<void(const double* in, double* out)>;
// The mirror in half (criminowl::half): floats in, each rounded to half first, and the half results
// out as floats (exact).
using Cpu16Fn = std::function<void(const float* in, float* out)>;
// The mirror on criminowl::bound::Derived (criminowl/bound.hpp): the exact float inputs in, and
// for each result component the envelope [lo, hi] of what a conforming GLSL implementation may
// return; the enclosure says whether a decision straddled (the sample is "undecided").
using CpuBoundFn = std::function<bound::Enclosure(const double* in, double* lo, double* hi)>;

struct FunctionSpec {
  std::string name;          // registry name, also the GLSL function called
  std::string glsl_include;  // "criminowl/pattern/eye.glsl", or a user's file by its path
  std::string glsl_call;     // the GLSL function name when it differs from `name` (overloads)
  std::string summary;       // one line for `eval --list`
  std::vector<Arg> args;
  ValueType result;
  Cpu32Fn cpu32;
  Cpu64Fn cpu64;
  Cpu16Fn cpu16;         // set by define<>; empty for a function read from its GLSL
  CpuBoundFn cpu_bound;  // set by define<>; empty for a function read from its GLSL
  Domain input_domain;
  Tolerance error_tolerance;
  std::optional<Range> documented_range;  // every finite input must give a result in here
  // The first argument is a position whose precision at large magnitudes `check` measures
  // (harness/core/precision.hpp): set for the noise, whose users need to know where float stops.
  bool sweep_magnitude = false;
  // Searched for the GLSL's #includes before criminowl's library (a user's include directories).
  std::vector<std::filesystem::path> glsl_dirs;

  // Builder-style setters, so a registration reads as one expression.
  FunctionSpec& domain(std::vector<Range> ranges);
  FunctionSpec& canonicalize(std::function<void(double*)> fn);
  FunctionSpec& extreme(std::string name, std::vector<double> values);
  FunctionSpec& generic_extremes(bool on);
  FunctionSpec& result_range(double lo, double hi);
  FunctionSpec& tolerance(Tolerance t);
  FunctionSpec& describe(std::string text);
  FunctionSpec& call(std::string glsl_name);
  FunctionSpec& magnitude_sweep(bool on = true);

  // Argument component names as CSV columns: "p.x", "p.y", "fuzz". Result columns: "out" or "out.x"...
  std::vector<std::string> input_columns() const;
  std::vector<std::string> output_columns() const;
  int input_components() const;
  // The scalar kind of each input component, in column order.
  std::vector<ScalarKind> input_kinds() const;
  int output_components() const { return result.components; }
  const std::string& glsl_function() const { return glsl_call.empty() ? name : glsl_call; }
  // A user's function read from its GLSL alone has no mirror: it runs on the GPU backends only,
  // against expected values (check_expected).
  bool has_mirror() const { return bool(cpu64) && bool(cpu32); }

  // Throws std::invalid_argument naming what is inconsistent (domain size, missing callable...).
  void validate() const;
};

class Registry {
 public:
  // Adds (after validate()); throws std::invalid_argument on a duplicate name.
  void add(FunctionSpec spec);
  // An old spelling that find() and get() still resolve to `name` (which must be registered);
  // all() does not list it, so a check of everything runs each function once.
  void add_alias(const std::string& alias, const std::string& name);
  const FunctionSpec* find(const std::string& name) const;  // a name or an alias
  const FunctionSpec& get(const std::string& name) const;   // throws std::out_of_range naming it
  std::vector<const FunctionSpec*> all() const;             // in registration order, no aliases
  size_t size() const { return specs_.size(); }

 private:
  std::vector<FunctionSpec> specs_;
  std::map<std::string, std::string> aliases_;
};

// The registry of every criminowl library function (filled by library_*.cpp).
const Registry& library_registry();

// Adds the library's functions topic by topic; library_registry() calls them all.
void register_math(Registry& registry);
void register_pattern(Registry& registry);
void register_noise(Registry& registry);
void register_wood(Registry& registry);
void register_brdf(Registry& registry);
void register_ibl(Registry& registry);
void register_geometry(Registry& registry);
void register_color(Registry& registry);

// ---- define<Sig>: the typed front end ------------------------------------------------------------

namespace detail {

template <class X>
struct glsl_traits;
template <>
struct glsl_traits<float> {
  static constexpr ScalarKind kind = ScalarKind::Float;
  static constexpr int n = 1;
};
template <>
struct glsl_traits<int> {
  static constexpr ScalarKind kind = ScalarKind::Int;
  static constexpr int n = 1;
};
template <>
struct glsl_traits<unsigned> {
  static constexpr ScalarKind kind = ScalarKind::Uint;
  static constexpr int n = 1;
};
template <int N>
struct glsl_traits<glm::vec<N, float, glm::defaultp>> {
  static constexpr ScalarKind kind = ScalarKind::Float;
  static constexpr int n = N;
};
template <int N>
struct glsl_traits<glm::vec<N, int, glm::defaultp>> {
  static constexpr ScalarKind kind = ScalarKind::Int;
  static constexpr int n = N;
};
template <int N>
struct glsl_traits<glm::vec<N, unsigned, glm::defaultp>> {
  static constexpr ScalarKind kind = ScalarKind::Uint;
  static constexpr int n = N;
};

// The GLSL-typed X with its float parts as T (int parts stay int).
template <class X, class T>
struct rebind {
  using type = X;
};
template <class T>
struct rebind<float, T> {
  using type = T;
};
template <int N, class T>
struct rebind<glm::vec<N, float, glm::defaultp>, T> {
  using type = glm::vec<N, T, glm::defaultp>;
};
template <class X, class T>
using rebind_t = typename rebind<X, T>::type;

template <class X>
ValueType value_type() {
  return {glsl_traits<X>::kind, glsl_traits<X>::n};
}

// One input component as the argument's scalar. An int or uint argument travels in the float array
// of the cpu32 path, where INT_MAX and UINT_MAX round up to 2^31 and 2^32: converting those to the
// integer is undefined behaviour, so the value is clamped to the type's range first, which gives
// back the intended INT_MAX or UINT_MAX.
template <class E, class S>
E load_scalar(S value) {
  if constexpr (std::is_integral_v<E> && std::is_floating_point_v<S>) {
    const double v = double(value);
    if (!(v > double(std::numeric_limits<E>::min()))) return std::numeric_limits<E>::min();  // NaN too
    if (v >= double(std::numeric_limits<E>::max())) return std::numeric_limits<E>::max();
    return E(v);
  } else {
    return E(value);
  }
}

template <class V, class S>
V load(const S* in, int& at) {
  if constexpr (std::is_arithmetic_v<V> || std::is_same_v<V, criminowl::half> || criminowl::kIsBound<V>) {
    return load_scalar<V>(in[at++]);
  } else {
    V v;
    for (int i = 0; i < V::length(); ++i) v[i] = load_scalar<typename V::value_type>(in[at++]);
    return v;
  }
}

template <class V, class S>
void store(const V& v, S* out) {
  if constexpr (std::is_arithmetic_v<V> || std::is_same_v<V, criminowl::half>) {
    out[0] = S(v);
  } else {
    for (int i = 0; i < V::length(); ++i) out[i] = S(v[i]);
  }
}

// The mirror on scalar T, reading and writing arrays of S (T itself, or float for half).
template <class T, class S, class R, class... A, class F>
auto make_evaluator_on(F f) {
  return [f](const S* in, S* out) {
    int at = 0;
    // Braced init list: arguments are loaded left to right.
    auto args = std::tuple<rebind_t<A, T>...>{load<rebind_t<A, T>>(in, at)...};
    store<rebind_t<R, T>>(rebind_t<R, T>(std::apply(f, args)), out);
  };
}

template <class V>
void store_bounds(const V& v, bound::Derived* out) {
  if constexpr (std::is_same_v<V, bound::Derived>) {
    out[0] = v;
  } else {
    for (int i = 0; i < V::length(); ++i) out[i] = v[i];
  }
}

// The mirror on Interval: every path of its straddling decisions, hulled (bound::enclose).
template <class R, class... A, class F>
auto make_bound_evaluator(F f) {
  using I = bound::Derived;
  return [f](const double* in, double* lo, double* hi) {
    return bound::enclose<I>(
        glsl_traits<R>::n,
        [&](I* out) {
          int at = 0;
          auto args = std::tuple<rebind_t<A, I>...>{load<rebind_t<A, I>>(in, at)...};
          store_bounds(rebind_t<R, I>(std::apply(f, args)), out);
        },
        lo, hi);
  };
}

template <class T, class R, class... A, class F>
auto make_evaluator(F f) {
  return make_evaluator_on<T, T, R, A...>(f);
}

template <class Sig>
struct signature;
template <class R, class... A>
struct signature<R(A...)> {
  template <class F>
  static void fill(FunctionSpec& spec, const std::vector<std::string>& names, F f) {
    if (names.size() != sizeof...(A))
      throw std::invalid_argument(spec.name + ": " + std::to_string(names.size()) + " argument names for " +
                                  std::to_string(sizeof...(A)) + " arguments");
    const ValueType types[] = {value_type<A>()...};
    for (size_t i = 0; i < names.size(); ++i) spec.args.push_back({names[i], types[i]});
    spec.result = value_type<R>();
    static_assert(glsl_traits<R>::kind == ScalarKind::Float, "results are float or vecN");
    spec.cpu32 = make_evaluator<float, R, A...>(f);
    spec.cpu64 = make_evaluator<double, R, A...>(f);
    spec.cpu16 = make_evaluator_on<criminowl::half, float, R, A...>(f);
    spec.cpu_bound = make_bound_evaluator<R, A...>(f);
  }
};

}  // namespace detail

// Registers a function whose GLSL signature is Sig (for example float(glm::vec2, float)). `mirror`
// is called with the float, the double and the criminowl::half rebinding of the arguments (a
// generic lambda; one that names its type, as an int-argument function must, needs cpu16 set
// apart, see library_ibl.cpp). It must be a pure function: the CPU backends call it from every
// hardware thread at once.
template <class Sig, class F>
FunctionSpec define(std::string name, std::string glsl_include, std::vector<std::string> arg_names, F mirror) {
  FunctionSpec spec;
  spec.name = std::move(name);
  spec.glsl_include = std::move(glsl_include);
  detail::signature<Sig>::fill(spec, arg_names, mirror);
  return spec;
}

}  // namespace criminowl::harness
