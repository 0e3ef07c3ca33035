#include "harness/core/registry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "harness/io/parse_number.hpp"

namespace criminowl::harness {

std::string ValueType::glsl() const {
  static const char* const scalar[] = {"float", "int", "uint"};
  static const char* const vector[] = {"vec", "ivec", "uvec"};
  const size_t k = size_t(kind);
  if (components == 1) return scalar[k];
  return vector[k] + std::to_string(components);
}

bool Tolerance::accepts(double ulp_error, double abs_error, double rel_error, size_t component, double extra) const {
  if (abs_error == 0) return true;
  const double a = abs_bound(component) + extra;
  return (ulp > 0 && ulp_error <= ulp) || (a > 0 && abs_error <= a) || (rel > 0 && rel_error <= rel);
}

bool Tolerance::has_bounds() const {
  return ulp > 0 || abs > 0 || rel > 0 || std::any_of(abs_each.begin(), abs_each.end(), [](double a) { return a > 0; });
}

double Tolerance::ratio(double ulp_error, double abs_error, double rel_error, size_t component, double extra) const {
  if (abs_error == 0) return 0;
  const double a = abs_bound(component) + extra;
  double r = INFINITY;
  if (ulp > 0) r = std::min(r, ulp_error / ulp);
  if (a > 0) r = std::min(r, abs_error / a);
  if (rel > 0) r = std::min(r, rel_error / rel);
  return r;
}

std::string Tolerance::describe() const {
  std::ostringstream out;
  const char* sep = "";
  if (ulp > 0) {
    out << ulp << " ulp";
    sep = " | ";
  }
  if (!abs_each.empty()) {
    out << sep << "abs ";
    for (size_t c = 0; c < abs_each.size(); ++c) out << (c ? "/" : "") << abs_each[c];
    sep = " | ";
  } else if (abs > 0) {
    out << sep << "abs " << abs;
    sep = " | ";
  }
  if (rel > 0) {
    out << sep << "rel " << rel;
  }
  const std::string text = out.str();
  const std::string widened = widening ? " + decisions" : "";
  if (envelope) return (text.empty() ? "derived" : "derived | " + text) + widened;
  return (text.empty() ? "exact" : text) + widened;
}

Tolerance parse_tolerance(const std::string& text) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("tolerance \"" + text + "\": " + what +
                                " (expected ulp:N, abs:X, rel:X or derived, or several joined by commas)");
  };
  Tolerance t;
  t.reason = "given as " + text;
  std::string seen;
  if (text.empty()) fail("empty");
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    std::string part = text.substr(start, comma - start);
    const size_t first = part.find_first_not_of(" \t"), last = part.find_last_not_of(" \t");
    part = first == std::string::npos ? "" : part.substr(first, last - first + 1);
    const size_t colon = part.find(':');
    if (part.empty()) fail("an empty part");
    if (part == "derived") {
      if (t.envelope) fail("\"derived\" is given twice");
      t.envelope = true;
      start = comma + 1;
      continue;
    }
    if (colon == std::string::npos) fail("\"" + part + "\" has no ':'");
    const std::string kind = part.substr(0, colon), value = part.substr(colon + 1);
    double v = 0;
    try {
      v = parse_number<double>(value);
    } catch (const NumberError& e) {
      fail("\"" + part + "\": " + e.what());
    }
    if (!(v >= 0)) fail("\"" + part + "\": a bound must be 0 or more");
    double* slot = kind == "ulp" ? &t.ulp : kind == "abs" ? &t.abs : kind == "rel" ? &t.rel : nullptr;
    if (!slot) fail("\"" + kind + "\" is not ulp, abs or rel");
    if (seen.find("," + kind + ",") != std::string::npos) fail("\"" + kind + "\" is given twice");
    seen += "," + kind + ",";
    *slot = v;
    start = comma + 1;
  }
  return t;
}

FunctionSpec& FunctionSpec::domain(std::vector<Range> ranges) {
  input_domain.ranges = std::move(ranges);
  return *this;
}
FunctionSpec& FunctionSpec::canonicalize(std::function<void(double*)> fn) {
  input_domain.canonicalize = std::move(fn);
  return *this;
}
FunctionSpec& FunctionSpec::extreme(std::string label, std::vector<double> values) {
  input_domain.extremes.push_back({std::move(label), std::move(values)});
  return *this;
}
FunctionSpec& FunctionSpec::generic_extremes(bool on) {
  input_domain.generic_extremes = on;
  return *this;
}
FunctionSpec& FunctionSpec::result_range(double lo, double hi) {
  documented_range = Range{lo, hi};
  return *this;
}
FunctionSpec& FunctionSpec::tolerance(Tolerance t) {
  error_tolerance = std::move(t);
  return *this;
}
FunctionSpec& FunctionSpec::describe(std::string text) {
  summary = std::move(text);
  return *this;
}
FunctionSpec& FunctionSpec::call(std::string glsl_name) {
  glsl_call = std::move(glsl_name);
  return *this;
}
FunctionSpec& FunctionSpec::magnitude_sweep(bool on) {
  sweep_magnitude = on;
  return *this;
}

int FunctionSpec::input_components() const {
  int n = 0;
  for (const auto& a : args) n += a.type.components;
  return n;
}

std::vector<ScalarKind> FunctionSpec::input_kinds() const {
  std::vector<ScalarKind> kinds;
  for (const auto& a : args)
    for (int c = 0; c < a.type.components; ++c) kinds.push_back(a.type.kind);
  return kinds;
}

namespace {
const char* const kComponentNames[] = {"x", "y", "z", "w"};
}

std::vector<std::string> FunctionSpec::input_columns() const {
  std::vector<std::string> columns;
  for (const auto& a : args) {
    if (a.type.components == 1) {
      columns.push_back(a.name);
    } else {
      for (int i = 0; i < a.type.components; ++i) columns.push_back(a.name + "." + kComponentNames[i]);
    }
  }
  return columns;
}

std::vector<std::string> FunctionSpec::output_columns() const {
  if (result.components == 1) return {"out"};
  std::vector<std::string> columns;
  for (int i = 0; i < result.components; ++i) columns.push_back(std::string("out.") + kComponentNames[i]);
  return columns;
}

void FunctionSpec::validate() const {
  auto fail = [this](const std::string& what) { throw std::invalid_argument("function \"" + name + "\": " + what); };
  if (name.empty()) throw std::invalid_argument("a function needs a name");
  if (glsl_include.empty()) fail("no GLSL file");
  if (bool(cpu32) != bool(cpu64)) fail("a mirror needs both its float and its double instantiation");
  if (args.empty()) fail("no arguments");
  if (result.components < 1 || result.components > 4) fail("result must have 1 to 4 components");
  const int n = input_components();
  if (has_mirror() && int(input_domain.ranges.size()) != n)
    fail("domain has " + std::to_string(input_domain.ranges.size()) + " ranges for " + std::to_string(n) +
         " argument components");
  for (size_t i = 0; i < input_domain.ranges.size(); ++i) {
    const Range& r = input_domain.ranges[i];
    if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo <= r.hi))
      fail("domain range " + std::to_string(i) + " is not a finite [lo, hi]");
  }
  for (const auto& e : input_domain.extremes)
    if (int(e.values.size()) != n) fail("extreme \"" + e.name + "\" has the wrong number of components");
  if (documented_range && !(documented_range->lo <= documented_range->hi)) fail("result range is empty");
  if (error_tolerance.reason.empty()) fail("tolerance without a reason");
  if (!error_tolerance.abs_each.empty() && int(error_tolerance.abs_each.size()) != result.components)
    fail("tolerance has " + std::to_string(error_tolerance.abs_each.size()) + " absolute bounds for " +
         std::to_string(result.components) + " result components");
  if (sweep_magnitude && (args[0].type.kind != ScalarKind::Float || args[0].type.components < 2))
    fail("a magnitude sweep needs a vec2..vec4 position as the first argument");
}

void Registry::add(FunctionSpec spec) {
  spec.validate();
  if (find(spec.name)) throw std::invalid_argument("function \"" + spec.name + "\" is registered twice");
  specs_.push_back(std::move(spec));
}

void Registry::add_alias(const std::string& alias, const std::string& name) {
  if (find(alias)) throw std::invalid_argument("alias \"" + alias + "\" is already a registered name");
  bool known = false;
  for (const auto& s : specs_) known = known || s.name == name;
  if (!known) throw std::invalid_argument("alias \"" + alias + "\" names no registered function \"" + name + "\"");
  aliases_[alias] = name;
}

const FunctionSpec* Registry::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  if (const auto a = aliases_.find(name); a != aliases_.end()) return find(a->second);
  return nullptr;
}

const FunctionSpec& Registry::get(const std::string& name) const {
  if (const auto* s = find(name)) return *s;
  throw std::out_of_range("no function \"" + name + "\" in the registry");
}

std::vector<const FunctionSpec*> Registry::all() const {
  std::vector<const FunctionSpec*> out;
  for (const auto& s : specs_) out.push_back(&s);
  return out;
}

const Registry& library_registry() {
  static const Registry registry = [] {
    Registry r;
    register_math(r);
    register_pattern(r);
    register_noise(r);
    register_wood(r);
    register_brdf(r);
    register_ibl(r);
    register_geometry(r);
    register_color(r);
    // Names before the Filament-compatible renames (issue 13): the same functions, same arguments.
    r.add_alias("D_GGX", "D_GGX_Perceptual");
    r.add_alias("V_SmithGGXCorrelated", "V_SmithGGXCorrelated_Perceptual");
    return r;
  }();
  return registry;
}

}  // namespace criminowl::harness
