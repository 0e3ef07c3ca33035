# CRIMINOWL_SANITIZE=ON: every target of this build (the libraries, the CLI, the tests, the user
# shader check) compiled and linked with AddressSanitizer (LeakSanitizer included) and UBSan; the
# first report ends the process. scripts/test.sh builds it in build-asan and runs its ctest
# (docs/sanitizers.md: what runs there, what does not and why).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "criminowl: CRIMINOWL_SANITIZE needs GCC or Clang (got ${CMAKE_CXX_COMPILER_ID})")
endif()
# float-cast-overflow (a float to int conversion out of range) is in Clang's "undefined", not GCC's:
# named, so that both compilers check it.
set(CRIMINOWL_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
  -fno-omit-frame-pointer)
# -O1 and -g1 (after the build type's flags, so they win): the sanitizers' usual level and the line
# tables their reports need; against -O2 -g this halves the build on two cores.
add_compile_options(${CRIMINOWL_SANITIZER_FLAGS} -O1 -g1
  # GCC 12 warns maybe-uninitialized inside std::function and std::optional once instrumented: a
  # false positive of the sanitized build only (the normal builds keep the warning).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
add_link_options(-fsanitize=address,undefined,float-cast-overflow)

# The sanitizers' run-time options for every test of the calling directory (set_tests_properties
# reaches only the tests of its own directory: each CMakeLists.txt that adds tests calls this at its
# end). The child processes the tests start (the CLI, the shader check) inherit them.
# LeakSanitizer reads tests/sanitizers/lsan.supp: leaks whose every frame is in the GL driver.
set(CRIMINOWL_ASAN_OPTIONS detect_leaks=1:abort_on_error=1:check_initialization_order=1:strict_init_order=1)
set(CRIMINOWL_SANITIZER_ENVIRONMENT
  "ASAN_OPTIONS=${CRIMINOWL_ASAN_OPTIONS}"
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
function(criminowl_sanitize_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT ${CRIMINOWL_SANITIZER_ENVIRONMENT})
  endforeach()
endfunction()

# The Python module is not built sanitized: python3 itself is not instrumented (the module would need
# libasan preloaded, and LeakSanitizer would report the interpreter's own allocations).
if(NOT DEFINED CRIMINOWL_BUILD_PYTHON OR CRIMINOWL_BUILD_PYTHON)
  message(STATUS "criminowl: CRIMINOWL_SANITIZE is ON: the Python module is not built (python3 is not instrumented)")
  set(CRIMINOWL_BUILD_PYTHON OFF)  # a normal variable: the cache keeps the user's choice
endif()

# Debian's glslang is built without RTTI: UBSan's vptr check, which needs the typeinfo of the
# glslang classes that the signature reader walks, cannot link there. The two files that include
# glslang (the signature reader, the SPIR-V compiler) go without that one check (every other check
# stays on).
set_property(SOURCE ${PROJECT_SOURCE_DIR}/harness/core/glsl_signature.cpp ${PROJECT_SOURCE_DIR}/harness/core/spirv.cpp
  APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
