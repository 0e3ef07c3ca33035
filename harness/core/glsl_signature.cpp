#include "harness/core/glsl_signature.hpp"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace criminowl::harness {

std::mutex& glslang_mutex() {
  static std::mutex mutex;
  static const bool initialised = glslang::InitializeProcess();
  (void)initialised;
  return mutex;
}

namespace {

std::optional<ScalarKind> scalar_kind(glslang::TBasicType type) {
  switch (type) {
    case glslang::EbtFloat: return ScalarKind::Float;
    case glslang::EbtInt: return ScalarKind::Int;
    case glslang::EbtUint: return ScalarKind::Uint;
    default: return std::nullopt;
  }
}

// The type as GLSL spells it (without qualifiers).
std::string spelling(const glslang::TType& type) {
  std::string text;
  const glslang::TBasicType basic = type.getBasicType();
  if (type.isStruct()) {
    text = type.getTypeName().c_str();
  } else if (basic == glslang::EbtSampler) {
    text = type.getSampler().getString().c_str();
  } else if (type.isMatrix()) {
    const std::string prefix = basic == glslang::EbtDouble ? "dmat" : "mat";
    text = prefix + std::to_string(type.getMatrixCols());
    if (type.getMatrixCols() != type.getMatrixRows()) text += "x" + std::to_string(type.getMatrixRows());
  } else {
    static const std::pair<glslang::TBasicType, std::pair<const char*, const char*>> names[] = {
        {glslang::EbtFloat, {"float", "vec"}},      {glslang::EbtDouble, {"double", "dvec"}},
        {glslang::EbtInt, {"int", "ivec"}},         {glslang::EbtUint, {"uint", "uvec"}},
        {glslang::EbtBool, {"bool", "bvec"}},       {glslang::EbtFloat16, {"float16_t", "f16vec"}},
        {glslang::EbtInt64, {"int64_t", "i64vec"}}, {glslang::EbtUint64, {"uint64_t", "u64vec"}},
        {glslang::EbtVoid, {"void", "void"}}};
    text = type.getBasicTypeString().c_str();
    for (const auto& [b, n] : names)
      if (b == basic) text = type.isVector() ? n.second + std::to_string(type.getVectorSize()) : n.first;
  }
  if (type.isArray()) {
    const glslang::TArraySizes* sizes = type.getArraySizes();
    for (int d = 0; d < sizes->getNumDims(); ++d) {
      const int size = sizes->getDimSize(d);
      text += size > 0 ? "[" + std::to_string(size) + "]" : "[]";
    }
  }
  return text;
}

// Why a value of this type cannot pass through the harness's words; empty when it can.
std::string refusal(const glslang::TType& type) {
  if (type.isArray()) return "an array";
  if (type.isStruct()) return "a struct";
  if (type.getBasicType() == glslang::EbtSampler) return "a sampler or image";
  if (type.isMatrix()) return "a matrix";
  if (type.getBasicType() == glslang::EbtBool) return "a bool: use an int or a uint";
  if (type.getBasicType() == glslang::EbtDouble) return "a double (the harness's words are 32-bit)";
  if (type.getBasicType() == glslang::EbtVoid) return "void";
  if (!scalar_kind(type.getBasicType())) return "of a type the harness does not pass";
  if (type.getVectorSize() < 1 || type.getVectorSize() > 4) return "of an unsupported vector size";
  return {};
}

std::optional<ValueType> value_type(const glslang::TType& type) {
  if (!refusal(type).empty()) return std::nullopt;
  return ValueType{*scalar_kind(type.getBasicType()), type.getVectorSize()};
}

class FunctionCollector : public glslang::TIntermTraverser {
 public:
  explicit FunctionCollector(const ShaderSource& source) : source_(source) {}
  std::vector<GlslFunction> functions;

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() != glslang::EOpFunction) return true;
    GlslFunction f;
    const std::string mangled = node->getName().c_str();  // "falloff(f1;f1;"
    f.name = mangled.substr(0, mangled.find('('));
    const glslang::TSourceLoc& loc = node->getLoc();
    f.file = loc.string >= 0 && size_t(loc.string) < source_.files.size() ? source_.files[size_t(loc.string)]
                                                                          : "source " + std::to_string(loc.string);
    // glslang places a definition where its header ends (the line of its last parameter).
    f.line = loc.line;
    f.result_type = spelling(node->getType());
    f.result = value_type(node->getType());
    if (!f.result) f.refused_result = refusal(node->getType());
    const glslang::TIntermSequence& body = node->getSequence();
    if (!body.empty() && body[0]->getAsAggregate()) {
      for (TIntermNode* child : body[0]->getAsAggregate()->getSequence()) {
        const glslang::TIntermSymbol* symbol = child->getAsSymbolNode();
        if (!symbol) continue;
        const glslang::TType& type = symbol->getType();
        GlslParameter p;
        p.name = symbol->getName().c_str();
        p.type = spelling(type);
        switch (type.getQualifier().storage) {
          case glslang::EvqIn:
          case glslang::EvqConstReadOnly: break;
          case glslang::EvqOut: p.refused = "an out parameter"; break;
          case glslang::EvqInOut: p.refused = "an inout parameter"; break;
          default: p.refused = "of an unsupported storage qualifier"; break;
        }
        if (p.refused.empty()) p.refused = refusal(type);
        if (p.refused.empty() && (p.name.empty() || p.name.rfind("anon@", 0) == 0))
          p.refused = "unnamed (the CSV columns are named after the parameters)";
        if (p.refused.empty()) p.value = value_type(type);
        f.params.push_back(std::move(p));
      }
    }
    functions.push_back(std::move(f));
    return false;  // the body holds no function definitions
  }

 private:
  const ShaderSource& source_;
};

// glslang 12 reports a file and a line, not a column: where its message quotes a token that
// occurs once on that line of the file, the column is added ("f.glsl:4:14: 'x' : undeclared
// identifier"). glslang's own summary lines are dropped.
std::string with_columns(const std::string& log) {
  static const std::regex located(R"(^(ERROR|WARNING): (.+):(\d+): '([^']+)' :(.*)$)");
  std::istringstream lines(log);
  std::string line, out;
  while (std::getline(lines, line)) {
    if (line.find("compilation terminated") != std::string::npos ||
        line.find("compilation errors.") != std::string::npos)
      continue;
    // std::regex (libstdc++) recurses once per character it matches: a line of glslang's log that
    // quotes a long #error overflowed the stack. Such a line keeps its place without a column.
    constexpr size_t kLongestMatched = 4096;
    std::smatch m;
    if (line.size() <= kLongestMatched && std::regex_match(line, m, located)) {
      std::ifstream file(m[2].str(), std::ios::binary);
      std::string text;
      for (int n = std::stoi(m[3].str()); n > 0 && std::getline(file, text);) --n;
      const std::string token = m[4].str();
      const size_t at = file ? text.find(token) : std::string::npos;
      if (!token.empty() && at != std::string::npos && text.find(token, at + 1) == std::string::npos)
        line = m[1].str() + ": " + m[2].str() + ":" + m[3].str() + ":" + std::to_string(at + 1) + ": '" + token +
               "' :" + m[5].str();
    }
    out += line + "\n";
  }
  return out;
}

// Parses `text` as a GLSL 4.50 shader of `stage` without linking; the functions, or the log.
bool parse(const ShaderSource& source, EShLanguage stage, std::vector<GlslFunction>& functions, std::string& log) {
  glslang::TShader shader(stage);
  const char* text = source.text.c_str();
  const int length = int(source.text.size());
  shader.setStringsWithLengths(&text, &length, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientOpenGL, 450);
  shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
  if (!shader.parse(GetDefaultResources(), 450, ECoreProfile, false, false, EShMsgEnhanced)) {
    log = with_columns(source.map_log(shader.getInfoLog()));
    return false;
  }
  FunctionCollector collector(source);
  shader.getIntermediate()->getTreeRoot()->traverse(&collector);
  functions = std::move(collector.functions);
  return true;
}

std::string without_spaces(const std::string& text) {
  std::string out;
  for (char c : text)
    if (c != ' ' && c != '\t') out += c;
  return out;
}

std::string list(const std::vector<const GlslFunction*>& functions) {
  std::string out;
  for (const GlslFunction* f : functions) {
    const std::string sig = f->signature();
    out += (out.empty() ? "" : ", ") + f->result_type + " " + f->name + sig.substr(sig.find('(')) + " at line " +
           std::to_string(f->line);
  }
  return out;
}

}  // namespace

std::string GlslFunction::signature() const {
  std::string text = result_type + "(";
  for (size_t i = 0; i < params.size(); ++i) text += (i ? "," : "") + params[i].type;
  return text + ")";
}

std::vector<GlslFunction> read_glsl_functions(const ShaderSource& source) {
  std::lock_guard<std::mutex> lock(glslang_mutex());
  std::vector<GlslFunction> functions;
  std::string compute_log, fragment_log;
  // As a compute shader (what the gl backend runs), else as a fragment shader: a function that
  // takes derivatives (dFdx, fwidth) compiles only there, and gl-frag can run it.
  if (parse(source, EShLangCompute, functions, compute_log)) return functions;
  if (parse(source, EShLangFragment, functions, fragment_log)) return functions;
  // glslang's log ends with its summary ("ERROR: 1 compilation errors.  No code generated.").
  // The log's lines name the file and line (the user's, when the error is there).
  while (!compute_log.empty() && std::isspace(static_cast<unsigned char>(compute_log.back()))) compute_log.pop_back();
  throw ShaderError("the GLSL does not compile (read by glslang):\n" + compute_log);
}

const GlslFunction& select_glsl_function(const std::vector<GlslFunction>& functions, const std::string& name,
                                         const std::string& signature, const std::string& what,
                                         const std::string& file) {
  std::vector<const GlslFunction*> named, chosen;
  for (const auto& f : functions)
    if (f.name == name) named.push_back(&f);
  if (named.empty()) {
    // The functions of the file itself, not those of its includes (when it defines any).
    std::vector<const GlslFunction*> all, own;
    for (const auto& f : functions) all.push_back(&f);
    for (const auto& f : functions)
      if (f.file == file) own.push_back(&f);
    if (!own.empty()) all = own;
    throw std::invalid_argument(what + ": no function \"" + name + "\" is defined there" +
                                (all.empty() ? std::string(" (it defines none)") : " (it defines " + list(all) + ")"));
  }
  const std::string wanted = without_spaces(signature);
  for (const GlslFunction* f : named) {
    const std::string full = f->signature();
    const std::string params = full.substr(full.find('('));
    if (wanted.empty() || wanted == full || wanted == params) chosen.push_back(f);
  }
  if (chosen.empty())
    throw std::invalid_argument(what + ": no overload of \"" + name + "\" has the signature \"" + signature +
                                "\" (there are " + list(named) + ")");
  if (chosen.size() > 1)
    throw std::invalid_argument(
        what + ": \"" + name + "\" is overloaded (" + list(chosen) +
        "): choose one by its signature (--signature on the command line, signature= in Python), "
        "for example \"" +
        chosen.front()->signature() + "\"");
  const GlslFunction& f = *chosen.front();
  const std::string where = f.file + ":" + std::to_string(f.line);
  if (!f.result)
    throw std::invalid_argument(where + ": " + name + " returns " + f.result_type + " (" + f.refused_result +
                                "): criminowl compares results of float, int, uint, vecN, ivecN and uvecN");
  if (f.params.empty())
    throw std::invalid_argument(where + ": " + name + " takes no parameters: there is nothing to sample");
  for (const auto& p : f.params)
    if (!p.value)
      throw std::invalid_argument(where + ": parameter \"" + p.name + "\" of " + name + " (" + p.type + ") is " +
                                  p.refused +
                                  "; criminowl passes `in` parameters of float, int, uint, vecN, ivecN and uvecN");
  return f;
}

}  // namespace criminowl::harness
