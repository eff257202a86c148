#!/usr/bin/env bash
# Sanitizer runs of the test suite (CI step; see docs/reliability.md).
#   run-sanitizers.sh asan   ASan + UBSan (-O1), the whole suite except the soak run
#   run-sanitizers.sh tsan   TSan (-O1), the worker-thread and io test executables
# Exits non-zero on any sanitizer report or test failure.
set -euo pipefail
cd "$(dirname "$0")/../../.."
here=tests/reliability/sanitizers
which=${1:?usage: run-sanitizers.sh asan|tsan}

# Builds only the targets that exist in this tree (the list grows as modules land).
build_existing() {
  local preset=$1; shift
  local available wanted=()
  available=$(cmake --build --preset "$preset" --target help)
  for t in "$@"; do
    if grep -q "^$t:" <<<"$available"; then wanted+=("$t"); fi
  done
  echo "building (${preset}): ${wanted[*]}"
  cmake --build --preset "$preset" --target "${wanted[@]}"
}

case "$which" in
  asan)
    cmake --preset asan >/dev/null
    cmake --build --preset asan  # everything the suite runs (benchmarks are off in this preset)
    export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export LSAN_OPTIONS="suppressions=$PWD/$here/lsan.supp:print_suppressions=0"
    ctest --preset asan -LE soak
    ;;
  tsan)
    cmake --preset tsan >/dev/null
    exes=(sins_io_tests sins_reliability_tests sins_headless_tests)
    build_existing tsan "${exes[@]}"
    export TSAN_OPTIONS="suppressions=$PWD/$here/tsan.supp:halt_on_error=1:second_deadlock_stack=1"
    for exe in "${exes[@]}"; do
      path=build/tsan/tests/$exe
      [[ -x $path ]] || continue
      echo "== TSan: $exe"
      "$path" --gtest_brief=1
    done
    ;;
  *)
    echo "unknown sanitizer run '$which' (asan or tsan)" >&2
    exit 2
    ;;
esac
