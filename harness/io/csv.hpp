// criminowl harness: a small, strict CSV of numbers, read and written without losing a bit.
//
// Reading: a header row of column names, then rows of numbers, one field per column. Fields are
// trimmed of spaces and tabs, CRLF line ends are accepted, empty lines and lines starting with '#'
// are skipped, and there is no quoting (the fields are numbers). Every error is a CsvError that
// names the source, the physical line (1-based), the column and what was expected:
//   in.csv:7: column "fuzz": "abc" is not a number
//   in.csv:3: 4 fields, expected 5 (p.x,p.y,fuzz,gap,thickness)
//
// Numbers are read by parse_number (harness/io/parse_number.hpp: the C locale, the whole field,
// floats rounded once from the text), with "inf", "-inf" and "nan" as numbers too, and printed as
// the shortest text that reads back to the same bits.
//
// Writing: through AtomicFile (harness/io/atomic_file.hpp), so that a failed run never leaves a
// half-written file behind.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace criminowl::harness {

struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One field of a CSV file and where it is, for error messages.
struct CsvField {
  std::string_view source;  // the file path or "<stdin>"
  int line = 0;             // physical line, 1-based
  std::string_view column;  // the column's name in the header
  std::string_view text;    // the trimmed field
};

// The field as a double (parse_number<double>, non-finite values accepted); throws CsvError.
double parse_double(const CsvField& field);
// The float nearest to the field's text (parse_number<float>, non-finite values accepted); throws
// CsvError.
float parse_float(const CsvField& field);
// The field as an int32; throws CsvError unless it is an integer within int32.
int parse_int(const CsvField& field);
// The field as a uint32; throws CsvError unless it is an integer within [0, 2^32 - 1].
uint32_t parse_uint(const CsvField& field);

// A double (read from `where`) rounded to float (narrow_to_float); throws CsvError when it is
// finite but rounds past FLT_MAX.
float to_float(double value, const CsvField& where);
// A double (read from `where`) as an int32; throws CsvError unless integral and within int32.
int to_int(double value, const CsvField& where);

// The shortest text that reads back to exactly `value` ("0.1", "1e-45", "-0", "inf", "nan").
std::string format_float(float value);
std::string format_double(double value);

// "a,b,c": a CSV row, and the column lists in messages.
std::string join_fields(const std::vector<std::string>& fields);

// Reads a CSV row by row, so that each caller converts a field once, to the type it needs.
class CsvReader {
 public:
  // Reads up to the header row; throws CsvError when there is none or a name is empty.
  CsvReader(std::istream& in, std::string source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& columns() const { return columns_; }
  int header_line() const { return header_line_; }

  // Advances to the next data row; false at the end. Throws CsvError on a wrong field count or a
  // stream error.
  bool next();
  // The physical line of the current row.
  int line() const { return line_; }
  // A field of the current row, by column index.
  CsvField field(size_t column) const;

  // For each name in `expected`, its column index in this file. Throws CsvError naming an unknown,
  // duplicate or missing column and listing the expected ones.
  std::vector<size_t> require_columns(const std::vector<std::string>& expected) const;

 private:
  bool read_line();  // the next physical line into text_; false at the end
  [[noreturn]] void fail(int line, const std::string& what) const;

  std::istream& in_;
  std::string source_;
  std::vector<std::string> columns_;
  int header_line_ = 0;
  int line_ = 0;
  size_t rows_ = 0;
  std::string text_;
  std::vector<std::string_view> fields_;  // into text_
};

// A whole CSV of numbers in double.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // the physical line of each row
};
CsvTable read_csv(std::istream& in, const std::string& source);

}  // namespace criminowl::harness
