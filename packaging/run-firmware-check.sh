#!/usr/bin/env bash
# The reference firmware on an emulated Cortex-M4 (docs/firmware.md, "QEMU port"): cross-builds
# the mps2-an386 port with arm-none-eabi-gcc -Os -Wall -Wextra -Werror (prints flash and RAM),
# then runs it in qemu-system-arm with UART0 on a pseudo-terminal and checks, with the ci
# build's sins-studio: monitor --duration 10 --record decodes >= 99.9 % of the frames the
# firmware reports sending with 0 CRC errors, a calibration upload reads back bit for bit, and
# fuse on the recording gives the simulated attitude within 1 degree.
# Usage: packaging/run-firmware-check.sh [BUILD_DIR (default build/ci)]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/ci}"
out="$build/firmware/mps2-an386"
make -s -C firmware/ports/qemu-mps2-an386 BUILD="$PWD/$out"
cmake --build "$build" --target sins_firmware_qemu_check
"$build/tests/sins_firmware_qemu_check" "$out/sins_fw_mps2_an386.elf" "$out/check"
