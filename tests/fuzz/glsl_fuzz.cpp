// libFuzzer's entry for the glsl target (tests/fuzz/glsl_entry.hpp; docs/fuzzing.md).
#include <cstdlib>

#include "tests/fuzz/glsl_entry.hpp"

// The fuzz binary is not beside a share/criminowl/glsl: it finds the GLSL library of its source
// tree (CRIMINOWL_FUZZ_GLSL_DIR, set by tests/fuzz/CMakeLists.txt) unless CRIMINOWL_GLSL_DIR says.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("CRIMINOWL_GLSL_DIR", CRIMINOWL_FUZZ_GLSL_DIR, 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return criminowl::fuzz::fuzz_glsl(data, size);
}
