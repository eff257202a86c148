#!/usr/bin/env bash
# The reliability phases of CI (packaging/run-tests.sh runs them after the ci phase; see
# docs/reliability.md). Each phase is timed and prints one summary line; the first failure fails
# the script with a non-zero exit:
#   asan build   everything the test suite runs, ASan + UBSan (-O1 -g1, -fno-sanitize-recover=all)
#   asan tests   the whole ctest suite but the soak run (unit, io faults, integration with the
#                ASan sins-studio and sins-sim, GUI under Xvfb), LeakSanitizer on
#   tsan build   only the io and io fault test executables (and their libraries)
#   tsan tests   sins_io_tests and sins_reliability_tests
#   fuzz build   the six libFuzzer targets (clang, ASan + UBSan)
#   fuzz run     each target SECONDS from its seed corpus (default 30)
# Usage: packaging/run-reliability.sh [SECONDS_PER_FUZZ_TARGET]
set -euo pipefail
cd "$(dirname "$0")/.."
source packaging/phase.sh
bash packaging/install-deps.sh
seconds="${1:-30}"
san=tests/reliability/sanitizers/run-sanitizers.sh

run_phase "asan build" bash "$san" asan-all-build
run_phase "asan tests" bash "$san" asan-all-test
run_phase "tsan build" bash "$san" tsan-build
run_phase "tsan tests" bash "$san" tsan-test
run_phase "fuzz build" bash tests/fuzz/run-fuzzers.sh --build-only
run_phase "fuzz run (6 x ${seconds} s)" bash tests/fuzz/run-fuzzers.sh --no-build "$seconds"
