#!/usr/bin/env bash
# Quick start, all tests: installs the dependencies, builds with GCC (warnings as errors), builds
# again with Clang (warnings as errors) where it is installed, and runs the whole ctest suite,
# GPU tests included (on llvmpipe through EGL when there is no GPU; they never skip).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/setup.sh
bash scripts/build.sh build
if command -v clang++ > /dev/null; then
  echo "== clang build (warnings as errors)"
  cmake -S . -B build-clang -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
    -DCRIMINOWL_WERROR=ON > build-clang.configure.log 2>&1 || { cat build-clang.configure.log; exit 1; }
  cmake --build build-clang -j "$(nproc 2>/dev/null || echo 2)"
fi
echo "== tests"
ctest --test-dir build --output-on-failure -j 2
echo "== sanitizers: the OBJ loader and the owl mesh under AddressSanitizer and UBSan"
asan_start=$(date +%s)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRIMINOWL_WERROR=ON \
  -DCRIMINOWL_BUILD_BENCH=OFF -DCRIMINOWL_ASAN_TESTS=ON > build-asan.configure.log 2>&1 || { cat build-asan.configure.log; exit 1; }
cmake --build build-asan -j "$(nproc 2>/dev/null || echo 2)" --target criminowl_asan_tests
ctest --test-dir build-asan -L asan --output-on-failure
echo "== sanitizers: $(( $(date +%s) - asan_start )) s"
echo "== whole suite: $(( $(date +%s) - start )) s"
