# criminowl_add_shader_check used in-tree (scripts/cmake/criminowlShaderCheck.cmake): a user's GLSL
# function with its mirror becomes the ctest entry shader_check_band, then the same executable is
# run where it must fail, and the helper is called with bad arguments.
if(NOT CRIMINOWL_BUILD_HARNESS)
  return()
endif()

criminowl_add_shader_check(shader_check_band SOURCES band_checks.cpp GLSL_DIRS glsl INCLUDE_DIRS include
  SAMPLES 20000 LABELS gpu)
target_link_libraries(shader_check_band PRIVATE criminowl_options)

# The same executable where it must fail: the exit code and the message are both required.
set(band_glsl_dir --glsl-dir ${CMAKE_CURRENT_SOURCE_DIR}/glsl)
# ARGN: the arguments, joined with | for expect_exit.cmake (a ; would split the -D argument).
function(expect_exit test code pattern label)
  list(JOIN ARGN "|" args)
  add_test(NAME "shader_check: ${test}" COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:shader_check_band>
    "-DARGS=${args}" -DEXPECT_CODE=${code} "-DEXPECT_OUTPUT=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  set_tests_properties("shader_check: ${test}" PROPERTIES LABELS ${label})
endfunction()
# Every bound 0: only exact results pass, and cpu32 differs from cpu64 in the last bits.
expect_exit("a tolerance it cannot meet exits 1" 1 "band +cpu32 .*FAIL" cpu
  ${band_glsl_dir} --backend cpu32 --samples 1000 --tolerance ulp:0)
expect_exit("an unknown backend exits 2 naming it" 2
  "shader_check_band: error: unknown backend \"vulkan\"" cpu ${band_glsl_dir} --backend vulkan)
expect_exit("a negative sample count exits 2 naming it" 2
  "shader_check_band: error: .*expected a non-negative integer, got \"-5\"" cpu --samples -5)
expect_exit("an unregistered function exits 2 naming the registered ones" 2
  "error: no function \"nope\" is registered \\(registered: band\\)" cpu nope)
# Without its --glsl-dir the user's file is not found: the GLSL directories reach the library
# only through the command line.
expect_exit("without --glsl-dir the GLSL is not found" 2 "shader_check_band: error: .*shader_check/band.glsl" gpu
  --backend gl --samples 10)
expect_exit("--list names the function, its columns and its GLSL" 0
  "^band\tx,center,width\tout\tshader_check/band.glsl\tabs 1e-05" cpu --list)

add_test(NAME "shader_check: criminowl_add_shader_check names each bad argument"
  COMMAND ${CMAKE_COMMAND} -DHELPER=${PROJECT_SOURCE_DIR}/scripts/cmake/criminowlShaderCheck.cmake
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/helper_errors -P ${CMAKE_CURRENT_SOURCE_DIR}/helper_errors.cmake)
set_tests_properties("shader_check: criminowl_add_shader_check names each bad argument" PROPERTIES LABELS cpu)

if(CRIMINOWL_SANITIZE)
  criminowl_sanitize_tests()
endif()
