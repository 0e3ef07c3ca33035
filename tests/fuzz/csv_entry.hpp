// Fuzz target csv: the CSV reader as the CLI reads `eval --in` and `check --expected`
// (harness/cli/commands.cpp, read_samples: CsvReader, require_columns, then parse_float,
// parse_int or parse_uint per input column and parse_double per expected output), and read_csv.
//
// Input: one byte choosing the columns the "function" takes (kSchemas), then the CSV text.
// Documented errors: CsvError, naming the source.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "harness/io/csv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

namespace csv_detail {

enum class Kind { Float, Int, Uint, Expected };
struct Column {
  const char* name;
  Kind kind;
};

// Column sets like the registry's: inputs of each kind, then the expected outputs of --expected.
inline const std::vector<std::vector<Column>>& schemas() {
  static const std::vector<std::vector<Column>> all = {
      {{"x", Kind::Float}},  // eval, one input
      {{"p.x", Kind::Float}, {"p.y", Kind::Float}, {"octaves", Kind::Int}, {"out", Kind::Expected}},
      {{"seed", Kind::Uint}, {"n", Kind::Int}, {"out.x", Kind::Expected}, {"out.y", Kind::Expected}},
  };
  return all;
}

constexpr const char* kSource = "fuzz.csv";

// read_samples' loop: each input field to its shader type, each expected one to double.
inline void read_samples(const std::string& text, const std::vector<Column>& schema) {
  std::istringstream in(text);
  harness::CsvReader reader(in, kSource);
  std::vector<std::string> names;
  for (const auto& c : schema) names.emplace_back(c.name);
  const auto index = reader.require_columns(names);
  require(index.size() == schema.size(), "require_columns returned a wrong count");
  size_t rows = 0;
  while (reader.next()) {
    ++rows;
    require(reader.line() > reader.header_line(), "a row before its header");
    for (size_t c = 0; c < schema.size(); ++c) {
      const auto field = reader.field(index[c]);
      switch (schema[c].kind) {
        case Kind::Float: (void)harness::parse_float(field); break;
        case Kind::Int: (void)harness::parse_int(field); break;
        case Kind::Uint: (void)harness::parse_uint(field); break;
        case Kind::Expected: (void)harness::parse_double(field); break;
      }
    }
  }
}

inline void read_table(const std::string& text) {
  std::istringstream in(text);
  const harness::CsvTable table = harness::read_csv(in, kSource);
  require(table.rows.size() == table.lines.size(), "read_csv: a line per row");
  for (const auto& row : table.rows) require(row.size() == table.columns.size(), "read_csv: a value per column");
}

}  // namespace csv_detail

inline int fuzz_csv(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const auto& schema = csv_detail::schemas()[data[0] % csv_detail::schemas().size()];
  const std::string text(as_text(data + 1, size - 1));
  for (const bool samples : {true, false}) {
    try {
      if (samples)
        csv_detail::read_samples(text, schema);
      else
        csv_detail::read_table(text);
    } catch (const harness::CsvError& e) {
      require_names(e.what(), csv_detail::kSource);
    }
  }
  return 0;
}

}  // namespace criminowl::fuzz
