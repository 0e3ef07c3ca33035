// libFuzzer's entry for the params target (tests/fuzz/params_entry.hpp; docs/fuzzing.md).
#include "tests/fuzz/params_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return criminowl::fuzz::fuzz_params(data, size);
}
