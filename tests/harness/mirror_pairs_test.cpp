// The two mirrors of the library stay one library: every GLSL file under glsl/criminowl/<topic>/
// (the owl's apart) has its C++ twin at include/criminowl/<topic>/<name>.hpp and the other way
// round; every function the GLSL declares is in the twin with the same name, the same parameter
// names in the same order and the matching types; the constants have the same names and values;
// the files follow lygia's naming (the function's exact name, the FNC_ guard); and the doc block
// is written once, in the GLSL, with the .hpp pointing to it (docs/design.md, "Layers").
// The sources are read from the tree (CRIMINOWL_SOURCE_DIR), parsed by a small scanner that knows
// only what the library's files use: top-level definitions `<type> <name>(<params>) {`, structs,
// `const`/`constexpr` constants, namespaces (C++), comments and preprocessor lines.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = CRIMINOWL_SOURCE_DIR;

// C++-only headers: no GLSL twin, on purpose.
const std::set<std::string> kCppOnly = {
    // EyeFrame: the data type of one carved eye (centre, axis, up, radius) that the owl mesh, the
    // tessellation pipeline and the tests share; the GLSL receives the same four fields as uniform
    // arrays (glsl/criminowl/owl/owl_eyes.glsl), not as a library type.
    "geometry/EyeFrame",
};

// Files that hold constants or a data layout rather than a function or a type: named by a
// lowerCamelCase noun (docs/design.md, "Layers").
const std::set<std::string> kDataFiles = {"math/constants", "ibl/iblConstants", "geometry/morphLayout"};

// The topics of the library proper; owl/ holds the owl's own twins, with their own layout.
const std::vector<std::string> kTopics = {"math", "pattern", "noise", "wood", "brdf", "ibl", "geometry", "color"};

struct Param {
  std::string type;  // canonical: no qualifiers, no spaces, no '&'
  std::string name;
};

struct Function {
  std::string ret;
  std::string name;
  std::vector<Param> params;
  int line = 0;
};

struct Constant {
  std::string name;
  std::string value;  // the initializer as written
  int line = 0;
};

struct Parsed {
  std::vector<Function> functions;
  std::map<std::string, std::vector<std::string>> structs;  // name -> member names in order
  std::vector<Constant> constants;
};

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string squeeze(const std::string& s) {  // whitespace runs to one space
  std::string out;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  return trim(out);
}

// Comments and preprocessor lines blanked out; newlines kept so that offsets map to lines.
std::string code_only(const std::string& text) {
  std::string out = text;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out.compare(i, 2, "/*") == 0) {
      const size_t end = out.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? out.size() : end + 2;
      for (size_t k = i; k < stop; ++k)
        if (out[k] != '\n') out[k] = ' ';
      i = stop - 1;
    } else if (out.compare(i, 2, "//") == 0) {
      for (; i < out.size() && out[i] != '\n'; ++i) out[i] = ' ';
    } else if (out[i] == '#' && (i == 0 || out.find_last_not_of(" \t", i - 1) == std::string::npos ||
                                 out[out.find_last_not_of(" \t", i - 1)] == '\n')) {
      // A directive, with its continuation lines.
      for (; i < out.size() && out[i] != '\n'; ++i) {
        if (out[i] == '\\' && i + 1 < out.size() && out[i + 1] == '\n') ++i;
        if (out[i] != '\n') out[i] = ' ';
      }
    }
  }
  return out;
}

// Splits at the commas outside <>, () and [].
std::vector<std::string> split_top(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '<' || c == '(' || c == '[') ++depth;
    if (c == '>' || c == ')' || c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!trim(cur).empty()) out.push_back(trim(cur));
  return out;
}

// A type with its qualifiers, references and spaces removed, and GLM's aliases spelled out, so
// that the C++ and the GLSL mapping of a type compare as strings.
std::string canonical_type(std::string type) {
  static const std::regex qualifiers(
      R"(\b(const|in|out|inout|highp|mediump|lowp|precise|inline|constexpr|static|CRIMINOWL_FORCE_INLINE)\b)");
  type = std::regex_replace(type, qualifiers, "");
  type.erase(std::remove_if(type.begin(), type.end(),
                            [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == '&'; }),
             type.end());
  static const std::regex vec(R"(glm::(u|i|d)?vec([234])\b)");
  std::smatch m;
  while (std::regex_search(type, m, vec)) {
    const std::string scalar = m[1] == "u" ? "uint32_t" : m[1] == "i" ? "int" : m[1] == "d" ? "double" : "float";
    type = m.prefix().str() + "glm::vec<" + m[2].str() + "," + scalar + ">" + m.suffix().str();
  }
  if (type == "unsigned" || type == "uint") type = "uint32_t";
  return type;
}

// The C++ types a GLSL type may be mirrored by: a float is T (or float, for data the GPU reads
// as it is, like WoodParams' colours), a vecN glm::vec<N, T> (or float).
std::set<std::string> cpp_types_for(const std::string& glsl) {
  static const std::regex vec(R"((u|i|b)?vec([234]))");
  std::smatch m;
  if (glsl == "float") return {"T", "float"};
  if (glsl == "uint") return {"uint32_t"};
  if (std::regex_match(glsl, m, vec)) {
    const std::string n = m[2];
    if (m[1] == "u") return {"glm::vec<" + n + ",uint32_t>"};
    if (m[1] == "i") return {"glm::vec<" + n + ",int>"};
    if (m[1] == "b") return {"glm::vec<" + n + ",bool>"};
    return {"glm::vec<" + n + ",T>", "glm::vec<" + n + ",float>"};
  }
  return {glsl};  // int, bool, void and the shared structs (WoodParams) keep their name
}

Param parse_param(const std::string& text) {
  static const std::regex param(R"(^(.*?)([A-Za-z_]\w*)\s*(\[[^\]]*\])?$)");
  std::smatch m;
  const std::string t = trim(text);
  if (!std::regex_match(t, m, param)) return {canonical_type(t), ""};
  return {canonical_type(m[1]), m[2]};
}

int line_of(const std::string& text, size_t offset) {
  return 1 + int(std::count(text.begin(), text.begin() + long(offset), '\n'));
}

// Member names of a struct body, in order.
std::vector<std::string> struct_members(const std::string& body) {
  static const std::regex member(R"(([A-Za-z_]\w*)\s*(?:\[[^\]]*\])?\s*(?:=[^;]*|\{[^;]*\})?;)");
  std::vector<std::string> names;
  std::string flat = body;
  for (auto it = std::sregex_iterator(flat.begin(), flat.end(), member); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

// The top-level definitions of a GLSL file or of a C++ header (whose namespaces are looked into).
// Per line (0-based), whether it lies in a `#ifdef CRIMINOWL_HALF` branch (up to its #else or
// #endif): the library's float16_t constants, which the mirror names k<Name>Half.
std::vector<bool> half_branch_lines(const std::string& source) {
  std::vector<bool> lines;
  bool inside = false;
  size_t start = 0;
  while (start <= source.size()) {
    const size_t end = std::min(source.find('\n', start), source.size());
    const std::string line = trim(source.substr(start, end - start));
    if (line.rfind("#ifdef CRIMINOWL_HALF", 0) == 0) {
      inside = true;
    } else if (inside && (line.rfind("#else", 0) == 0 || line.rfind("#endif", 0) == 0)) {
      inside = false;
    }
    lines.push_back(inside);
    start = end + 1;
  }
  return lines;
}

Parsed parse(const std::string& source, bool cpp) {
  const std::string code = code_only(source);
  const std::vector<bool> half_lines = half_branch_lines(source);
  static const std::regex templ(R"(^template\s*<[^{};]*?>\s*)");
  static const std::regex strct(R"(^(?:struct|class)\s+(?:alignas\s*\([^)]*\)\s*)?([A-Za-z_]\w*)\s*(?::[^{]*)?$)");
  static const std::regex nspace(R"(^(?:inline\s+)?namespace(\s+[\w:]+)?$)");
  static const std::regex constant(
      R"(^(?:static\s+|inline\s+)*(?:const|constexpr)\s+(?:inline\s+)?[\w:<>, ]+?\s+(k\w*)\s*=\s*([\s\S]+)$)");
  static const std::regex keyword(R"(^(if|for|while|switch|return|else|do|catch)\b)");
  Parsed out;
  int depth = 0;                // brace depth, namespaces included
  std::vector<int> namespaces;  // the depths at which a namespace opened
  size_t head_start = 0;
  std::string open_struct;
  size_t struct_body = 0;
  int struct_depth = -1;
  for (size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (c != '{' && c != '}' && c != ';') continue;
    const int level = depth - int(namespaces.size());
    std::string head = squeeze(code.substr(head_start, i - head_start));
    head = std::regex_replace(head, templ, "");
    if (c == '{') {
      if (cpp && level == 0 && std::regex_match(head, nspace)) {
        namespaces.push_back(depth);
      } else if (level == 0) {
        std::smatch m;
        if (std::regex_match(head, m, strct)) {
          open_struct = m[1];
          struct_body = i + 1;
          struct_depth = depth;
        } else if (!head.empty() && head.back() == ')' && !std::regex_search(head, keyword)) {
          // <ret> <name>(<params>): the parameters are the last balanced parentheses.
          int paren = 0;
          size_t open = head.size() - 1;
          for (size_t k = head.size(); k-- > 0;) {
            if (head[k] == ')') ++paren;
            if (head[k] == '(' && --paren == 0) {
              open = k;
              break;
            }
          }
          const std::string before = trim(head.substr(0, open));
          static const std::regex name_at_end(R"(^(.*?)\s*\b([A-Za-z_]\w*)$)");
          std::smatch n;
          if (std::regex_match(before, n, name_at_end) && !trim(n[1]).empty()) {
            Function f;
            f.ret = canonical_type(n[1]);
            f.name = n[2];
            for (const auto& p : split_top(head.substr(open + 1, head.size() - open - 2)))
              f.params.push_back(parse_param(p));
            if (f.params.size() == 1 && f.params[0].type == "void" && f.params[0].name.empty()) f.params.clear();
            f.line = line_of(code, head_start + code.substr(head_start).find_first_not_of(" \t\r\n"));
            out.functions.push_back(f);
          }
        }
      }
      ++depth;
    } else if (c == '}') {
      --depth;
      if (!namespaces.empty() && namespaces.back() == depth) namespaces.pop_back();
      if (depth == struct_depth && !open_struct.empty()) {
        out.structs[open_struct] = struct_members(code.substr(struct_body, i - struct_body));
        open_struct.clear();
        struct_depth = -1;
      }
    } else if (c == ';' && level == 0) {
      std::smatch m;
      if (std::regex_match(head, m, constant)) {
        const size_t at = head_start + code.substr(head_start).find_first_not_of(" \t\r\n");
        const int line = line_of(code, at);
        // A GLSL constant of the float16_t branch is the C++'s k<Name>Half.
        const bool half = !cpp && line <= int(half_lines.size()) && half_lines[size_t(line - 1)];
        out.constants.push_back({std::string(m[1]) + (half ? "Half" : ""), trim(m[2]), line});
      }
    }
    head_start = i + 1;
  }
  return out;
}

std::string signature(const Function& f) {
  std::string s = f.name + "(";
  for (size_t i = 0; i < f.params.size(); ++i) s += (i ? ", " : "") + f.params[i].type + " " + f.params[i].name;
  return s + ")";
}

// A numeric literal's value (suffixes f and u dropped), or nothing when it is an expression.
bool literal_value(std::string text, double& value) {
  text = trim(text);
  static const std::regex literal(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?[fFuU]?$)");
  if (!std::regex_match(text, literal)) return false;
  value = std::strtod(text.c_str(), nullptr);
  return true;
}

// What differs between a GLSL file and its C++ twin: every GLSL function with the same name,
// parameter names and types; every struct with the same members; every constant with the same
// name (a vecN constant may be N scalar constants kNameX, kNameY, ...) and, for literals, the same
// float value. C++-only extras are allowed.
std::vector<std::string> compare_pair(const std::string& glsl_name, const std::string& glsl_text,
                                      const std::string& cpp_name, const std::string& cpp_text) {
  const Parsed g = parse(glsl_text, false);
  const Parsed c = parse(cpp_text, true);
  std::vector<std::string> problems;
  for (const auto& f : g.functions) {
    const std::string where = glsl_name + ":" + std::to_string(f.line) + ": " + signature(f) + ": ";
    std::vector<const Function*> same_name;
    for (const auto& cf : c.functions)
      if (cf.name == f.name) same_name.push_back(&cf);
    if (same_name.empty()) {
      problems.push_back(where + cpp_name + " has no " + f.name);
      continue;
    }
    const Function* twin = nullptr;
    for (const Function* cf : same_name) {
      if (cf->params.size() != f.params.size()) continue;
      bool names = true;
      for (size_t i = 0; i < f.params.size(); ++i) names = names && cf->params[i].name == f.params[i].name;
      if (names) twin = cf;
    }
    if (!twin) {
      std::string found;
      for (const Function* cf : same_name) found += (found.empty() ? "" : "; ") + signature(*cf);
      problems.push_back(where + cpp_name + " has " + found + " (expected the same parameter names in the same order)");
      continue;
    }
    const auto ret_ok = cpp_types_for(f.ret);
    if (!ret_ok.count(twin->ret))
      problems.push_back(where + cpp_name + ":" + std::to_string(twin->line) + " returns " + twin->ret + ", expected " +
                         *ret_ok.begin());
    for (size_t i = 0; i < f.params.size(); ++i) {
      const auto ok = cpp_types_for(f.params[i].type);
      if (!ok.count(twin->params[i].type))
        problems.push_back(where + cpp_name + ":" + std::to_string(twin->line) + " takes " + twin->params[i].name +
                           " as " + twin->params[i].type + ", expected " + *ok.begin());
    }
  }
  for (const auto& [name, members] : g.structs) {
    const auto it = c.structs.find(name);
    if (it == c.structs.end())
      problems.push_back(glsl_name + ": struct " + name + ": " + cpp_name + " has no struct " + name);
    else if (it->second != members)
      problems.push_back(glsl_name + ": struct " + name + ": " + cpp_name + " has other members or another order");
  }
  for (const auto& k : g.constants) {
    const std::string where = glsl_name + ":" + std::to_string(k.line) + ": " + k.name + ": ";
    const Constant* twin = nullptr;
    int components = 0;
    for (const auto& ck : c.constants) {
      if (ck.name == k.name) twin = &ck;
      for (const char* axis : {"X", "Y", "Z", "W"})
        if (ck.name == k.name + axis) ++components;
    }
    if (!twin && components == 0) {
      problems.push_back(where + cpp_name + " has no " + k.name);
      continue;
    }
    double gv = 0, cv = 0;
    if (twin && literal_value(k.value, gv) && literal_value(twin->value, cv) && float(gv) != float(cv))
      problems.push_back(where + k.value + " here, " + twin->value + " in " + cpp_name + ":" +
                         std::to_string(twin->line));
  }
  return problems;
}

struct LibraryFile {
  std::string id;  // "<topic>/<name>"
  fs::path glsl, hpp;
};

// The <topic>/<name> of every library file of `root` with `extension`.
std::set<std::string> ids_under(const fs::path& root, const std::string& extension) {
  std::set<std::string> ids;
  for (const auto& topic : kTopics) {
    if (!fs::is_directory(root / topic)) continue;
    for (const auto& entry : fs::directory_iterator(root / topic))
      if (entry.is_regular_file() && entry.path().extension() == extension)
        ids.insert(topic + "/" + entry.path().stem().string());
  }
  return ids;
}

std::vector<LibraryFile> pairs() {
  std::vector<LibraryFile> out;
  for (const auto& id : ids_under(kSource / "glsl/criminowl", ".glsl")) {
    const fs::path hpp = kSource / "include/criminowl" / (id + ".hpp");
    if (fs::exists(hpp)) out.push_back({id, kSource / "glsl/criminowl" / (id + ".glsl"), hpp});
  }
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The text of a doc-block field ("use:", "name:") of a GLSL file's leading /* */ block.
std::string doc_field(const std::string& glsl, const std::string& field) {
  const size_t end = glsl.find("*/");
  if (glsl.compare(0, 2, "/*") != 0 || end == std::string::npos) return "";
  const std::string block = glsl.substr(0, end);
  const std::regex start("\n" + field + ":([^\n]*(\n  [^\n]*|\n     [^\n]*)*)");
  std::smatch m;
  return std::regex_search(block, m, start) ? squeeze(m[1]) : "";
}

// The comment lines a header starts with, before its first line of code.
std::string leading_comments(const std::string& hpp) {
  std::string out;
  std::istringstream in(hpp);
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, 2, "//") != 0) break;
    out += line + "\n";
  }
  return out;
}

std::set<std::string> called_names(const std::string& text) {
  static const std::regex call(R"(([A-Za-z_]\w*)(?:<T>)?\()");
  std::set<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), call); it != std::sregex_iterator(); ++it)
    names.insert((*it)[1]);
  return names;
}

}  // namespace

TEST_CASE("mirror pairs: the scanner finds a broken pair", "[harness][pairs]") {
  const std::string glsl =
      "/* doc */\n#ifndef FNC_F\n#define FNC_F\nconst float kLimit = 0.5;\nstruct S { vec4 a; float b; };\n"
      "float f(vec3 p, float a, float b) {\n  if (a > b) { return a; }\n  return b;\n}\n#endif\n";
  const std::string good =
      "#pragma once\nnamespace criminowl {\nconstexpr float kLimit = 0.5f;\nstruct alignas(16) S { glm::vec4 a; float "
      "b = 0; };\n"
      "template <class T>\nT f(glm::vec<3, T> p, T a, T b) {\n  return a > b ? a : b;\n}\n}  // namespace criminowl\n";
  CHECK(compare_pair("f.glsl", glsl, "f.hpp", good).empty());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string broken = good;
    broken.replace(broken.find(from), from.size(), to);
    return compare_pair("f.glsl", glsl, "f.hpp", broken);
  };
  // Swapped parameters, a missing one, another type, another return type, a renamed function, a
  // changed or missing constant, a struct member renamed.
  CHECK(with("T a, T b", "T b, T a").size() == 1);
  CHECK(with("T a, T b", "T a").size() == 1);
  CHECK(with("glm::vec<3, T> p", "glm::vec<2, T> p").size() == 1);
  CHECK(with("T f(", "int f(").size() == 1);
  CHECK(with("T f(", "T g(").size() == 1);
  CHECK(with("0.5f", "0.25f").size() == 1);
  CHECK(with("kLimit", "kBound").size() == 1);
  CHECK(with("float b = 0", "float c = 0").size() == 1);
}

TEST_CASE("mirror pairs: every GLSL library file has its .hpp at the same <topic>/<name> and the other way round",
          "[harness][pairs]") {
  const auto glsl = ids_under(kSource / "glsl/criminowl", ".glsl");
  const auto hpp = ids_under(kSource / "include/criminowl", ".hpp");
  REQUIRE(glsl.size() >= 40);
  for (const auto& id : glsl) {
    INFO("glsl/criminowl/" << id << ".glsl: expected include/criminowl/" << id << ".hpp");
    CHECK(hpp.count(id) == 1);
  }
  for (const auto& id : hpp) {
    if (kCppOnly.count(id)) continue;
    INFO("include/criminowl/" << id << ".hpp: expected glsl/criminowl/" << id
                              << ".glsl (or an entry in kCppOnly saying why it has none)");
    CHECK(glsl.count(id) == 1);
  }
  for (const auto& id : kCppOnly) {
    INFO("kCppOnly names " << id << ": expected include/criminowl/" << id << ".hpp and no GLSL twin");
    CHECK(hpp.count(id) == 1);
    CHECK(glsl.count(id) == 0);
  }
}

TEST_CASE("mirror pairs: every GLSL function, struct and constant is in the .hpp with the same names",
          "[harness][pairs]") {
  const auto files = pairs();
  REQUIRE(files.size() >= 40);
  size_t functions = 0;
  for (const auto& file : files) {
    const std::string g = read(file.glsl), c = read(file.hpp);
    functions += parse(g, false).functions.size();
    for (const auto& problem :
         compare_pair("glsl/criminowl/" + file.id + ".glsl", g, "include/criminowl/" + file.id + ".hpp", c))
      FAIL_CHECK(problem);
  }
  // The scanner saw the library (77 GLSL functions), not an empty parse.
  CHECK(functions >= 70);
}

TEST_CASE("mirror pairs: a file is named after its function or type, exactly, with lygia's FNC_ guard",
          "[harness][pairs]") {
  for (const auto& file : pairs()) {
    const std::string g = read(file.glsl);
    const std::string name = file.id.substr(file.id.find('/') + 1);
    const Parsed parsed = parse(g, false);
    bool declared = kDataFiles.count(file.id) > 0 || parsed.structs.count(name) > 0;
    for (const auto& f : parsed.functions) declared = declared || f.name == name;
    INFO("glsl/criminowl/" << file.id << ".glsl");
    CHECK(declared);  // the name of a function or a struct it declares, case included (or a data file)
    CHECK(g.find("#ifndef FNC_" + upper(name) + "\n#define FNC_" + upper(name) + "\n") != std::string::npos);
    const std::string doc_name = doc_field(g, "name");
    CHECK(doc_name.substr(0, doc_name.find(',')) == name);  // the doc block's name: starts with it
  }
  // Tests follow: tests/<topic>/<name>_test.cpp with the library's spelling.
  const auto glsl = ids_under(kSource / "glsl/criminowl", ".glsl");
  std::map<std::string, std::string> by_lower;
  for (const auto& id : glsl) by_lower[lower(id)] = id;
  for (const auto& topic : kTopics)
    for (const auto& entry : fs::directory_iterator(kSource / "tests" / topic)) {
      const std::string file = entry.path().filename().string();
      if (file.size() < 9 || file.compare(file.size() - 9, 9, "_test.cpp") != 0) continue;
      const std::string id = topic + "/" + file.substr(0, file.size() - 9);
      const auto it = by_lower.find(lower(id));
      if (it == by_lower.end()) continue;  // a test of several functions (pipeline_test.cpp ...)
      INFO("tests/" << id << "_test.cpp: expected tests/" << it->second << "_test.cpp");
      CHECK(id == it->second);
    }
}

TEST_CASE("mirror pairs: the doc block is written once, in the GLSL; the .hpp points to it with its own use line",
          "[harness][pairs]") {
  for (const auto& file : pairs()) {
    const std::string g = read(file.glsl), c = read(file.hpp);
    const std::string header = leading_comments(c);
    INFO("include/criminowl/" << file.id << ".hpp, glsl/criminowl/" << file.id << ".glsl");
    CHECK(header.find("// GLSL and doc block: glsl/criminowl/" + file.id + ".glsl\n") != std::string::npos);
    CHECK(c.find("\ndescription:") == std::string::npos);  // no copy of the GLSL's doc block
    CHECK(c.find("\nguards:") == std::string::npos);
    CHECK(c.find("\ntolerance:") == std::string::npos);
    CHECK(!doc_field(g, "description").empty());
    const std::string glsl_use = doc_field(g, "use");
    CHECK(!glsl_use.empty());
    const size_t use = header.find("// use:");
    REQUIRE(use != std::string::npos);
    // The functions the GLSL's use: names are declared there, and the .hpp's use: names them all.
    std::set<std::string> declared;
    for (const auto& f : parse(g, false).functions) declared.insert(f.name);
    const auto cpp_use = called_names(header.substr(use));
    for (const auto& name : called_names(glsl_use)) {
      INFO("use: names " << name);
      CHECK(declared.count(name) == 1);
      CHECK(cpp_use.count(name) == 1);
    }
  }
}
