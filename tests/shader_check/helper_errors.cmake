# Each bad call of criminowl_add_shader_check must stop the configuration with a message that names
# the bad argument. Every call runs in a cmake -P process of its own (a FATAL_ERROR ends it); the
# last, a correct call outside any project, must stop at the missing criminowl::check_main.
# Usage: cmake -DHELPER=<criminowlShaderCheck.cmake> -DWORK_DIR=<scratch dir> -P helper_errors.cmake
foreach(var HELPER WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "helper_errors.cmake: pass -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(failures "")
set(count 0)
function(expect_error call pattern)
  math(EXPR n "${count} + 1")
  set(count ${n} PARENT_SCOPE)
  file(WRITE "${WORK_DIR}/case${n}.cmake" "include(\"${HELPER}\")\ncriminowl_add_shader_check(${call})\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -P "${WORK_DIR}/case${n}.cmake" WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake re-flows a message into indented lines: compare with the white space collapsed.
  string(REGEX REPLACE "[ \t\r\n]+" " " text "${out}${err}")
  if(code EQUAL 0 OR NOT text MATCHES "${pattern}")
    list(APPEND failures "criminowl_add_shader_check(${call}): exit ${code}, expected an error matching \"${pattern}\"; got:\n${out}${err}")
    set(failures "${failures}" PARENT_SCOPE)
  endif()
endfunction()

expect_error("SOURCES a.cpp" "the first argument is the check's name, got SOURCES")
# (A word after a keyword is that keyword's value, as in CMake's own commands: a misspelt keyword
# after SOURCES becomes a source file, which add_executable then reports as not found.)
expect_error("x SAMPLE 10 SOURCES a.cpp" "criminowl_add_shader_check\\(x\\): unexpected argument\\(s\\) \"SAMPLE;10\"")
expect_error("x GLSL_DIRS ." "criminowl_add_shader_check\\(x\\): SOURCES is required")
expect_error("x SOURCES a.cpp SAMPLES" "criminowl_add_shader_check\\(x\\): SAMPLES is given without a value")
expect_error("x SOURCES a.cpp SAMPLES many" "criminowl_add_shader_check\\(x\\): SAMPLES many is not a non-negative integer")
expect_error("x SOURCES a.cpp BACKENDS gl vulkan" "criminowl_add_shader_check\\(x\\): BACKENDS vulkan is not a backend")
expect_error("x SOURCES a.cpp GLSL_DIRS no/such/dir" "criminowl_add_shader_check\\(x\\): GLSL_DIRS no/such/dir is not a directory")
expect_error("x SOURCES a.cpp GLSL_DIRS . BACKENDS gl SAMPLES 10" "criminowl::check_main is not defined")

if(failures)
  list(JOIN failures "\n" text)
  message(FATAL_ERROR "${text}")
endif()
message(STATUS "criminowl_add_shader_check: ${count} bad calls, each stopped naming its argument")
