#!/usr/bin/env bash
# Sanitizer runs of the test suite (CI phases of packaging/run-reliability.sh; docs/reliability.md).
#   run-sanitizers.sh asan-all-build  build everything with ASan + UBSan (-O1 -g1)   [CI]
#   run-sanitizers.sh asan-all-test   the whole ctest suite except the soak run: unit, io,
#                                     headless, io faults, integration (the ASan builds of
#                                     sins-studio and sins-sim), GUI under Xvfb   [CI]
#   run-sanitizers.sh asan-build      quicker, by hand: only the five plain-C++/io test
#                                     executables below and their libraries
#   run-sanitizers.sh asan-test       run those five
#   run-sanitizers.sh tsan-build   build only the TSan executables below (and their libraries)
#   run-sanitizers.sh tsan-test    the io and io fault (reliability) tests under TSan
#   run-sanitizers.sh asan|tsan    build, then test
# UBSan is compiled with -fno-sanitize-recover=all (cmake/SinsTargetOptions.cmake): any undefined
# behaviour aborts the test. Exits non-zero on any sanitizer report or test failure.
set -euo pipefail
cd "$(dirname "$0")/../../.."
here=$PWD/tests/reliability/sanitizers
which=${1:?usage: run-sanitizers.sh asan-build|asan-test|asan-all-build|asan-all-test|tsan-build|tsan-test|asan|asan-all|tsan}

# The io tests and the io fault tests (serial port over a pty, recorder, replay, unplug,
# stall, disk full, kill). The worker-thread GUI test (main_window_worker_test) is left out:
# with Debian's uninstrumented Qt it times out and reports only inside Qt (docs/reliability.md,
# "TSan and the worker thread").
tsan_exes=(sins_io_tests sins_reliability_tests)

# A quick ASan + UBSan subset for runs by hand: every plain-C++ and io test (core, wire, io,
# headless, io faults). CI runs the whole suite (asan-all-build, asan-all-test).
asan_exes=(sins_core_tests sins_wire_tests sins_io_tests sins_headless_tests sins_reliability_tests)

asan_env() {
  # No strict_string_checks: it flags libxkbcommon-x11's legitimate strndup() of an unterminated
  # xcb reply buffer (inside QApplication's xcb plugin), so every GUI test would abort at start.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
}

asan_build() {
  cmake --preset asan >/dev/null
  cmake --build --preset asan --target "${asan_exes[@]}"
}
asan_test() {
  asan_env
  run_exes asan "${asan_exes[@]}"
}
asan_all_build() {
  cmake --preset asan >/dev/null
  cmake --build --preset asan # everything the suite runs (benchmarks are off in this preset)
}
asan_all_test() {
  asan_env
  # The asan test preset also sets SINS_TEST_SLOWDOWN (tests/integration/headless_test_support.hpp).
  ctest --preset asan -LE soak
}
# run_exes PRESET EXE...: each GoogleTest executable of build/PRESET/tests; all must pass.
run_exes() {
  local preset=$1 failed=() exe
  shift
  for exe in "$@"; do
    echo "== ${preset}: $exe"
    "build/$preset/tests/$exe" --gtest_brief=1 || failed+=("$exe")
  done
  if ((${#failed[@]})); then
    echo "${preset} runs that failed: ${failed[*]}" >&2
    return 1
  fi
  echo "${preset}: $# executables clean"
}
tsan_build() {
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan --target "${tsan_exes[@]}"
}
tsan_test() {
  export TSAN_OPTIONS="suppressions=$here/tsan.supp:halt_on_error=1:second_deadlock_stack=1"
  run_exes tsan "${tsan_exes[@]}"
}

case "$which" in
  asan-build) asan_build ;;
  asan-test) asan_test ;;
  tsan-build) tsan_build ;;
  tsan-test) tsan_test ;;
  asan-all-build) asan_all_build ;;
  asan-all-test) asan_all_test ;;
  asan) asan_build && asan_test ;;
  asan-all) asan_all_build && asan_all_test ;;
  tsan) tsan_build && tsan_test ;;
  *)
    echo "unknown sanitizer run '$which'" >&2
    exit 2
    ;;
esac
