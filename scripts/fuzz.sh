#!/usr/bin/env bash
# Fuzzing (docs/fuzzing.md): builds the libFuzzer targets of tests/fuzz in build-fuzz with Clang,
# replays their seed corpora and regression inputs (ctest -L fuzz), then fuzzes each target for a
# bounded time and prints the executions per target. Exits nonzero on any crash, leak, timeout or
# out-of-memory; the input that caused it is in build-fuzz/fuzz-artifacts/.
#
#   bash scripts/fuzz.sh                  each target 15 s, from a temporary copy of its seed corpus (CI)
#   bash scripts/fuzz.sh --seconds 60     each target 60 s
#   bash scripts/fuzz.sh --long 3600 obj  a long campaign: obj for an hour, inputs up to 64 KiB, its grown
#                                         corpus kept in build-fuzz/fuzz-corpus/obj for the next campaign
#   bash scripts/fuzz.sh --build-only     build and replay, no fuzzing
#   bash scripts/fuzz.sh --record FILE    also write the table as CSV into FILE (target,seconds,
#                                         executions,exec_per_s,corpus): bench/results/<machine>/fuzz.csv
#                                         is one, and the README's table of parsers quotes it
#
# The committed corpus (tests/fuzz/corpus) is only ever read.
set -euo pipefail
cd "$(dirname "$0")/.."

all_targets=(csv obj obj_sequence params glsl environment cli)
seconds=15
long=0
build_only=0
record=
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="${2:-}"; shift $(( $# > 1 ? 2 : 1 )) ;;
    --long) seconds="${2:-}"; long=1; shift $(( $# > 1 ? 2 : 1 )) ;;
    --build-only) build_only=1; shift ;;
    --record) record="${2:-}"; shift $(( $# > 1 ? 2 : 1 ))
      [ -n "$record" ] || { echo "fuzz.sh: --record takes a file name" >&2; exit 2; } ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *)
      if [[ ! " ${all_targets[*]} " == *" $1 "* ]]; then
        echo "fuzz.sh: unknown target $1 (expected one of ${all_targets[*]})" >&2; exit 2
      fi
      targets+=("$1"); shift ;;
  esac
done
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: --seconds and --long take a whole number of seconds, got \"$seconds\"" >&2; exit 2
fi
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

build=build-fuzz
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f "$build/CMakeCache.txt" ]; then
  # The parsers alone: no harness library, CLI, tests or benchmarks (tests/fuzz/CMakeLists.txt
  # builds the sources it needs). Debug less its -g: assertions on, the targets' own flags.
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG= -DCRIMINOWL_FUZZ=ON \
    -DCRIMINOWL_BUILD_HARNESS=OFF -DCRIMINOWL_BUILD_CLI=OFF -DCRIMINOWL_BUILD_TESTS=OFF -DCRIMINOWL_BUILD_BENCH=OFF \
    -DCRIMINOWL_BUILD_PYTHON=OFF -DCRIMINOWL_INSTALL=OFF -DCRIMINOWL_WERROR=ON > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]/#/fuzz_}"
ctest --test-dir "$build/tests/fuzz" -L fuzz --output-on-failure -j "$jobs" \
  -R "fuzz: ($(IFS='|'; echo "${targets[*]}")) replays"
[ "$build_only" = 1 ] && exit 0

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
artifacts="$PWD/$build/fuzz-artifacts"
logs="$PWD/$build/fuzz-logs"
mkdir -p "$artifacts" "$logs"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

failed=()
rows=()
csv=()
for target in "${targets[@]}"; do
  options=()
  if [ "$long" = 1 ]; then
    corpus="$PWD/$build/fuzz-corpus/$target"  # grown across campaigns, never committed
    options+=(-max_len=65536)                 # long lines and many lines too, not only 4 KiB inputs
  else
    corpus="$scratch/$target"
  fi
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/"$target"/* "$corpus"/
  dict=tests/fuzz/dict/${target/obj_sequence/obj}.dict  # a sequence is OBJ text: obj's dictionary
  [ -f "$dict" ] && options+=(-dict="$dict")
  log="$logs/$target.log"
  echo "== fuzz $target for $seconds s (log: $log)"
  status=0
  "$build/tests/fuzz/fuzz_$target" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "${options[@]}" > "$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  took=${took:-$seconds}
  rate='?'
  [ -n "$runs" ] && rate=$(( runs / (took > 0 ? took : 1) ))
  units=$(find "$corpus" -type f | wc -l)
  result=ok
  if [ "$status" != 0 ]; then
    result="FAILED (exit $status)"
    failed+=("$target")
    grep -E "ERROR: |SUMMARY: |invariant broken|Test unit written to" "$log" | head -8 >&2 || true
  fi
  rows+=("$(printf '%-14s %8s %12s %10s %8s  %s' "$target" "$took" "${runs:-?}" "$rate" "$units" "$result")")
  csv+=("$target,$took,${runs:-},$([ "$rate" = '?' ] || echo "$rate"),$units")
done

echo
printf '%-14s %8s %12s %10s %8s  %s\n' target seconds executions exec/s corpus result
for row in "${rows[@]}"; do echo "$row"; done
if [ -n "$record" ] && [ ${#failed[@]} -eq 0 ]; then
  { echo "target,seconds,executions,exec_per_s,corpus"; printf '%s\n' "${csv[@]}"; } > "$record.tmp"
  mv "$record.tmp" "$record"
  echo "fuzz.sh: wrote $record"
fi
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: ${failed[*]} failed; the inputs are in $artifacts (docs/fuzzing.md: reproduce, then keep" \
    "the input in tests/fuzz/regressions/<target>/)" >&2
  exit 1
fi
