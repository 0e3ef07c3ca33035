// OBJ sequences in and out (see obj_io.hpp for the rules).
#include "harness/io/obj_io.hpp"
#include "harness/io/limits.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/parse_number.hpp"

namespace criminowl::harness {

namespace fs = std::filesystem;

namespace {

// ---- the strict scan ----------------------------------------------------------------------------

// Statements that are valid OBJ but carry nothing criminowl uses (grouping, materials, smoothing,
// lines, points, free-form geometry).
constexpr std::array<std::string_view, 30> kIgnored = {
    "o",    "g",    "s",    "usemtl", "mtllib", "l",     "p",        "vp",       "cstype", "deg",
    "bmat", "step", "curv", "curv2",  "surf",   "parm",  "trim",     "hole",     "scrv",   "sp",
    "end",  "con",  "mg",   "ctech",  "stech",  "bevel", "c_interp", "d_interp", "lod",    "maplib"};
constexpr std::array<std::string_view, 5> kIgnoredMore = {"usemap", "shadow_obj", "trace_obj", "call", "csh"};

bool ignored(std::string_view keyword) {
  return std::find(kIgnored.begin(), kIgnored.end(), keyword) != kIgnored.end() ||
         std::find(kIgnoredMore.begin(), kIgnoredMore.end(), keyword) != kIgnoredMore.end();
}

// Blanks separate tokens; any other control character is part of a token (and so an error).
bool blank(char c) { return c == ' ' || c == '\t'; }

// "1 vertex", "4 vertices", "2 normals".
std::string counted(size_t count, std::string_view kind) {
  std::string text = std::to_string(count) + " " + std::string(kind);
  if (count != 1) text += kind == "vertex" ? "" : "s";
  if (count != 1 && kind == "vertex") text.replace(text.size() - 2, 2, "ices");
  return text;
}

// One corner of a face: indices from 0 into the positions, texture coordinates and normals
// (-1: not given).
struct Corner {
  long long v = -1, vt = -1, vn = -1;
};

struct Face {
  size_t first = 0, count = 0;  // into Scan::corners
  int line = 0;
};

// The largest positive index of one kind and where it was (line, column), checked against the
// count at the end (a positive index may name a vertex defined further down).
struct IndexBound {
  long long max = -1;
  int line = 0, column = 0;
};

struct Scan {
  std::vector<glm::vec3> positions, normals;
  size_t texcoords = 0;
  std::vector<Corner> corners;
  std::vector<Face> faces;
  std::vector<EyeFrame> eyes;
  IndexBound v_bound, vt_bound, vn_bound;
};

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  Scan run() {
    for (size_t begin = 0; begin <= text_.size();) {
      size_t end = text_.find('\n', begin);
      if (end == std::string_view::npos) end = text_.size();
      ++line_;
      line_text_ = text_.substr(begin, end - begin);
      statement(line_text_);
      begin = end + 1;
    }
    finish();
    return std::move(scan_);
  }

 private:
  // "<source>:<line>: <what>", for a problem of the whole line.
  [[noreturn]] void fail(const std::string& what) const {
    throw ObjError(source_ + ":" + std::to_string(line_) + ": " + what);
  }
  // "<source>:<line>:<column>: <what>", for a problem of one token (a view into the line).
  [[noreturn]] void fail_at(std::string_view token, const std::string& what) const { fail_at(column_of(token), what); }
  [[noreturn]] void fail_at(int column, const std::string& what) const {
    throw ObjError(source_ + ":" + std::to_string(line_) + ":" + std::to_string(column) + ": " + what);
  }
  int column_of(std::string_view token) const { return int(token.data() - line_text_.data()) + 1; }

  // Splits a line at blanks; a line whose first token starts with '#' is a comment. A '#' after a
  // statement is an error: OBJ has no end-of-line comments, and readers disagree about them
  // (tinyobjloader, for one, reads the '#' as part of the statement).
  void tokenize(std::string_view line) {
    tokens_.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && blank(line[i])) ++i;
      if (i >= line.size()) return;
      if (line[i] == '#') {
        if (tokens_.empty()) return;
        fail_at(line.substr(i, 1), "'#' after a statement: a comment must have a line of its own");
      }
      const size_t start = i;
      while (i < line.size() && !blank(line[i])) ++i;
      tokens_.push_back(line.substr(start, i - start));
    }
  }

  // A coordinate: a finite float (parse_number), or an error at the token.
  float number(std::string_view text, const char* expected) const {
    try {
      return parse_number<float>(text);
    } catch (const NumberError& e) {
      if (e.kind() == NumberError::Kind::not_a_number) fail_at(text, std::string(e.what()) + " (" + expected + ")");
      fail_at(text, std::string(e.what()) + ", expected a finite coordinate");
    }
  }

  glm::vec3 triple(size_t first, const char* expected) const {
    return {number(tokens_[first], expected), number(tokens_[first + 1], expected),
            number(tokens_[first + 2], expected)};
  }

  // An OBJ index (1-based, or negative: counting back from the `defined` items so far) as a
  // 0-based index; a positive one is checked against the final count in finish().
  long long index(std::string_view text, std::string_view corner, const char* kind, size_t defined, IndexBound& bound) {
    long long value = 0;
    try {
      value = parse_integer(text);
    } catch (const NumberError&) {
      fail_at(text, in_quotes(corner) + " is not a face corner: " + in_quotes(text) +
                        " is not an index (expected v, v/vt, " + "v//vn or v/vt/vn, each a nonzero integer)");
    }
    if (value == 0)
      fail_at(text, in_quotes(corner) + ": " + kind +
                        " index 0 is out of range (OBJ indices count from 1, negative ones " + "back from the last)");
    if (value < 0) {
      const long long resolved = static_cast<long long>(defined) + value;
      if (resolved < 0)
        fail_at(text, std::string(kind) + " index " + std::to_string(value) +
                          " is out of range: " + counted(defined, kind) + (defined == 1 ? " is" : " are") +
                          " defined before this line (negative indices count back from the last)");
      return resolved;
    }
    if (value - 1 > bound.max) bound = {value - 1, line_, column_of(text)};
    return value - 1;
  }

  Corner corner(std::string_view text) {
    std::array<std::string_view, 3> parts{};
    size_t count = 0;
    size_t start = 0;
    for (;;) {
      const size_t slash = text.find('/', start);
      if (count == parts.size())
        fail_at(text, in_quotes(text) + " is not a face corner: too many '/' (expected v, v/vt, v//vn or v/vt/vn)");
      parts[count++] = text.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
      if (slash == std::string_view::npos) break;
      start = slash + 1;
    }
    Corner c;
    c.v = index(parts[0], text, "vertex", scan_.positions.size(), scan_.v_bound);
    if (count >= 2 && (count == 2 || !parts[1].empty()))
      c.vt = index(parts[1], text, "texture coordinate", scan_.texcoords, scan_.vt_bound);
    if (count == 3) c.vn = index(parts[2], text, "normal", scan_.normals.size(), scan_.vn_bound);
    return c;
  }

  void eye_comment(std::string_view line) {
    // "# criminowl eye cx cy cz ax ay az ux uy uz radius"
    constexpr std::string_view kTag = "criminowl eye";
    const size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string_view::npos || line[hash] != '#') return;
    std::string_view rest = line.substr(hash + 1);
    rest.remove_prefix(std::min(rest.size(), rest.find_first_not_of(" \t")));
    if (rest.substr(0, kTag.size()) != kTag) return;
    rest.remove_prefix(kTag.size());
    if (!rest.empty() && !blank(rest.front())) return;  // "# criminowl eyes ..." is a plain comment
    tokenize(rest);  // the numbers after the tag (views into the text, which outlives them)
    const char* expected = "# criminowl eye takes cx cy cz ax ay az ux uy uz radius";
    if (tokens_.size() != 10)
      fail("# criminowl eye has " + std::to_string(tokens_.size()) + " numbers, expected 10 (cx cy cz ax ay az ux uy " +
           "uz radius)");
    EyeFrame eye;
    eye.centre = triple(0, expected);
    eye.axis = triple(3, expected);
    eye.up = triple(6, expected);
    eye.radius = number(tokens_[9], expected);
    if (!(eye.radius > 0))
      fail_at(tokens_[9], "# criminowl eye: radius " + format_float(eye.radius) + ", expected > 0");
    scan_.eyes.push_back(eye);
  }

  void statement(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    eye_comment(line);
    tokenize(line);
    if (tokens_.empty()) return;
    const std::string_view keyword = tokens_[0];
    const size_t args = tokens_.size() - 1;
    if (keyword == "v") {
      const char* expected = "v takes x y z, x y z w or x y z r g b";
      if (args != 3 && args != 4 && args != 6)
        fail("v has " + std::to_string(args) + " numbers, expected 3, 4 or 6 (x y z [w] or x y z r g b)");
      if (scan_.positions.size() >= limits::kObjVertices)
        fail("more than " + std::to_string(limits::kObjVertices) + " vertices (the OBJ vertex limit)");
      scan_.positions.push_back(triple(1, expected));
      for (size_t i = 4; i <= args; ++i) number(tokens_[i], expected);
    } else if (keyword == "vn") {
      if (args != 3) fail("vn has " + std::to_string(args) + " numbers, expected 3 (x y z)");
      if (scan_.normals.size() >= limits::kObjVertices)
        fail("more than " + std::to_string(limits::kObjVertices) + " normals (the OBJ vertex limit)");
      scan_.normals.push_back(triple(1, "vn takes x y z"));
    } else if (keyword == "vt") {
      if (args < 1 || args > 3) fail("vt has " + std::to_string(args) + " numbers, expected 1 to 3 (u [v [w]])");
      for (size_t i = 1; i <= args; ++i) number(tokens_[i], "vt takes u [v [w]]");
      ++scan_.texcoords;
    } else if (keyword == "f") {
      if (args < 3) fail("a face needs at least 3 corners, got " + std::to_string(args) + " (f v1 v2 v3 ...)");
      if (scan_.faces.size() >= limits::kObjFaces)
        fail("more than " + std::to_string(limits::kObjFaces) + " faces (the OBJ face limit)");
      if (scan_.corners.size() + args > 4 * limits::kObjFaces)
        fail("more than " + std::to_string(4 * limits::kObjFaces) + " face corners (the OBJ face limit, 4 per face)");
      Face face{scan_.corners.size(), args, line_};
      for (size_t i = 1; i <= args; ++i) scan_.corners.push_back(corner(tokens_[i]));
      scan_.faces.push_back(face);
    } else if (!ignored(keyword)) {
      fail_at(keyword, "unknown statement " + in_quotes(keyword) +
                           " (expected v, vn, vt, f, a grouping or material statement, or " + "a # comment)");
    }
  }

  void check_bound(const IndexBound& bound, const char* kind, size_t count) {
    if (bound.max < static_cast<long long>(count)) return;
    line_ = bound.line;
    fail_at(bound.column, std::string(kind) + " index " + std::to_string(bound.max + 1) +
                              " is out of range: the file has " + counted(count, kind));
  }

  void finish() {
    check_bound(scan_.v_bound, "vertex", scan_.positions.size());
    check_bound(scan_.vt_bound, "texture coordinate", scan_.texcoords);
    check_bound(scan_.vn_bound, "normal", scan_.normals.size());
    if (scan_.positions.empty()) throw ObjError(source_ + ": no vertices (an empty mesh), expected v lines and faces");
    if (scan_.faces.empty())
      throw ObjError(source_ + ": no faces (an empty mesh): " + std::to_string(scan_.positions.size()) +
                     " vertices but no f lines, expected triangles");
  }

  std::string_view text_;
  const std::string& source_;
  int line_ = 0;
  std::string_view line_text_;  // the current line
  std::vector<std::string_view> tokens_;
  Scan scan_;
};

// ---- normals ------------------------------------------------------------------------------------

// Each vertex's normal from the corners' vn (see obj_io.hpp); false when some corner has none.
bool normals_from_file(const Scan& scan, const std::vector<glm::uvec3>& triangles, std::vector<glm::vec3>& normals) {
  for (const auto& c : scan.corners)
    if (c.vn < 0) return false;
  const size_t n = scan.positions.size();
  std::vector<long long> first(n, -1);
  std::vector<bool> mixed(n, false);
  std::vector<glm::dvec3> sum(n, glm::dvec3(0));
  for (const auto& c : scan.corners) {
    const size_t v = size_t(c.v);
    const glm::dvec3 given(scan.normals[size_t(c.vn)]);
    const double len = glm::length(given);
    if (len > 0 && std::isfinite(len)) sum[v] += given / len;
    if (first[v] < 0)
      first[v] = c.vn;
    else if (first[v] != c.vn)
      mixed[v] = true;
  }
  std::vector<glm::vec3> computed;
  normals.assign(n, glm::vec3(0));
  for (size_t v = 0; v < n; ++v) {
    bool done = false;
    if (first[v] >= 0 && !mixed[v]) {
      const glm::vec3 given = scan.normals[size_t(first[v])];
      const double len2 = double(given.x) * given.x + double(given.y) * given.y + double(given.z) * given.z;
      if (std::fabs(len2 - 1) <= kUnitNormalSlack) {
        normals[v] = given;  // as written: a written unit normal reads back bit for bit
        done = true;
      }
    }
    if (!done && first[v] >= 0) {
      const double len = glm::length(sum[v]);
      if (len > 1e-12 && std::isfinite(len)) {
        normals[v] = glm::vec3(sum[v] / len);
        done = true;
      }
    }
    if (!done) {  // unused vertex, zero normals or normals that cancel: computed
      if (computed.empty()) computed = compute_normals(scan.positions, triangles);
      normals[v] = computed[v];
    }
  }
  return true;
}

// ---- wildcards ----------------------------------------------------------------------------------

bool has_wildcard(std::string_view text) { return text.find_first_of("*?[") != std::string_view::npos; }

// fnmatch-like: * any run, ? any one character, [abc] [a-z] [!a] a set.
bool wildcard_match(std::string_view pattern, std::string_view name) {
  size_t p = 0, n = 0, star_p = std::string_view::npos, star_n = 0;
  while (n < name.size()) {
    bool advanced = false;
    if (p < pattern.size()) {
      const char c = pattern[p];
      if (c == '*') {
        star_p = p++;
        star_n = n;
        continue;
      }
      if (c == '?') {
        ++p, ++n;
        advanced = true;
      } else if (c == '[') {
        size_t q = p + 1;
        const bool negate = q < pattern.size() && (pattern[q] == '!' || pattern[q] == '^');
        if (negate) ++q;
        bool matched = false, closed = false;
        for (bool first = true; q < pattern.size(); first = false) {
          if (pattern[q] == ']' && !first) {
            closed = true;
            break;
          }
          if (q + 2 < pattern.size() && pattern[q + 1] == '-' && pattern[q + 2] != ']') {
            matched |= pattern[q] <= name[n] && name[n] <= pattern[q + 2];
            q += 3;
          } else {
            matched |= pattern[q] == name[n];
            ++q;
          }
        }
        if (closed) {
          if (matched != negate) {
            p = q + 1, ++n;
            advanced = true;
          }
        } else if (name[n] == '[') {  // an unclosed '[' is itself
          ++p, ++n;
          advanced = true;
        }
      } else if (c == name[n]) {
        ++p, ++n;
        advanced = true;
      }
    }
    if (advanced) continue;
    if (star_p == std::string_view::npos) return false;
    p = star_p + 1;
    n = ++star_n;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string read_whole(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ObjError(path + ": is a directory, expected an OBJ file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ObjError("cannot open " + path + ": no such file or not readable");
  const std::streamoff size = in.tellg();
  if (size > std::streamoff(limits::kObjFileBytes))
    throw ObjError(path + ": " + std::to_string(size) + " bytes, more than the OBJ file limit of " +
                   std::to_string(limits::kObjFileBytes));
  in.seekg(0);
  std::string text(size > 0 ? size_t(size) : 0, '\0');
  if (size < 0 || !in.read(text.data(), std::streamsize(text.size()))) throw ObjError(path + ": read error");
  return text;
}

std::string obj_triple(const glm::uvec3& t) {
  return "(" + std::to_string(t.x + 1) + ", " + std::to_string(t.y + 1) + ", " + std::to_string(t.z + 1) + ")";
}

}  // namespace

// ---- reading ------------------------------------------------------------------------------------

ObjFrame parse_obj(std::string_view text, const std::string& source) {
  Scan scan = Scanner(text, source).run();
  ObjFrame frame;

  // Fan triangulation from the first corner (see obj_io.hpp).
  for (size_t f = 0; f < scan.faces.size(); ++f) {
    const Face& face = scan.faces[f];
    const auto v = [&](size_t k) { return static_cast<unsigned>(scan.corners[face.first + k].v); };
    for (size_t k = 1; k + 1 < face.count; ++k) {
      frame.triangles.emplace_back(v(0), v(k), v(k + 1));
      frame.triangle_lines.push_back(face.line);
    }
  }
  frame.normals_from_file = normals_from_file(scan, frame.triangles, frame.normals);
  if (!frame.normals_from_file) frame.normals = compute_normals(scan.positions, frame.triangles);
  frame.positions = std::move(scan.positions);
  frame.eyes = std::move(scan.eyes);
  return frame;
}

ObjFrame read_obj(const std::string& path) { return parse_obj(read_whole(path), path); }

bool natural_less(std::string_view a, std::string_view b) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      size_t i_end = i, j_end = j;
      while (i_end < a.size() && digit(a[i_end])) ++i_end;
      while (j_end < b.size() && digit(b[j_end])) ++j_end;
      // The values compare by their digits without leading zeros: length first, then text.
      std::string_view x = a.substr(i, i_end - i), y = b.substr(j, j_end - j);
      x.remove_prefix(std::min(x.find_first_not_of('0'), x.size()));
      y.remove_prefix(std::min(y.find_first_not_of('0'), y.size()));
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i_end, j = j_end;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i, ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return j < b.size();
  return a < b;
}

std::vector<std::string> expand_obj_paths(const std::vector<std::string>& arguments) {
  if (arguments.empty()) throw ObjError("no OBJ files given, expected files or a pattern like owl_*.obj");
  std::vector<std::string> files;
  for (const auto& argument : arguments) {
    const fs::path path(argument);
    const std::string name = path.filename().string();
    if (has_wildcard(path.parent_path().string()))
      throw ObjError(argument + ": wildcards are allowed in the file name only, not in the directory");
    if (!has_wildcard(name)) {
      std::error_code ec;
      if (fs::is_directory(path, ec))
        throw ObjError(argument + ": is a directory, expected an OBJ file or a pattern like " +
                       (path / "owl_*.obj").string());
      if (!fs::exists(path, ec)) throw ObjError("cannot open " + argument + ": no such file");
      files.push_back(argument);
      continue;
    }
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw ObjError(argument + ": no directory " + dir.string());
    std::vector<std::string> names;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string candidate = it->path().filename().string();
      if (wildcard_match(name, candidate) && !it->is_directory(ec)) names.push_back(candidate);
    }
    if (ec) throw ObjError(argument + ": cannot list " + dir.string() + ": " + ec.message());
    if (names.empty()) throw ObjError(argument + ": the pattern matches no file");
    std::sort(names.begin(), names.end(),
              [](const std::string& x, const std::string& y) { return natural_less(x, y); });
    for (const auto& n : names) files.push_back((path.parent_path() / n).string());
    if (files.size() > limits::kObjSequenceFiles)
      throw ObjError(argument + ": more than " + std::to_string(limits::kObjSequenceFiles) +
                     " files (the OBJ sequence limit)");
  }
  return files;
}

namespace {

// Checks a later frame against the first one's vertex count and triangles. Throws ObjError.
void check_same_topology(const ObjFrame& frame, const std::string& path, const ObjFrame& first,
                         const std::string& first_path) {
  if (frame.positions.size() != first.positions.size())
    throw ObjError(path + ": " + std::to_string(frame.positions.size()) + " vertices, expected " +
                   std::to_string(first.positions.size()) + " as in the first frame " + first_path +
                   " (every frame must share its vertices and triangles)");
  if (frame.triangles.size() != first.triangles.size())
    throw ObjError(path + ": " + std::to_string(frame.triangles.size()) + " triangles, expected " +
                   std::to_string(first.triangles.size()) + " as in the first frame " + first_path +
                   " (every frame must share its topology)");
  for (size_t t = 0; t < frame.triangles.size(); ++t) {
    if (frame.triangles[t] == first.triangles[t]) continue;
    throw ObjError(path + ":" + std::to_string(frame.triangle_lines[t]) + ": triangle " + std::to_string(t + 1) +
                   " is " + obj_triple(frame.triangles[t]) + ", expected " + obj_triple(first.triangles[t]) +
                   " as in the first frame " + first_path + " (every frame must share its topology)");
  }
}

}  // namespace

ObjSequence load_obj_sequence(const std::vector<std::string>& arguments, const ObjProgress& progress) {
  ObjSequence sequence;
  sequence.files = expand_obj_paths(arguments);
  const size_t count = sequence.files.size();
  const std::string& first_path = sequence.files.front();
  std::mutex progress_mutex;
  size_t done = 0;
  const auto report = [&](size_t k) {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, count, sequence.files[k]);
  };

  // The first frame sets the topology; the others are read by a few threads, each taking the next
  // file not yet taken, checking it against the first and keeping only its positions and normals.
  // Once a file fails, files after it are not started, and the error thrown is that of the first
  // file in the list that fails, whatever the threads did.
  const ObjFrame first = read_obj(first_path);
  report(0);
  std::vector<std::vector<glm::vec3>> positions(count), normals(count);
  std::vector<std::exception_ptr> failures(count);
  std::vector<char> computed(count, 0);
  std::atomic<size_t> next{1}, first_failure{count};
  const auto reader = [&] {
    for (size_t k; (k = next++) < count && k < first_failure;) {
      try {
        ObjFrame frame = read_obj(sequence.files[k]);
        check_same_topology(frame, sequence.files[k], first, first_path);
        positions[k] = std::move(frame.positions);
        normals[k] = std::move(frame.normals);
        computed[k] = !frame.normals_from_file;
        report(k);
      } catch (...) {
        failures[k] = std::current_exception();
        for (size_t seen = first_failure; k < seen && !first_failure.compare_exchange_weak(seen, k);) {
        }
      }
    }
  };
  const size_t workers = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, std::min<size_t>(8, count));
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(reader);
  reader();
  for (auto& thread : threads) thread.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);

  MorphMesh& mesh = sequence.mesh;
  mesh.triangles = first.triangles;
  mesh.eyes = first.eyes;
  positions[0] = first.positions;
  normals[0] = first.normals;
  computed[0] = !first.normals_from_file;
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  for (size_t k = 0; k < count; ++k) sequence.computed_normal_frames += computed[k] ? 1 : 0;
  const auto problem = mesh_problem(mesh);
  if (!problem.empty()) throw ObjError(first_path + ": " + problem);
  return sequence;
}

// ---- writing ------------------------------------------------------------------------------------

std::string sequence_file_name(const std::string& prefix, size_t index, size_t count) {
  std::string digits = std::to_string(index);
  size_t width = std::max<size_t>(4, std::to_string(count > 0 ? count - 1 : 0).size());
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return prefix + "_" + digits + ".obj";
}

std::vector<std::string> write_obj_sequence(const MorphMesh& mesh, const std::string& dir, const std::string& prefix,
                                            const ObjProgress& progress) {
  validate_mesh(mesh, "write_obj_sequence");
  if (prefix.empty() || prefix.find_first_of("/\\") != std::string::npos || has_wildcard(prefix))
    throw std::invalid_argument("write_obj_sequence: prefix " + in_quotes(prefix) +
                                ", expected a plain file name prefix like owl");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw std::runtime_error("cannot create directory " + dir + ": " + ec.message());

  const size_t count = mesh.target_count(), n = mesh.vertex_count();
  std::string faces;  // the same in every file
  for (const auto& t : mesh.triangles) {
    const std::string a = std::to_string(t.x + 1), b = std::to_string(t.y + 1), c = std::to_string(t.z + 1);
    faces += "f " + a + "//" + a + " " + b + "//" + b + " " + c + "//" + c + "\n";
  }
  std::string eyes;
  for (const auto& e : mesh.eyes) {
    eyes += "# criminowl eye";
    for (const float x :
         {e.centre.x, e.centre.y, e.centre.z, e.axis.x, e.axis.y, e.axis.z, e.up.x, e.up.y, e.up.z, e.radius})
      eyes += " " + format_float(x);
    eyes += "\n";
  }

  std::vector<std::string> paths;
  AtomicFileSet outputs;
  std::string text;
  for (size_t k = 0; k < count; ++k) {
    paths.push_back((fs::path(dir) / sequence_file_name(prefix, k, count)).string());
    text.clear();
    text += "# criminowl morph target " + std::to_string(k) + " of " + std::to_string(count) + " (target 0 is the " +
            "rest pose): " + std::to_string(n) + " vertices, " + std::to_string(mesh.triangles.size()) + " triangles\n";
    text += eyes;
    const std::pair<const char*, const std::vector<glm::vec3>*> blocks[] = {{"v ", &mesh.positions[k]},
                                                                            {"vn ", &mesh.normals[k]}};
    for (const auto& [keyword, values] : blocks) {
      for (const auto& p : *values) {
        text += keyword;
        text += format_float(p.x);
        text += ' ';
        text += format_float(p.y);
        text += ' ';
        text += format_float(p.z);
        text += '\n';
      }
    }
    text += faces;
    AtomicFile& file = outputs.add(paths.back());
    file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
    file.finish();  // closed now: a long sequence does not hold every file open
    if (progress) progress(k + 1, count, paths.back());
  }
  outputs.commit();
  return paths;
}

}  // namespace criminowl::harness
