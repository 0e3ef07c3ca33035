cmake_minimum_required(VERSION 3.25)
project(criminowl VERSION 0.2.0 LANGUAGES CXX
  DESCRIPTION "GLSL shader math with header-only C++ mirrors, checked on the GPU"
  HOMEPAGE_URL "https://github.com/criminowl/criminowl")

# What is built. The mirror (criminowl::mirror) needs GLM alone; the harness (criminowl::harness:
# GL contexts, the check engine, the pipelines) needs libepoxy, OpenImageIO,
# nlohmann_json and pkg-config. The CLI, tests, benchmarks and the demo are on for this project
# itself and off when it is consumed through add_subdirectory or FetchContent.
option(CRIMINOWL_BUILD_HARNESS "Build the GL harness library (off: the header-only mirror alone)" ON)
option(CRIMINOWL_BUILD_CLI "Build the criminowl command line (with the demo window)" ${PROJECT_IS_TOP_LEVEL})
option(CRIMINOWL_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(CRIMINOWL_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(CRIMINOWL_INSTALL "Generate the install rules and the package config" ${PROJECT_IS_TOP_LEVEL})
option(CRIMINOWL_SHARED "Build the harness as shared libraries (it finds its GLSL relative to itself)" ON)
option(CRIMINOWL_WERROR "Treat compiler warnings as errors" OFF)
option(CRIMINOWL_SANITIZE "Build every target with AddressSanitizer and UBSan (GCC or Clang; docs/sanitizers.md)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
include(GNUInstallDirs)
if(CRIMINOWL_SANITIZE)
  include(scripts/cmake/sanitize.cmake)
endif()

# Warnings for the code built here only (not exported: a consumer keeps its own warning flags).
add_library(criminowl_options INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(criminowl_options INTERFACE -Wall -Wextra -Wpedantic)
  if(CRIMINOWL_WERROR)
    target_compile_options(criminowl_options INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(criminowl_options INTERFACE /W4)
endif()

# ---- criminowl::mirror: the header-only C++ mirror on GLM ------------------------------------------
# The floating-point contract reaches consumers as an INTERFACE option: no FMA contraction
# (-ffp-contract=off; /fp:precise on MSVC), so that the mirror evaluates the operations it writes, in
# the order it writes them, whatever the consumer's target CPU or its own flags. (A pragma cannot do
# it: GCC ignores #pragma STDC FP_CONTRACT.)
find_package(glm REQUIRED)
add_library(criminowl_mirror INTERFACE)
add_library(criminowl::mirror ALIAS criminowl_mirror)
set_target_properties(criminowl_mirror PROPERTIES EXPORT_NAME mirror)
target_include_directories(criminowl_mirror INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(criminowl_mirror INTERFACE glm::glm)
target_compile_features(criminowl_mirror INTERFACE cxx_std_17)
target_compile_options(criminowl_mirror INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off> $<$<CXX_COMPILER_ID:MSVC>:/fp:precise>)

if(CRIMINOWL_BUILD_HARNESS)
  include(scripts/cmake/harness.cmake)
  include(scripts/cmake/criminowlShaderCheck.cmake)
endif()
if(CRIMINOWL_BUILD_HARNESS AND CRIMINOWL_BUILD_CLI)
  include(scripts/cmake/cli.cmake)
endif()
include(scripts/cmake/python.cmake)
if(CRIMINOWL_BUILD_TESTS)
  include(CTest)
  add_subdirectory(tests)
endif()
add_subdirectory(tests/fuzz)  # the libFuzzer targets, when CRIMINOWL_FUZZ is ON (docs/fuzzing.md)
if(CRIMINOWL_BUILD_BENCH AND CRIMINOWL_BUILD_HARNESS)
  add_subdirectory(bench)
endif()
if(CRIMINOWL_INSTALL)
  include(scripts/cmake/install.cmake)
endif()
