// libFuzzer's entry for the cli target (tests/fuzz/cli_entry.hpp; docs/fuzzing.md).
#include "tests/fuzz/cli_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return criminowl::fuzz::fuzz_cli(data, size);
}
