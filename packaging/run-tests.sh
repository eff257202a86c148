#!/usr/bin/env bash
# README command 2: install dependencies, build everything (warnings are errors), prove that
# sins_core builds without Qt, and run the whole test suite. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."

bash packaging/install-deps.sh

echo "== core without Qt (SINS_WITH_QT=OFF)"
cmake --preset core-only >/dev/null
cmake --build --preset core-only
ctest --preset core-only

echo "== full build"
cmake --preset ci >/dev/null
cmake --build --preset ci
echo "== test suite (unit, integration, gui under Xvfb)"
ctest --preset ci

echo "== Debian package: build, lintian, install, run the installed binaries"
bash packaging/build-deb.sh build/ci
