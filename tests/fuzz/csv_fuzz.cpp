// libFuzzer's entry for the csv target (tests/fuzz/csv_entry.hpp; docs/fuzzing.md).
#include "tests/fuzz/csv_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return criminowl::fuzz::fuzz_csv(data, size);
}
