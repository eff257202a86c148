#!/usr/bin/env bash
# README command 2: install dependencies; prove that sins_core builds without Qt; build everything
# (warnings are errors) and run the whole test suite; run the reference firmware on an emulated
# Cortex-M4 (packaging/run-firmware-check.sh); build and check the Debian package; then the
# reliability phases (packaging/run-reliability.sh): the whole suite under ASan + UBSan, the io
# tests under TSan, and a short libFuzzer run of every fuzz target.
# Each phase prints one summary line (wall and CPU time); the first failure stops the script with
# a non-zero exit. docs/reliability.md lists the measured phase times.
set -euo pipefail
cd "$(dirname "$0")/.."
source packaging/phase.sh

bash packaging/install-deps.sh

run_phase "core without Qt" bash -c \
  'cmake --preset core-only >/dev/null && cmake --build --preset core-only && ctest --preset core-only'
run_phase "ci build" bash -c 'cmake --preset ci >/dev/null && cmake --build --preset ci'
run_phase "ci tests" ctest --preset ci
run_phase "firmware on QEMU" bash packaging/run-firmware-check.sh build/ci
run_phase "debian package" bash packaging/build-deb.sh build/ci
bash packaging/run-reliability.sh "${SINS_FUZZ_SECONDS:-30}"
print_phase_summary
