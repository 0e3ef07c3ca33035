# criminowl_add_shader_check: a C++ file of registrations becomes an executable and a ctest entry
# that checks each registered GLSL function against its C++ mirror (docs/shader_check.md).
#
#   criminowl_add_shader_check(<name> SOURCES <files...>
#     [GLSL_DIRS <dirs...>]        your GLSL directories, passed to the test as --glsl-dir <absolute dir>
#     [INCLUDE_DIRS <dirs...>]     include directories of the executable (your mirrors' headers)
#     [BACKENDS <backends...>]     cpu64 cpu32 gl gl-frag vk: passed as --backend (default: all, vk where it exists)
#     [SAMPLES <n>]                seeded random samples per function, passed as --samples
#     [LABELS <labels...>]         the test's LABELS
#     [LINK_LIBRARIES <libs...>])  more libraries for the executable
#
# The sources define void criminowl_register_checks(criminowl::harness::Registry&)
# (<criminowl/harness.hpp>); criminowl::check_main supplies main(). Relative paths are relative to
# the calling CMakeLists.txt. Call enable_testing() (or include(CTest)) in the top-level project.
#
# Defined by criminowl's own build (so add_subdirectory users have it too) and installed beside
# criminowlConfig.cmake, which includes it with the harness component.
function(criminowl_add_shader_check name)
  set(keywords SOURCES GLSL_DIRS INCLUDE_DIRS BACKENDS SAMPLES LABELS LINK_LIBRARIES)
  set(where "criminowl_add_shader_check(${name})")
  list(FIND keywords "${name}" keyword_at)  # not IN_LIST: a policy the includer may not have set
  if(keyword_at GREATER -1)
    message(FATAL_ERROR "criminowl_add_shader_check: the first argument is the check's name, got ${name}")
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SAMPLES" "SOURCES;GLSL_DIRS;INCLUDE_DIRS;BACKENDS;LABELS;LINK_LIBRARIES")
  if(arg_UNPARSED_ARGUMENTS)
    list(JOIN keywords ", " expected)
    message(FATAL_ERROR "${where}: unexpected argument(s) \"${arg_UNPARSED_ARGUMENTS}\" (expected ${expected})")
  endif()
  foreach(keyword ${arg_KEYWORDS_MISSING_VALUES})
    message(FATAL_ERROR "${where}: ${keyword} is given without a value")
  endforeach()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "${where}: SOURCES is required (the files that define criminowl_register_checks)")
  endif()

  set(test_args "")
  foreach(dir ${arg_GLSL_DIRS})
    get_filename_component(absolute "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT IS_DIRECTORY "${absolute}")
      message(FATAL_ERROR "${where}: GLSL_DIRS ${dir} is not a directory (${absolute})")
    endif()
    list(APPEND test_args --glsl-dir "${absolute}")
  endforeach()
  foreach(backend ${arg_BACKENDS})
    if(NOT backend MATCHES "^(cpu64|cpu32|gl|gl-frag|vk|cpu16|vk-f16)$")
      message(FATAL_ERROR "${where}: BACKENDS ${backend} is not a backend (expected cpu64, cpu32, gl, gl-frag, vk, cpu16 or vk-f16)")
    endif()
    list(APPEND test_args --backend ${backend})
  endforeach()
  if(DEFINED arg_SAMPLES)
    if(NOT arg_SAMPLES MATCHES "^[0-9]+$")
      message(FATAL_ERROR "${where}: SAMPLES ${arg_SAMPLES} is not a non-negative integer")
    endif()
    list(APPEND test_args --samples ${arg_SAMPLES})
  endif()

  if(TARGET ${name})
    message(FATAL_ERROR "${where}: a target named ${name} already exists")
  endif()
  if(NOT TARGET criminowl::check_main)
    message(FATAL_ERROR "${where}: criminowl::check_main is not defined: find_package(criminowl COMPONENTS harness) "
      "first (or add criminowl's source with CRIMINOWL_BUILD_HARNESS=ON)")
  endif()

  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${arg_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE criminowl::check_main criminowl::harness ${arg_LINK_LIBRARIES})
  add_test(NAME ${name} COMMAND ${name} ${test_args})
  if(arg_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}")
  endif()
endfunction()
