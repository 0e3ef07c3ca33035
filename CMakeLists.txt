cmake_minimum_required(VERSION 3.25)
project(criminowl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CRIMINOWL_WERROR "Treat compiler warnings as errors" OFF)
option(CRIMINOWL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CRIMINOWL_BUILD_BENCH "Build the benchmarks" ON)

# Warnings and floating-point rules for everything built here. No FMA contraction: the C++ mirror
# must evaluate the same operations in the same order as written, whatever the target CPU.
add_library(criminowl_options INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(criminowl_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
  if(CRIMINOWL_WERROR)
    target_compile_options(criminowl_options INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(criminowl_options INTERFACE /W4 /fp:precise)
endif()

find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glfw3 REQUIRED)
find_package(CLI11 REQUIRED)
# Debian 12's OpenImageIO CMake config names /usr/include/opencv4, which libopenimageio-dev does
# not install; its pkg-config file is correct.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(tinyobjloader REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator)

# ---- criminowl::mirror: the header-only C++ mirror on GLM -------------------------------------------
add_library(criminowl_mirror INTERFACE)
add_library(criminowl::mirror ALIAS criminowl_mirror)
target_include_directories(criminowl_mirror INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(criminowl_mirror INTERFACE glm::glm)

# ---- criminowl::glsl: the GLSL sources, found at run time through one configured directory --------
add_library(criminowl_glsl INTERFACE)
add_library(criminowl::glsl ALIAS criminowl_glsl)
target_compile_definitions(criminowl_glsl INTERFACE CRIMINOWL_GLSL_DIR="${PROJECT_SOURCE_DIR}/glsl")

# ---- criminowl_harness: contexts, shader loading, registry, comparison engine ---------------------
# Every harness/*.cpp and cpu_reference/*.cpp except the platform context backends chosen below.
file(GLOB CRIMINOWL_HARNESS_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/harness/*.cpp ${PROJECT_SOURCE_DIR}/cpu_reference/*.cpp)
list(REMOVE_ITEM CRIMINOWL_HARNESS_SOURCES
  ${PROJECT_SOURCE_DIR}/harness/gl_context_egl.cpp
  ${PROJECT_SOURCE_DIR}/harness/gl_context_headless_glfw.cpp)
add_library(criminowl_harness STATIC ${CRIMINOWL_HARNESS_SOURCES})
# EGL surfaceless is the headless backend on Linux; elsewhere a hidden GLFW window is.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_sources(criminowl_harness PRIVATE harness/gl_context_egl.cpp)
else()
  target_sources(criminowl_harness PRIVATE harness/gl_context_headless_glfw.cpp)
endif()
target_include_directories(criminowl_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl_harness
  PUBLIC criminowl::mirror criminowl::glsl PkgConfig::EPOXY Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE glfw PkgConfig::OIIO tinyobjloader::tinyobjloader criminowl_options)

# ---- criminowl: the CLI ----------------------------------------------------------------------------
file(GLOB CRIMINOWL_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/harness/cli/*.cpp)
add_executable(criminowl ${CRIMINOWL_CLI_SOURCES})
target_link_libraries(criminowl PRIVATE criminowl_harness CLI11::CLI11 nlohmann_json::nlohmann_json criminowl_options)

# ---- criminowl demo: the GLFW + Dear ImGui window, built into the CLI only --------------------------
# harness/demo/*.cpp join the CLI, not criminowl_harness, so criminowl_tests does not link ImGui.
# Debian's libimgui-dev is a static libimgui.a with the GLFW and OpenGL3 backends compiled in (the
# OpenGL3 backend loads GL itself through dlopen) and a pkg-config file.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB CRIMINOWL_DEMO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/harness/demo/*.cpp)
target_sources(criminowl PRIVATE ${CRIMINOWL_DEMO_SOURCES})
target_link_libraries(criminowl PRIVATE PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})

# ---- tests --------------------------------------------------------------------------------------------
if(CRIMINOWL_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  file(GLOB_RECURSE CRIMINOWL_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(criminowl_tests tests/main.cpp ${CRIMINOWL_TEST_SOURCES})
  target_include_directories(criminowl_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(criminowl_tests PRIVATE criminowl_harness Catch2::Catch2 criminowl_options)
  # The shared CC0 test data (../shared/data: HDRIs). Found beside the checkout, or where
  # $CRIMINOWL_DATA_DIR or -DCRIMINOWL_DATA_DIR says; the tests that need it fail (never skip)
  # when it is missing, naming the path.
  set(CRIMINOWL_DATA_DIR "" CACHE PATH "Shared test data (hdri/studio.exr ...); default ../shared/data")
  if(NOT CRIMINOWL_DATA_DIR)
    foreach(candidate "$ENV{CRIMINOWL_DATA_DIR}" "${PROJECT_SOURCE_DIR}/../shared/data" "/work/shared/data")
      if(candidate AND EXISTS "${candidate}/hdri/studio.exr")
        get_filename_component(CRIMINOWL_DATA_DIR "${candidate}" ABSOLUTE)
        break()
      endif()
    endforeach()
  endif()
  if(NOT CRIMINOWL_DATA_DIR)
    message(WARNING "shared test data not found (set CRIMINOWL_DATA_DIR): the HDRI tests will fail")
    set(CRIMINOWL_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
  endif()
  target_compile_definitions(criminowl_tests PRIVATE
    CRIMINOWL_DATA_DIR="${CRIMINOWL_DATA_DIR}"
    CRIMINOWL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CRIMINOWL_CLI="$<TARGET_FILE:criminowl>"
    CRIMINOWL_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
  add_dependencies(criminowl_tests criminowl)
  # One ctest per test file (Catch's --filenames-as-tags gives each case the tag [#<file>]): the
  # binary links OpenImageIO, whose dependencies cost about 0.35 s of start-up per process, so one
  # process per file instead of one per case saves minutes on two cores. Files with a [gpu] test
  # carry the label `gpu`, the others `cpu`. Hidden cases ([.x]) run only as child processes of the
  # tests that need a fresh process.
  foreach(test_source ${CRIMINOWL_TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    get_filename_component(test_dir ${test_source} DIRECTORY)
    get_filename_component(test_topic ${test_dir} NAME)
    file(READ ${test_source} test_text)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${test_source})
    string(FIND "${test_text}" "[gpu]" test_gpu)
    set(test_label cpu)
    if(NOT test_gpu EQUAL -1)
      set(test_label gpu)
    endif()
    add_test(NAME "${test_topic}/${test_name}" COMMAND criminowl_tests --filenames-as-tags "[#${test_name}]~[.]")
    set_tests_properties("${test_topic}/${test_name}" PROPERTIES LABELS ${test_label})
  endforeach()
endif()

# ---- benchmarks -----------------------------------------------------------------------------------
if(CRIMINOWL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  # CPU throughput of the C++ mirror (Google Benchmark): noise, fbm, wood; float and double.
  add_executable(criminowl_bench_cpu bench/cpu_throughput.cpp)
  target_link_libraries(criminowl_bench_cpu PRIVATE criminowl::mirror benchmark::benchmark criminowl_options)
  target_include_directories(criminowl_bench_cpu PRIVATE ${PROJECT_SOURCE_DIR})
  # The benchmark measures this machine's best: -O3 and its own instruction set (SSE4.1 floor and
  # 32-bit multiplies are what let the batch loop vectorise). The library itself sets no -march.
  option(CRIMINOWL_BENCH_NATIVE "Build criminowl_bench_cpu with -march=native" ON)
  target_compile_options(criminowl_bench_cpu PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-O3>)
  if(CRIMINOWL_BENCH_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(criminowl_bench_cpu PRIVATE -march=native)
  endif()
  # criminowl-bench: the speed/accuracy driver (bench/main.cpp). The CPU micro-benchmarks are built
  # like criminowl_bench_cpu, at -O3 for this CPU; the rest at the project's flags.
  file(GLOB CRIMINOWL_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  list(REMOVE_ITEM CRIMINOWL_BENCH_SOURCES ${PROJECT_SOURCE_DIR}/bench/check_speed.cpp ${PROJECT_SOURCE_DIR}/bench/cpu_throughput.cpp)
  add_executable(criminowl-bench ${CRIMINOWL_BENCH_SOURCES})
  target_include_directories(criminowl-bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(criminowl-bench PRIVATE criminowl_harness benchmark::benchmark criminowl_options)
  target_compile_definitions(criminowl-bench PRIVATE CRIMINOWL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/bench/cpu_micro.cpp PROPERTIES COMPILE_OPTIONS
    "$<$<CXX_COMPILER_ID:GNU,Clang>:-O3>;$<$<AND:$<BOOL:${CRIMINOWL_BENCH_NATIVE}>,$<CXX_COMPILER_ID:GNU,Clang>>:-march=native>")
  add_executable(criminowl_bench bench/check_speed.cpp)
  target_link_libraries(criminowl_bench PRIVATE criminowl_harness criminowl_options)
  if(CRIMINOWL_BUILD_TESTS)
    # The quick mode runs in CI so the benchmark cannot rot; its figures are not asserted.
    add_test(NAME "bench: check-speed --quick runs" COMMAND criminowl_bench --quick)
    set_tests_properties("bench: check-speed --quick runs" PROPERTIES LABELS "gpu;bench")
    # The driver's quick mode (every section, small sizes) into the build tree, then the plots
    # from its CSVs: python3 and matplotlib are installed by scripts/setup.sh, so a missing one fails.
    add_test(NAME "bench: criminowl-bench --quick and plot.py run"
      COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:criminowl-bench> -DPLOT=${PROJECT_SOURCE_DIR}/bench/plot.py
        -DOUT=${PROJECT_BINARY_DIR}/bench-quick -P ${PROJECT_SOURCE_DIR}/bench/quick_test.cmake)
    set_tests_properties("bench: criminowl-bench --quick and plot.py run" PROPERTIES LABELS "gpu;bench" TIMEOUT 300)
  endif()
endif()

# ---- sanitizer job: the OBJ loader and the owl mesh under AddressSanitizer and UBSan --------------
# One small executable, no GL: tests/mesh/*_test.cpp (the CLI's test apart, it runs the GL-linked
# binary) with the mesh sources, tinyobjloader's implementation compiled in so that its parser is
# instrumented too. scripts/test.sh configures build-asan with this option and runs ctest -L asan.
option(CRIMINOWL_ASAN_TESTS "Build criminowl_asan_tests: the mesh and OBJ tests under ASan and UBSan" OFF)
if(CRIMINOWL_ASAN_TESTS AND CRIMINOWL_BUILD_TESTS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  file(GLOB CRIMINOWL_ASAN_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/mesh/*_test.cpp)
  list(FILTER CRIMINOWL_ASAN_TEST_SOURCES EXCLUDE REGEX "_cli_test\\.cpp$")
  # GCC 12 warns maybe-uninitialized inside std::function once instrumented: a false positive of
  # the sanitizer build only (the normal builds keep the warning).
  set(CRIMINOWL_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  # Catch2's main is not under test: plain -O0 (instrumented at -O1 it alone took four minutes to
  # compile on the 2-core machine). The test cases are instrumented at -O0 (quick to compile),
  # the code under test and tinyobjloader at -O1 (the sanitizers' usual level).
  add_library(criminowl_asan_main OBJECT tests/main.cpp)
  target_link_libraries(criminowl_asan_main PRIVATE Catch2::Catch2)
  target_compile_options(criminowl_asan_main PRIVATE -O0)
  add_library(criminowl_asan_cases OBJECT ${CRIMINOWL_ASAN_TEST_SOURCES})
  target_include_directories(criminowl_asan_cases PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(criminowl_asan_cases PRIVATE criminowl::mirror Catch2::Catch2 criminowl_options)
  target_compile_definitions(criminowl_asan_cases PRIVATE CRIMINOWL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(criminowl_asan_cases PRIVATE -O0 ${CRIMINOWL_SANITIZE})
  add_library(criminowl_asan_tinyobj OBJECT tests/mesh/tinyobjloader_impl.cpp)
  target_compile_options(criminowl_asan_tinyobj PRIVATE -O1 -w ${CRIMINOWL_SANITIZE})  # not our warnings
  add_executable(criminowl_asan_tests harness/mesh.cpp harness/obj_io.cpp harness/owl_mesh.cpp harness/csv.cpp
    $<TARGET_OBJECTS:criminowl_asan_main> $<TARGET_OBJECTS:criminowl_asan_cases> $<TARGET_OBJECTS:criminowl_asan_tinyobj>)
  target_include_directories(criminowl_asan_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(criminowl_asan_tests PRIVATE criminowl::mirror Catch2::Catch2 Threads::Threads criminowl_options)
  target_compile_options(criminowl_asan_tests PRIVATE -O1 ${CRIMINOWL_SANITIZE})
  target_link_options(criminowl_asan_tests PRIVATE -fsanitize=address,undefined)
  add_test(NAME "asan: mesh and OBJ tests" COMMAND criminowl_asan_tests "[mesh]")
  set_tests_properties("asan: mesh and OBJ tests" PROPERTIES LABELS asan
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
