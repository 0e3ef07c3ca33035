#!/usr/bin/env bash
# Quick start, all tests: installs the dependencies, builds with GCC in CMake's Release (what
# users build; warnings as errors) and runs the whole ctest suite, GPU tests included (on llvmpipe
# through EGL when there is no GPU: they never skip); builds everything with Clang under ASan and
# UBSan (warnings as errors) and runs the whole suite there (docs/sanitizers.md says which GPU
# cases it leaves out, and why); fuzzes each parser for a bounded time; checks the formatting;
# installs the package, moves it, and builds the downstream examples against it.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
jobs=$(nproc 2>/dev/null || echo 2)
stage() { echo "== $1 ($(( $(date +%s) - start )) s)"; }
bash scripts/setup.sh
stage "the repository stands alone: no reference to ../shared or to a machine path"
if git grep -nE '\.\./shared|/work/' -- ':!scripts/test.sh'; then
  echo "test.sh: the files above refer to a path outside the repository" >&2; exit 1
fi
if [ -e .clang-format ]; then
  stage "formatting (clang-format)"
  bash scripts/format.sh --check
fi
stage "gcc release build (warnings as errors)"
bash scripts/build.sh build -DCRIMINOWL_REQUIRE_PYTHON=ON
stage "tests"
ctest --test-dir build --output-on-failure -j "$jobs"
stage "clang build (warnings as errors) under ASan and UBSan, and the whole suite under them (docs/sanitizers.md)"
cmake -S . -B build-asan -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRIMINOWL_WERROR=ON \
  -DCRIMINOWL_SANITIZE=ON -DCRIMINOWL_BUILD_BENCH=OFF -DCRIMINOWL_BUILD_PYTHON=OFF > build-asan.configure.log 2>&1 ||
  { cat build-asan.configure.log; exit 1; }
cmake --build build-asan -j "$jobs"
ctest --test-dir build-asan --output-on-failure -j "$jobs"
stage "fuzzing: each parser's libFuzzer target for 15 s (docs/fuzzing.md)"
bash scripts/fuzz.sh
stage "install, move, and build the downstream examples"
bash scripts/check_install.sh build
stage "whole suite done"
