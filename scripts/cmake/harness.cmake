# criminowl::cpu_reference (double-precision references: IBL integrals, the wood bake, AO, shading a
# pixel; GL-free) and criminowl::harness (contexts, shader loading, codegen, registry, engine,
# runners, IO, per-topic registration, the GPU pipelines and the owl renderer).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# Debian 12's OpenImageIO CMake config names /usr/include/opencv4, which libopenimageio-dev does
# not install; its pkg-config file is correct.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glfw3 REQUIRED)
# glslang (the Khronos reference GLSL front end) reads the signatures of a user's GLSL functions.
# Debian ships it as static, position-independent archives whose CMake config needs Threads first.
find_package(glslang REQUIRED)
# The vk backend: glslang's SPIR-V generator, spirv-tools' validator (Debian: spirv-tools, static
# archives), and the Vulkan headers (libvulkan-dev). The loader itself is opened at run time.
find_package(SPIRV-Tools REQUIRED)
find_package(Vulkan REQUIRED)

if(CRIMINOWL_SHARED)
  set(CRIMINOWL_LIBRARY_TYPE SHARED)
else()
  set(CRIMINOWL_LIBRARY_TYPE STATIC)
endif()
# Installed binaries find their libraries (and through them the GLSL) relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

file(GLOB CRIMINOWL_CPU_REFERENCE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpu_reference/*.cpp)
add_library(criminowl_cpu_reference ${CRIMINOWL_LIBRARY_TYPE} ${CRIMINOWL_CPU_REFERENCE_SOURCES})
add_library(criminowl::cpu_reference ALIAS criminowl_cpu_reference)
set_target_properties(criminowl_cpu_reference PROPERTIES EXPORT_NAME cpu_reference POSITION_INDEPENDENT_CODE ON)
# cpu_reference/ is included as "cpu_reference/<name>.hpp": from the source root, or from
# include/criminowl/ of an install.
target_include_directories(criminowl_cpu_reference PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/criminowl>)
target_link_libraries(criminowl_cpu_reference PUBLIC criminowl::mirror PRIVATE Threads::Threads criminowl_options)

# Every harness/<layer>/*.cpp but the CLI and the demo; the platform context backend chosen below.
file(GLOB CRIMINOWL_HARNESS_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/harness/core/*.cpp ${PROJECT_SOURCE_DIR}/harness/io/*.cpp
  ${PROJECT_SOURCE_DIR}/harness/library/*.cpp ${PROJECT_SOURCE_DIR}/harness/gpu/*.cpp
  ${PROJECT_SOURCE_DIR}/harness/owl/*.cpp)
list(REMOVE_ITEM CRIMINOWL_HARNESS_SOURCES
  ${PROJECT_SOURCE_DIR}/harness/core/gl_context_egl.cpp
  ${PROJECT_SOURCE_DIR}/harness/core/gl_context_headless_glfw.cpp)
add_library(criminowl_harness ${CRIMINOWL_LIBRARY_TYPE} ${CRIMINOWL_HARNESS_SOURCES})
add_library(criminowl::harness ALIAS criminowl_harness)
set_target_properties(criminowl_harness PROPERTIES EXPORT_NAME harness POSITION_INDEPENDENT_CODE ON)
# EGL surfaceless is the headless backend on Linux; elsewhere a hidden GLFW window is.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_sources(criminowl_harness PRIVATE ${PROJECT_SOURCE_DIR}/harness/core/gl_context_egl.cpp)
else()
  target_sources(criminowl_harness PRIVATE ${PROJECT_SOURCE_DIR}/harness/core/gl_context_headless_glfw.cpp)
endif()
# Harness headers are included as "harness/<layer>/<name>.hpp" (and the umbrella as
# <criminowl/harness.hpp>): from the source root and the build's include/, or from
# include/criminowl/ of an install.
set(CRIMINOWL_UMBRELLA_DIR ${PROJECT_BINARY_DIR}/include)
file(WRITE ${CRIMINOWL_UMBRELLA_DIR}/criminowl/harness.hpp.in
  "// Generated: the build tree's forward to harness/harness.hpp (installed as this file).\n#include \"harness/harness.hpp\"\n")
configure_file(${CRIMINOWL_UMBRELLA_DIR}/criminowl/harness.hpp.in ${CRIMINOWL_UMBRELLA_DIR}/criminowl/harness.hpp COPYONLY)
target_include_directories(criminowl_harness PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${CRIMINOWL_UMBRELLA_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/criminowl>)
target_link_libraries(criminowl_harness
  PUBLIC criminowl::mirror criminowl::cpu_reference PkgConfig::EPOXY Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE glfw PkgConfig::OIIO glslang::glslang glslang::glslang-default-resource-limits glslang::SPIRV
  SPIRV-Tools-static Vulkan::Headers ${CMAKE_DL_LIBS}
  criminowl_options)
# glslang's symbols are not exported from the harness library (it links glslang's archives), so that a
# program with a glslang of its own does not see two.
if(CRIMINOWL_SHARED AND NOT APPLE)
  target_link_options(criminowl_harness PRIVATE "LINKER:--exclude-libs,ALL")
endif()

# The build tree's share/criminowl/glsl: a link to the source's glsl/, found beside the harness
# library exactly as an install's <prefix>/share/criminowl/glsl is found from <prefix>/lib.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/criminowl)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_BINARY_DIR}/share/criminowl/glsl SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tests/data/hdri ${PROJECT_BINARY_DIR}/share/criminowl/hdri SYMBOLIC)

find_program(GLSLANG_VALIDATOR glslangValidator)

# criminowl::check_main: main() for a user's shader checks (harness/check_main/check_main.hpp; the
# CMake helper criminowl_add_shader_check in criminowlShaderCheck.cmake). Static, so that the user's
# executable carries it; CLI11 is header-only and build-time only, so the export does not name it.
find_package(CLI11 REQUIRED)
add_library(criminowl_check_main STATIC ${PROJECT_SOURCE_DIR}/harness/check_main/check_main.cpp)
add_library(criminowl::check_main ALIAS criminowl_check_main)
set_target_properties(criminowl_check_main PROPERTIES EXPORT_NAME check_main)
target_link_libraries(criminowl_check_main
  PUBLIC criminowl::harness PRIVATE $<BUILD_INTERFACE:CLI11::CLI11> $<BUILD_INTERFACE:criminowl_options>)
