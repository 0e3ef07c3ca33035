# Runs COMMAND with ARGS (one string, the arguments separated by |) and fails unless it exits with
# EXPECT_CODE and its output (stdout, then stderr) matches the regular expression EXPECT_OUTPUT.
# Usage: cmake -DCOMMAND=<program> -DARGS="<arg>|<arg>..." -DEXPECT_CODE=<n> -DEXPECT_OUTPUT=<regex> -P expect_exit.cmake
foreach(var COMMAND EXPECT_CODE EXPECT_OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "expect_exit.cmake: pass -D${var}=...")
  endif()
endforeach()
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${COMMAND} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(output "${out}${err}")
if(NOT code STREQUAL EXPECT_CODE)
  message(FATAL_ERROR "${COMMAND} ${ARGS}: exit ${code}, expected ${EXPECT_CODE}; output:\n${output}")
endif()
if(NOT output MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "${COMMAND} ${ARGS}: exit ${code} as expected, but the output does not match "
    "\"${EXPECT_OUTPUT}\":\n${output}")
endif()
message(STATUS "exit ${code}, output matches \"${EXPECT_OUTPUT}\"")
