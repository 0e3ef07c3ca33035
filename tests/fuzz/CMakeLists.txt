# The fuzz targets (docs/fuzzing.md): one libFuzzer binary per parser, fuzz_<target>, built from
# <target>_fuzz.cpp (the entry of <target>_entry.hpp) and the few harness sources the parser
# needs, all instrumented for coverage, AddressSanitizer (LeakSanitizer included) and UBSan. Off by
# default; scripts/fuzz.sh configures build-fuzz with it, builds the targets and runs each for a
# bounded time. Here, one ctest per target replays its seed corpus and its regression inputs.
option(CRIMINOWL_FUZZ "Build the libFuzzer targets of the parsers (Clang; docs/fuzzing.md)" OFF)
if(NOT CRIMINOWL_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "criminowl: CRIMINOWL_FUZZ needs Clang's libFuzzer (got ${CMAKE_CXX_COMPILER_ID}): "
    "configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

enable_testing()  # here too when the Catch2 suite is off (ctest --test-dir build-fuzz/tests/fuzz)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CRIMINOWL_FUZZ_EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glslang REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(CRIMINOWL_FUZZ_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# -O1, the sanitizers' usual level; line tables are all a report's stack needs (full debug
# information costs a third more compile time); the first report ends the run.
set(CRIMINOWL_FUZZ_FLAGS -O1 -gline-tables-only -fno-omit-frame-pointer -fno-sanitize-recover=all)
set(src ${PROJECT_SOURCE_DIR}/harness)

# The parsers and what they call; each binary takes from the archive only the objects it uses.
# harness/io/ whole, and the few CPU-side files of the other layers (shader.cpp needs epoxy's
# declarations, no GL context). fuzz_environment links OpenImageIO for image_io.cpp's read_image,
# which load_environment calls for a file (the target gives it none: OpenImageIO's decoders are
# fuzzed by OSS-Fuzz).
file(GLOB CRIMINOWL_FUZZ_IO_SOURCES CONFIGURE_DEPENDS ${src}/io/*.cpp)
add_library(criminowl_fuzz_harness STATIC ${CRIMINOWL_FUZZ_IO_SOURCES}
  ${src}/owl/render_params.cpp ${src}/gpu/environment.cpp
  ${src}/core/glsl_signature.cpp ${src}/core/shader.cpp ${src}/core/spirv.cpp ${src}/core/half_glsl.cpp
  ${src}/cli/cli_app.cpp)
target_include_directories(criminowl_fuzz_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl_fuzz_harness
  PUBLIC criminowl::mirror nlohmann_json::nlohmann_json CLI11::CLI11 PkgConfig::CRIMINOWL_FUZZ_EPOXY Threads::Threads
  glslang::glslang glslang::glslang-default-resource-limits glslang::SPIRV SPIRV-Tools-static ${CMAKE_DL_LIBS}
  PRIVATE criminowl_options)
target_compile_options(criminowl_fuzz_harness PRIVATE ${CRIMINOWL_FUZZ_FLAGS}
  -fsanitize=fuzzer-no-link,address,undefined)
# Debian's glslang is built without RTTI: UBSan's vptr check, which needs its classes' typeinfo,
# stays off where they are used.
set_source_files_properties(${src}/core/glsl_signature.cpp ${src}/core/spirv.cpp PROPERTIES COMPILE_OPTIONS
  -fno-sanitize=vptr)

set(CRIMINOWL_FUZZ_TARGETS csv obj obj_sequence params glsl environment cli)
set(CRIMINOWL_FUZZ_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
foreach(target IN LISTS CRIMINOWL_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE criminowl_fuzz_harness criminowl_options)
  target_compile_options(fuzz_${target} PRIVATE ${CRIMINOWL_FUZZ_FLAGS} -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  # libFuzzer runs the files it is given once each and fuzzes nothing.
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}/*
    ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  add_test(NAME "fuzz: ${target} replays its seed corpus and regression inputs" COMMAND fuzz_${target} ${inputs})
  set_tests_properties("fuzz: ${target} replays its seed corpus and regression inputs" PROPERTIES
    LABELS fuzz ENVIRONMENT "${CRIMINOWL_FUZZ_ENVIRONMENT}")
endforeach()
target_link_libraries(fuzz_environment PRIVATE PkgConfig::CRIMINOWL_FUZZ_OIIO)
target_compile_definitions(fuzz_glsl PRIVATE CRIMINOWL_FUZZ_GLSL_DIR="${PROJECT_SOURCE_DIR}/glsl")
