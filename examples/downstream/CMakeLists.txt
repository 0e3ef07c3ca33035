# A project of its own that tests its GLSL function against its C++ mirror with criminowl.
# Against an install:          cmake -S . -B build -DCMAKE_PREFIX_PATH=<criminowl's prefix>
# Against a criminowl checkout: cmake -S . -B build -DCRIMINOWL_SOURCE=<path to criminowl>
# (add_subdirectory: criminowl's own tests, benchmarks and CLI are then off by default).
cmake_minimum_required(VERSION 3.25)
project(vignette_example LANGUAGES CXX)

set(CRIMINOWL_SOURCE "" CACHE PATH "A criminowl source tree to build with add_subdirectory (empty: find_package)")
if(CRIMINOWL_SOURCE)
  add_subdirectory(${CRIMINOWL_SOURCE} criminowl)
else()
  find_package(criminowl 0.2 REQUIRED COMPONENTS harness)
endif()
find_package(Catch2 2 REQUIRED)

add_executable(vignette_test vignette_test.cpp)
target_include_directories(vignette_test PRIVATE include)
target_link_libraries(vignette_test PRIVATE criminowl::harness Catch2::Catch2)
target_compile_definitions(vignette_test PRIVATE USER_GLSL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/glsl")

enable_testing()
add_test(NAME vignette_test COMMAND vignette_test)

# The same function checked without a test framework: vignette_checks.cpp registers it and
# criminowl::check_main supplies main(); the ctest entry runs vignette_check --glsl-dir <this
# folder>/glsl (100000 samples on cpu64, cpu32, gl and gl-frag; docs/shader_check.md).
criminowl_add_shader_check(vignette_check SOURCES vignette_checks.cpp GLSL_DIRS glsl INCLUDE_DIRS include)
