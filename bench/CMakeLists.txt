# Benchmarks: bench/ is the last layer (it may use everything; nothing uses it). Four executables,
# named like the CLI: criminowl-bench (the driver: every section, CSVs, summary.md, run.json),
# criminowl-bench-check-speed (how long `criminowl check` takes), criminowl-bench-cpu (the
# mirror's throughput, Google Benchmark with its own flags) and criminowl-bench-soak (long runs in
# one process: memory and GL objects). They stay apart because each has its own options and output
# (a results folder; a text table; Google Benchmark's report and flags; soak.csv and soak.md), and
# criminowl-bench-cpu is compiled whole at -O3 -march=native.
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)

# criminowl-bench-cpu: CPU throughput of the C++ mirror: noise, fbm, wood; float and double.
add_executable(criminowl-bench-cpu cpu_throughput.cpp)
target_link_libraries(criminowl-bench-cpu PRIVATE criminowl::mirror benchmark::benchmark CLI11::CLI11 criminowl_options)
target_include_directories(criminowl-bench-cpu PRIVATE ${PROJECT_SOURCE_DIR})
# The benchmark measures this machine's best: -O3 and its own instruction set (SSE4.1 floor and
# 32-bit multiplies are what let the batch loop vectorise). The library itself sets no -march.
option(CRIMINOWL_BENCH_NATIVE "Build criminowl-bench-cpu and criminowl-bench's CPU kernels with -march=native" ON)
target_compile_options(criminowl-bench-cpu PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-O3>)
if(CRIMINOWL_BENCH_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(criminowl-bench-cpu PRIVATE -march=native)
endif()

# criminowl-bench: the speed/accuracy driver (bench/main.cpp). The CPU micro-benchmarks are built
# like criminowl-bench-cpu, at -O3 for this CPU; the rest at the project's flags. It needs no source
# tree: the studio HDRI is looked for beside the GLSL library (bench/main.cpp).
# What criminowl-bench and criminowl-bench-soak share: the device, the results folder's rules,
# the number formatting (bench.hpp, results_folder.hpp).
set(CRIMINOWL_BENCH_SUPPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/common.cpp ${CMAKE_CURRENT_SOURCE_DIR}/device.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/results_folder.cpp)
add_library(criminowl_bench_support OBJECT ${CRIMINOWL_BENCH_SUPPORT_SOURCES})
target_include_directories(criminowl_bench_support PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl_bench_support PRIVATE criminowl_harness nlohmann_json::nlohmann_json criminowl_options)
file(GLOB CRIMINOWL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CRIMINOWL_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/check_speed.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cpu_throughput.cpp
  ${CRIMINOWL_BENCH_SUPPORT_SOURCES})
add_executable(criminowl-bench ${CRIMINOWL_BENCH_SOURCES} $<TARGET_OBJECTS:criminowl_bench_support>)
target_include_directories(criminowl-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl-bench PRIVATE criminowl_harness criminowl_cpu_reference benchmark::benchmark
  CLI11::CLI11 nlohmann_json::nlohmann_json criminowl_options)
# The side-by-side noise program (bench/peer/noise_peers.cpp) is built by the cpu section at run
# time, with the flags it measures: it needs this compiler, the source tree and GLM's headers.
target_compile_definitions(criminowl-bench PRIVATE CRIMINOWL_BENCH_CXX="${CMAKE_CXX_COMPILER}"
  CRIMINOWL_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CRIMINOWL_BENCH_GLM_INCLUDE="$<JOIN:$<TARGET_PROPERTY:glm::glm,INTERFACE_INCLUDE_DIRECTORIES>,;>")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpu_micro.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang>:-O3>;$<$<AND:$<BOOL:${CRIMINOWL_BENCH_NATIVE}>,$<CXX_COMPILER_ID:GNU,Clang>>:-march=native>")

# criminowl-bench-check-speed: checking N inputs per function and backend, timed step by step.
add_executable(criminowl-bench-check-speed check_speed.cpp)
target_include_directories(criminowl-bench-check-speed PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl-bench-check-speed PRIVATE criminowl_harness CLI11::CLI11 criminowl_options)

# criminowl-bench-soak: 1000 checks, 100 renders and 100 IBL builds in one process, the resident set
# and the live GL objects sampled as they go (bench/soak/soak.cpp).
add_executable(criminowl-bench-soak soak/soak.cpp $<TARGET_OBJECTS:criminowl_bench_support>)
target_include_directories(criminowl-bench-soak PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(criminowl-bench-soak PRIVATE criminowl_harness CLI11::CLI11 nlohmann_json::nlohmann_json
  criminowl_options)

if(CRIMINOWL_BUILD_TESTS)
  # Bad usage: exit 2 naming the option, --help exit 0, for all four; and a quick run refused a
  # full run's folder. Neither makes a GL context (both fail, or stop, before one is needed).
  add_test(NAME "bench: bad options exit 2 naming the option, --help exits 0"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:criminowl-bench>
      -DCHECK_SPEED=$<TARGET_FILE:criminowl-bench-check-speed> -DCPU=$<TARGET_FILE:criminowl-bench-cpu>
      -DSOAK=$<TARGET_FILE:criminowl-bench-soak> -DWORK=${PROJECT_BINARY_DIR}/bench-usage -P ${CMAKE_CURRENT_SOURCE_DIR}/usage_test.cmake)
  add_test(NAME "bench: criminowl-bench --quick refuses a full run's folder"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:criminowl-bench>
      -DFULL_SUMMARY=${CMAKE_CURRENT_SOURCE_DIR}/results/llvmpipe-llvm15/summary.md
      -DWORK=${PROJECT_BINARY_DIR}/bench-refuse -P ${CMAKE_CURRENT_SOURCE_DIR}/refuse_test.cmake)
  set_tests_properties("bench: bad options exit 2 naming the option, --help exits 0"
    "bench: criminowl-bench --quick refuses a full run's folder" PROPERTIES LABELS "bench;cpu" TIMEOUT 60)

  # The way out the refusal names (--force over a full run's folder), quick over quick, and a failed
  # write that leaves no file: the ibl section alone, seconds on llvmpipe.
  add_test(NAME "bench: criminowl-bench --quick: --force, quick over quick, no half-written folder"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:criminowl-bench> -DWORK=${PROJECT_BINARY_DIR}/bench-force
      -P ${CMAKE_CURRENT_SOURCE_DIR}/force_test.cmake)
  set_tests_properties("bench: criminowl-bench --quick: --force, quick over quick, no half-written folder"
    PROPERTIES LABELS "bench;gpu" TIMEOUT 120)

  # The quick modes run in CI so the benchmarks cannot rot; their figures are not asserted.
  add_test(NAME "bench: check-speed --quick runs" COMMAND criminowl-bench-check-speed --quick)
  set_tests_properties("bench: check-speed --quick runs" PROPERTIES LABELS "bench;gpu")
  # --derived on one pattern function: the derived columns are printed, with a ratio, and the
  # results inside their envelope (a warning otherwise, which fails the test).
  add_test(NAME "bench: check-speed --derived times both checks"
    COMMAND criminowl-bench-check-speed --derived --function spte --backend gl --samples 20000 --repeats 1)
  set_tests_properties("bench: check-speed --derived times both checks" PROPERTIES LABELS "bench;gpu"
    PASS_REGULAR_EXPRESSION "derived s +ratio.*\nspte +gl( +[0-9.-]+)+ +[0-9]+\\.[0-9][0-9]\n"
    FAIL_REGULAR_EXPRESSION "warning:")
  # The soak's quick mode (50 checks, 10 renders, 5 IBL builds): it exits 1 when the resident set grows
  # past its bound or a GL object outlives its phase, so this test holds the bounds, not only the run.
  add_test(NAME "bench: criminowl-bench-soak --quick holds its bounds"
    COMMAND criminowl-bench-soak --quick --out ${PROJECT_BINARY_DIR}/bench-soak)
  set_tests_properties("bench: criminowl-bench-soak --quick holds its bounds" PROPERTIES LABELS "bench;gpu" TIMEOUT 300)
  # The driver's quick mode (every section, small sizes) from a folder of the build tree without
  # --out: its default folder is there, and the source tree's bench/results is left as it was; then
  # the plots from its CSVs (python3 and matplotlib come with scripts/setup.sh: missing, they fail).
  add_test(NAME "bench: criminowl-bench --quick and plot.py run"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:criminowl-bench> -DPLOT=${CMAKE_CURRENT_SOURCE_DIR}/plot.py
      -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}/bench-quick -P ${CMAKE_CURRENT_SOURCE_DIR}/quick_test.cmake)
  # Six sections: 257 s in CI's test stage on the 2-core machine (beside the other tests) when the
  # aa section's --quick reference took 64 samples, 286 s on a machine also building; it now takes
  # 16. 600 leaves room for a loaded machine.
  set_tests_properties("bench: criminowl-bench --quick and plot.py run" PROPERTIES LABELS "bench;gpu" TIMEOUT 600)
endif()

if(CRIMINOWL_SANITIZE)
  criminowl_sanitize_tests()
endif()
