// criminowl CLI: the number formats the commands print.
#pragma once

#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>

namespace criminowl::cli {

// value with `digits` digits after the point.
inline std::string fixed(double value, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

// bytes as "12.34 MiB".
inline std::string mib(size_t bytes) { return fixed(double(bytes) / (1024.0 * 1024.0), 2) + " MiB"; }

}  // namespace criminowl::cli
