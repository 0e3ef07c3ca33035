// libFuzzer's entry for the environment target (tests/fuzz/environment_entry.hpp; docs/fuzzing.md).
#include "tests/fuzz/environment_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return criminowl::fuzz::fuzz_environment(data, size);
}
