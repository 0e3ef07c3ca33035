#include "harness/io/csv.hpp"

#include "harness/io/limits.hpp"
#include "harness/io/parse_number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>

namespace criminowl::harness {

namespace {

std::string location(const CsvField& field) {
  return std::string(field.source) + ":" + std::to_string(field.line) + ": column \"" + std::string(field.column) +
         "\": ";
}

[[noreturn]] void fail_field(const CsvField& field, const std::string& what) { throw CsvError(location(field) + what); }

// A field read by parse_number, its errors placed at the field.
template <class Read>
auto read_field(const CsvField& field, Read read) {
  if (field.text.empty()) fail_field(field, "empty field, expected a number");
  try {
    return read(field.text);
  } catch (const NumberError& e) {
    fail_field(field, e.what());
  }
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

template <class T>
std::string shortest(T value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  // 64 characters hold any float or double in shortest form ("-2.2250738585072014e-308" is 24).
  (void)ec;
  return std::string(buffer, ptr);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (;;) {
    const auto comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

bool skipped(std::string_view line) {
  const auto text = trim(line);
  return text.empty() || text.front() == '#';
}

}  // namespace

double parse_double(const CsvField& field) {
  return read_field(field, [](std::string_view text) { return parse_number<double>(text, NonFinite::accept); });
}

float parse_float(const CsvField& field) {
  return read_field(field, [](std::string_view text) { return parse_number<float>(text, NonFinite::accept); });
}

int parse_int(const CsvField& field) { return to_int(parse_double(field), field); }

uint32_t parse_uint(const CsvField& field) {
  const double value = parse_double(field);
  if (!std::isfinite(value) || value != std::trunc(value))
    fail_field(field, in_quotes(field.text) + " is not an integer");
  if (value < 0 || value > double(std::numeric_limits<uint32_t>::max()))
    fail_field(field, std::string(field.text) + " is out of uint range (32 bits)");
  return static_cast<uint32_t>(value);
}

float to_float(double value, const CsvField& where) {
  try {
    return narrow_to_float(value, where.text);
  } catch (const NumberError& e) {
    fail_field(where, e.what());
  }
}

int to_int(double value, const CsvField& where) {
  if (!std::isfinite(value) || value != std::trunc(value))
    fail_field(where, in_quotes(where.text) + " is not an integer");
  if (value < double(std::numeric_limits<int32_t>::min()) || value > double(std::numeric_limits<int32_t>::max()))
    fail_field(where, std::string(where.text) + " is out of int range (32 bits)");
  return static_cast<int>(value);
}

std::string format_float(float value) { return shortest(value); }
std::string format_double(double value) { return shortest(value); }

std::string join_fields(const std::vector<std::string>& fields) {
  std::string out;
  for (const auto& field : fields) {
    if (!out.empty()) out += ',';
    out += field;
  }
  return out;
}

// ---- CsvReader -------------------------------------------------------------------------------------

CsvReader::CsvReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {
  do {
    if (!read_line()) {
      if (in_.bad()) fail(line_, "read error");
      throw CsvError(source_ + ": empty, expected a header row of column names");
    }
  } while (skipped(text_));
  header_line_ = line_;
  const auto names = split(text_);
  if (names.size() > limits::kCsvColumns)
    fail(line_, std::to_string(names.size()) + " columns, more than " + std::to_string(limits::kCsvColumns) +
                    " (the CSV column limit)");
  for (const auto name : names) {
    if (name.empty()) fail(line_, "column " + std::to_string(columns_.size() + 1) + " has no name");
    columns_.emplace_back(name);
  }
}

bool CsvReader::read_line() {
  // std::getline would hold a whole 1 GB line before it could be refused: the line is taken from
  // the stream buffer a character at a time and refused as soon as it passes the limit.
  text_.clear();
  std::streambuf* buffer = in_.rdbuf();
  int c = buffer ? buffer->sbumpc() : std::char_traits<char>::eof();
  if (c == std::char_traits<char>::eof()) {
    in_.setstate(std::ios::eofbit);
    return false;
  }
  while (c != std::char_traits<char>::eof() && c != '\n') {
    if (text_.size() >= limits::kCsvLineBytes)
      fail(line_ + 1,
           "the line is longer than " + std::to_string(limits::kCsvLineBytes) + " bytes (the CSV line limit)");
    text_.push_back(char(c));
    c = buffer->sbumpc();
  }
  if (c == std::char_traits<char>::eof()) in_.setstate(std::ios::eofbit);
  if (line_ == std::numeric_limits<int>::max())
    fail(line_, "more than " + std::to_string(line_) + " lines, comments and blank lines included (the CSV limit)");
  ++line_;
  if (!text_.empty() && text_.back() == '\r') text_.pop_back();
  // Editors on Windows start UTF-8 files with a byte order mark.
  if (line_ == 1 && text_.rfind("\xEF\xBB\xBF", 0) == 0) text_.erase(0, 3);
  return true;
}

bool CsvReader::next() {
  do {
    if (!read_line()) {
      if (in_.bad()) fail(line_, "read error");
      fields_.clear();
      return false;
    }
  } while (skipped(text_));
  if (++rows_ > limits::kCsvRows)
    fail(line_, "more than " + std::to_string(limits::kCsvRows) + " rows (the CSV row limit): split the file");
  fields_ = split(text_);
  if (fields_.size() != columns_.size())
    fail(line_, std::to_string(fields_.size()) + (fields_.size() == 1 ? " field" : " fields") + ", expected " +
                    std::to_string(columns_.size()) + " (" + join_fields(columns_) + ")");
  return true;
}

CsvField CsvReader::field(size_t column) const { return {source_, line_, columns_.at(column), fields_.at(column)}; }

std::vector<size_t> CsvReader::require_columns(const std::vector<std::string>& expected) const {
  constexpr size_t absent = std::numeric_limits<size_t>::max();
  const std::string expected_list = ", expected " + join_fields(expected);
  std::vector<size_t> index(expected.size(), absent);
  for (size_t c = 0; c < columns_.size(); ++c) {
    const auto it = std::find(expected.begin(), expected.end(), columns_[c]);
    if (it == expected.end()) fail(header_line_, "unknown column " + in_quotes(columns_[c]) + expected_list);
    auto& slot = index[size_t(it - expected.begin())];
    if (slot != absent)
      fail(header_line_, "column " + in_quotes(columns_[c]) + " appears twice (columns " + std::to_string(slot + 1) +
                             " and " + std::to_string(c + 1) + ")" + expected_list);
    slot = c;
  }
  for (size_t e = 0; e < expected.size(); ++e)
    if (index[e] == absent) fail(header_line_, "missing column " + in_quotes(expected[e]) + expected_list);
  return index;
}

void CsvReader::fail(int line, const std::string& what) const {
  throw CsvError(source_ + ":" + std::to_string(line) + ": " + what);
}

CsvTable read_csv(std::istream& in, const std::string& source) {
  CsvReader reader(in, source);
  CsvTable table;
  table.columns = reader.columns();
  while (reader.next()) {
    std::vector<double> row(table.columns.size());
    for (size_t c = 0; c < row.size(); ++c) row[c] = parse_double(reader.field(c));
    table.rows.push_back(std::move(row));
    table.lines.push_back(reader.line());
  }
  return table;
}

}  // namespace criminowl::harness
