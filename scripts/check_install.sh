#!/usr/bin/env bash
# The package as a user gets it (issue 13): install criminowl from BUILD_DIR into a temporary
# prefix, move the prefix, and build and run examples/downstream against the moved install (its
# Catch2 test and the ctest entry of criminowl_add_shader_check, both required); check
# that nothing installed names the source or build tree and that the installed CLI finds its GLSL
# in the moved prefix; configure the mirror-only consumer with GLM as the only package it may
# find; build examples/downstream through add_subdirectory; make the .deb with cpack.
# Usage: scripts/check_install.sh [BUILD_DIR]   (default build; it must be built already)
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
build=$(cd "${1:-build}" && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
step() { echo "== install check: $*"; }
fail() { echo "install check: FAILED: $*" >&2; exit 1; }
quiet() { local log="$work/$1.log"; shift; "$@" > "$log" 2>&1 || { cat "$log"; fail "$*"; }; }
# The downstream build in $1 has exactly its two tests, the helper's with its --glsl-dir on the
# command line; then ctest runs them and both must pass.
downstream_tests() {
  ctest --test-dir "$1" --show-only=json-v1 > "$work/tests.json"
  python3 - "$work/tests.json" "$src/examples/downstream/glsl" <<'PY' || fail "the tests of $1 are not vignette_test and vignette_check --glsl-dir <its glsl>"
import json, sys
tests = {t["name"]: t["command"] for t in json.load(open(sys.argv[1]))["tests"]}
assert sorted(tests) == ["vignette_check", "vignette_test"], sorted(tests)
command = tests["vignette_check"]
assert command[1:3] == ["--glsl-dir", sys.argv[2]], command
PY
  ctest --test-dir "$1" --output-on-failure
}

step "install into a prefix, then move it"
quiet install cmake --install "$build" --prefix "$work/prefix"
mv "$work/prefix" "$work/moved"
prefix="$work/moved"
for f in include/criminowl/harness.hpp include/criminowl/noise/gradientnoise.hpp \
         share/criminowl/glsl/criminowl/noise/gradientnoise.glsl lib/cmake/criminowl/criminowlConfig.cmake \
         lib/cmake/criminowl/criminowlConfigVersion.cmake lib/cmake/criminowl/criminowlShaderCheck.cmake \
         lib/libcriminowl_check_main.a include/criminowl/harness/check_main/check_main.hpp bin/criminowl; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
if grep -rlF -e "$src" -e "$build" "$prefix" > "$work/refs.txt"; then
  cat "$work/refs.txt"; fail "installed files name the source or build tree"
fi

step "the moved CLI finds the moved GLSL"
info=$("$prefix/bin/criminowl" info)
echo "$info" | grep -F "glsl: $prefix/share/criminowl/glsl" > /dev/null || { echo "$info"; fail "criminowl info names another GLSL directory"; }

step "the installed Python module, from outside the source tree"
bash "$src/scripts/check_install_python.sh" "$prefix" || fail "the installed Python module"

step "examples/downstream against the moved install"
quiet down-configure cmake -S examples/downstream -B "$work/down" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix"
quiet down-build cmake --build "$work/down" -j "$jobs"
downstream_tests "$work/down"

# GLM is the mirror's only dependency: every other package the harness uses is disabled.
disabled=()
for p in PkgConfig glfw3 CLI11 nlohmann_json Threads OpenImageIO Catch2 benchmark; do
  disabled+=("-DCMAKE_DISABLE_FIND_PACKAGE_$p=ON")
done
step "the mirror alone: criminowl configured with GLM as its only package"
quiet mirror-configure cmake -S . -B "$work/mirror-build" -G Ninja -DCRIMINOWL_BUILD_HARNESS=OFF \
  -DCRIMINOWL_BUILD_TESTS=OFF -DCRIMINOWL_BUILD_BENCH=OFF -DCRIMINOWL_BUILD_CLI=OFF "${disabled[@]}"
quiet mirror-install cmake --install "$work/mirror-build" --prefix "$work/mirror-prefix"
[ ! -e "$work/mirror-prefix/lib/cmake/criminowl/criminowl-harness-targets.cmake" ] || fail "a mirror-only install has harness targets"
for p in "$work/mirror-prefix" "$prefix"; do
  step "examples/mirror-only against $(basename "$p"), GLM the only package found"
  rm -rf "$work/mirror-only"
  quiet mirror-only-configure cmake -S examples/mirror-only -B "$work/mirror-only" -G Ninja \
    -DCMAKE_PREFIX_PATH="$p" "${disabled[@]}"
  quiet mirror-only-build cmake --build "$work/mirror-only"
  ctest --test-dir "$work/mirror-only" --output-on-failure
done
step "a mirror-only install refuses the harness component, naming it"
if cmake -S examples/downstream -B "$work/refuse" -DCMAKE_PREFIX_PATH="$work/mirror-prefix" > "$work/refuse.log" 2>&1; then
  fail "find_package(criminowl COMPONENTS harness) succeeded on a mirror-only install"
fi
grep -q "without its harness component" "$work/refuse.log" || { cat "$work/refuse.log"; fail "no clear message"; }

step "examples/downstream through add_subdirectory"
quiet sub-configure cmake -S examples/downstream -B "$work/sub" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRIMINOWL_SOURCE="$src"
grep -q "CRIMINOWL_BUILD_TESTS:BOOL=OFF" "$work/sub/CMakeCache.txt" || fail "add_subdirectory left criminowl's tests on"
quiet sub-build cmake --build "$work/sub" -j "$jobs"
downstream_tests "$work/sub"

step "cpack -G DEB"
(cd "$work" && quiet cpack cpack -G DEB --config "$build/CPackConfig.cmake")
deb=$(ls "$work"/criminowl_*.deb)
dpkg-deb -c "$deb" > "$work/deb-contents.txt"
grep -q "./usr/lib/cmake/criminowl/criminowlConfig.cmake" "$work/deb-contents.txt" || fail "the .deb lacks the package config"
# Its dependencies resolve on this Debian (a simulated install: nothing is changed).
quiet deb-simulate apt-get install --simulate --no-install-recommends "$deb"
echo "== install check: passed ($(basename "$deb"), $(du -h "$deb" | cut -f1))"
