# The Python module `criminowl` (python/, docs/python.md), built with pybind11 into
# <build>/python/criminowl.<abi>.so and installed into CRIMINOWL_PYTHON_INSTALL_DIR. Both copies find
# libcriminowl_harness (and through it the GLSL) relative to themselves, through an $ORIGIN RPATH.
# On by default when the harness is built and pybind11, Python's headers and NumPy are found (off,
# like the CLI, when criminowl is consumed through add_subdirectory); a message says what is missing
# otherwise, and CRIMINOWL_REQUIRE_PYTHON=ON (CI) makes that an error.
option(CRIMINOWL_BUILD_PYTHON "Build the Python module criminowl (pybind11, Python's headers, NumPy)"
  ${PROJECT_IS_TOP_LEVEL})
option(CRIMINOWL_REQUIRE_PYTHON "Fail the configure when the Python module cannot be built" OFF)
# Debian's python3 reads <prefix>/lib/python3/dist-packages for the prefix /usr (the .deb);
# elsewhere point PYTHONPATH at it (docs/python.md).
set(CRIMINOWL_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where cmake --install puts the Python module: relative to the prefix, or absolute")

function(criminowl_python_unavailable why)
  if(CRIMINOWL_REQUIRE_PYTHON)
    message(FATAL_ERROR "criminowl: the Python module cannot be built: ${why} (CRIMINOWL_REQUIRE_PYTHON is ON)")
  endif()
  message(STATUS "criminowl: the Python module is not built: ${why}")
endfunction()

if(NOT CRIMINOWL_BUILD_PYTHON)
  return()
endif()
if(NOT CRIMINOWL_BUILD_HARNESS)
  criminowl_python_unavailable("it needs the harness (CRIMINOWL_BUILD_HARNESS is OFF)")
  return()
endif()

# FindPython takes the first python3 on PATH, and a pyenv or virtualenv shim there may have no NumPy
# or no headers. Unless Python3_EXECUTABLE is given, the first python3 on PATH that has both is used
# (for the tests too: they run with the interpreter the module is built for).
function(criminowl_python_usable result candidate)
  execute_process(COMMAND "${candidate}" -c
    "import numpy, os, sysconfig; assert os.path.isfile(os.path.join(sysconfig.get_paths()['include'], 'Python.h'))"
    RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
  if(failed)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT Python3_EXECUTABLE)
  find_program(CRIMINOWL_PYTHON_EXECUTABLE NAMES python3 VALIDATOR criminowl_python_usable
    DOC "The first python3 on PATH with NumPy and Python.h (set Python3_EXECUTABLE to choose another)")
  if(CRIMINOWL_PYTHON_EXECUTABLE)
    set(Python3_EXECUTABLE ${CRIMINOWL_PYTHON_EXECUTABLE})
  endif()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND)
  criminowl_python_unavailable("no python3 with its headers and NumPy (Debian: python3-dev python3-numpy; or set Python3_EXECUTABLE)")
  return()
endif()
# pybind11 sees Python3 found above and uses it (its FindPython mode).
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  criminowl_python_unavailable("pybind11 not found (Debian: pybind11-dev; or set pybind11_DIR)")
  return()
endif()
message(STATUS "criminowl: the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# NO_EXTRAS: no link-time optimisation (minutes on two cores for a thin binding layer) and no strip.
pybind11_add_module(criminowl_python MODULE NO_EXTRAS
  ${PROJECT_SOURCE_DIR}/python/criminowl_module.cpp ${PROJECT_SOURCE_DIR}/python/gpu_worker.cpp
  ${PROJECT_SOURCE_DIR}/python/numpy_columns.cpp)
target_include_directories(criminowl_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl_python PRIVATE criminowl_harness Threads::Threads criminowl_options)
target_compile_definitions(criminowl_python PRIVATE CRIMINOWL_VERSION="${PROJECT_VERSION}")

# The RPATH from the installed module's directory to the installed libraries.
foreach(dir PYTHON LIB)
  set(install_dir ${CRIMINOWL_PYTHON_INSTALL_DIR})
  if(dir STREQUAL "LIB")
    set(install_dir ${CMAKE_INSTALL_LIBDIR})
  endif()
  if(NOT IS_ABSOLUTE "${install_dir}")
    set(install_dir "${CMAKE_INSTALL_PREFIX}/${install_dir}")
  endif()
  set(criminowl_python_${dir}_DIR ${install_dir})
endforeach()
file(RELATIVE_PATH criminowl_python_rpath ${criminowl_python_PYTHON_DIR} ${criminowl_python_LIB_DIR})
# $<1:...>: one folder for every configuration (multi-config generators would add one each), the
# folder PYTHONPATH names.
set_target_properties(criminowl_python PROPERTIES
  OUTPUT_NAME criminowl
  LIBRARY_OUTPUT_DIRECTORY $<1:${PROJECT_BINARY_DIR}/python>
  BUILD_RPATH_USE_ORIGIN ON
  INSTALL_RPATH "$ORIGIN/${criminowl_python_rpath}")
if(CRIMINOWL_INSTALL)
  install(TARGETS criminowl_python LIBRARY DESTINATION ${CRIMINOWL_PYTHON_INSTALL_DIR} COMPONENT python)
endif()
