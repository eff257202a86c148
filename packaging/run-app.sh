#!/usr/bin/env bash
# README command 1: install dependencies, build, and launch SINS Studio on its built-in simulated
# sensor. With no display it says so and runs the headless demo instead.
set -euo pipefail
cd "$(dirname "$0")/.."

bash packaging/install-deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev --target sins-studio sins-sim

app=build/dev/app/sins-studio
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$app" "$@"
fi
echo "run-app: no display (DISPLAY and WAYLAND_DISPLAY are unset): running the headless demo."
out="${SINS_DEMO_DIR:-build/dev/demo}"
mkdir -p "$out"
exec "$app" --headless demo --out-dir "$out"
