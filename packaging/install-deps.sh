#!/usr/bin/env bash
# Installs every build, test and packaging dependency of SINS Studio from Debian 12 packages.
# Idempotent: packages already present are skipped, and nothing is printed when all are there.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev clang-format
  # libraries
  libeigen3-dev qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev
  qt6-serialport-dev qt6-svg-dev libgl1-mesa-dev
  # tests and benchmarks
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  # GUI tests under a real X server, software OpenGL
  xvfb xauth libgl1-mesa-dri libglx-mesa0 mesa-utils qt6-qpa-plugins fonts-dejavu-core
  # reference firmware: Cortex-M cross compiler, its C library, the emulator
  gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
  # packaging checks
  lintian appstream desktop-file-utils dpkg-dev file imagemagick librsvg2-bin
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: need root to install: ${missing[*]}" >&2
  echo "install-deps: run 'sudo $0'" >&2
  exit 1
fi

echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
