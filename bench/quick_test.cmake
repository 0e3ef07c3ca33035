# ctest "bench: criminowl-bench --quick and plot.py run": the driver's quick mode into OUT, then the
# plots from its CSVs. Its figures are never asserted; what fails is a crash, an error exit, a
# missing table, or plot.py failing (python3 and matplotlib come with scripts/setup.sh: missing,
# they fail the test rather than skip it).
#   cmake -DBENCH=criminowl-bench -DPLOT=bench/plot.py -DOUT=DIR -P bench/quick_test.cmake
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${BENCH}" --quick --out "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "criminowl-bench --quick exited with ${rc}")
endif()
foreach(table datasheet pairs ibl_prefilter ibl_lut ibl_irradiance cpu_throughput cpu_vs_gpu_bake bake render render_headline headline)
  if(NOT EXISTS "${OUT}/${table}.csv")
    message(FATAL_ERROR "criminowl-bench --quick wrote no ${table}.csv in ${OUT}")
  endif()
endforeach()
if(NOT EXISTS "${OUT}/summary.md")
  message(FATAL_ERROR "criminowl-bench --quick wrote no summary.md in ${OUT}")
endif()
# The first python3 with matplotlib: the one on PATH (which may be a pyenv or venv without it), then
# the system's, where python3-matplotlib installs it.
find_program(PYTHON3_ON_PATH python3)
set(python "")
foreach(candidate "${PYTHON3_ON_PATH}" /usr/bin/python3)
  if(candidate AND EXISTS "${candidate}" AND NOT python)
    execute_process(COMMAND "${candidate}" -c "import matplotlib" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(python "${candidate}")
    endif()
  endif()
endforeach()
if(NOT python)
  message(FATAL_ERROR "no python3 with matplotlib (tried \"${PYTHON3_ON_PATH}\" and /usr/bin/python3): "
                      "scripts/setup.sh installs python3-matplotlib for bench/plot.py")
endif()
execute_process(COMMAND "${python}" "${PLOT}" "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${python} bench/plot.py ${OUT} exited with ${rc}")
endif()
