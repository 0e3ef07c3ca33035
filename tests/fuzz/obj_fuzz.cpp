// libFuzzer's entry for the obj target (tests/fuzz/obj_entry.hpp; docs/fuzzing.md).
#include "tests/fuzz/obj_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return criminowl::fuzz::fuzz_obj(data, size);
}
