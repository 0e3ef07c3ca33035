#include "harness/core/half_glsl.hpp"

#include <cctype>
#include <string_view>

namespace criminowl::harness {

namespace {

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The float16_t spelling of a type name, or empty for any other identifier.
std::string half_type(std::string_view id) {
  if (id == "float") return "float16_t";
  if (id.size() == 4 && id.substr(0, 3) == "vec" && id[3] >= '2' && id[3] <= '4') return "f16" + std::string(id);
  if (id.size() >= 4 && id.substr(0, 3) == "mat" && id[3] >= '2' && id[3] <= '4') {
    if (id.size() == 4) return "f16" + std::string(id);
    if (id.size() == 6 && id[4] == 'x' && id[5] >= '2' && id[5] <= '4') return "f16" + std::string(id);
  }
  return {};
}

// The directives whose numbers and names are not arithmetic.
bool untouched_directive(std::string_view line) {
  size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line[i] != '#') return false;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string_view::npos) return false;
  for (std::string_view d : {"version", "extension", "line", "include", "pragma"})
    if (line.substr(i, d.size()) == d) return true;
  return false;
}

}  // namespace

std::string to_float16_glsl(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  const size_t n = text.size();
  size_t i = 0;
  bool line_start = true;
  while (i < n) {
    const char c = text[i];
    if (line_start) {
      line_start = false;
      const size_t end = text.find('\n', i);
      const std::string_view line(text.data() + i, (end == std::string::npos ? n : end) - i);
      if (untouched_directive(line)) {
        out += line;
        i += line.size();
        continue;
      }
    }
    if (c == '\n') {
      out += c;
      ++i;
      line_start = true;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {  // a line comment, to its end
      const size_t end = text.find('\n', i);
      const size_t stop = end == std::string::npos ? n : end;
      out.append(text, i, stop - i);
      i = stop;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '*') {  // a block comment, line breaks kept
      const size_t end = text.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? n : end + 2;
      out.append(text, i, stop - i);
      i = stop;
      continue;
    }
    if (identifier_start(c)) {
      size_t j = i;
      while (j < n && identifier_char(text[j])) ++j;
      const std::string_view id(text.data() + i, j - i);
      const std::string half = half_type(id);
      out += half.empty() ? std::string(id) : half;
      i = j;
      continue;
    }
    if (digit(c) || (c == '.' && i + 1 < n && digit(text[i + 1]))) {
      // A number: digits, a point, an exponent, then a suffix.
      size_t j = i;
      bool floating = false;
      if (c == '0' && j + 1 < n && (text[j + 1] == 'x' || text[j + 1] == 'X')) {  // hexadecimal: an integer
        j += 2;
        while (j < n && std::isxdigit(static_cast<unsigned char>(text[j]))) ++j;
      } else {
        while (j < n && digit(text[j])) ++j;
        if (j < n && text[j] == '.') {
          floating = true;
          ++j;
          while (j < n && digit(text[j])) ++j;
        }
        if (j < n && (text[j] == 'e' || text[j] == 'E')) {
          size_t k = j + 1;
          if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
          if (k < n && digit(text[k])) {
            floating = true;
            j = k;
            while (j < n && digit(text[j])) ++j;
          }
        }
      }
      out.append(text, i, j - i);
      size_t s = j;
      while (s < n && identifier_char(text[s])) ++s;
      const std::string_view suffix(text.data() + j, s - j);
      if (floating && (suffix.empty() || suffix == "f" || suffix == "F"))
        out += "hf";
      else
        out += suffix;
      i = s;
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

}  // namespace criminowl::harness
