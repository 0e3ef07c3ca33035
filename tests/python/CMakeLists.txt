# The Python module's pytest suite (tests/python/test_*.py), one ctest per file so that ctest -j
# runs them side by side, with the interpreter the module is built for and PYTHONPATH naming the
# build's python/ folder; and the Python benchmark's quick mode, so that it cannot rot.
if(NOT TARGET criminowl_python)
  return()
endif()
set(criminowl_python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1")
file(GLOB CRIMINOWL_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${CRIMINOWL_PYTHON_TESTS})
  get_filename_component(test_name ${test_file} NAME_WE)
  # No cache folder in the source tree (-p no:cacheprovider).
  add_test(NAME "python/${test_name}"
    COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q -rs ${test_file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("python/${test_name}" PROPERTIES LABELS "gpu;python" ENVIRONMENT "${criminowl_python_env}")
endforeach()

add_test(NAME "bench: python eval_speed.py --quick runs"
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python/eval_speed.py --quick)
set_tests_properties("bench: python eval_speed.py --quick runs" PROPERTIES
  LABELS "bench;gpu;python" ENVIRONMENT "${criminowl_python_env}" TIMEOUT 120)

if(CRIMINOWL_SANITIZE)
  criminowl_sanitize_tests()
endif()
