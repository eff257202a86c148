#!/usr/bin/env bash
# Runs one Qt Test executable on a real X server: the caller's display if there is one,
# otherwise a private Xvfb (software OpenGL through Mesa llvmpipe).
set -euo pipefail
# Under ASan (ASAN_OPTIONS set by tests/reliability/sanitizers/run-sanitizers.sh) the Mesa
# software driver is preloaded into the test so it stays mapped: XCloseDisplay otherwise
# dlclose()s it and LeakSanitizer then sees the driver's live state as leaks of an unknown module.
# verify_asan_link_order=0: the preloaded driver comes before libasan in the library list.
run=("$@")
if [ -n "${ASAN_OPTIONS:-}" ]; then
  for dri in /usr/lib/*/dri/swrast_dri.so; do
    if [ -e "$dri" ]; then
      export ASAN_OPTIONS="${ASAN_OPTIONS}:verify_asan_link_order=0"
      run=(env "LD_PRELOAD=$dri${LD_PRELOAD:+:$LD_PRELOAD}" "$@")
      break
    fi
  done
fi
if [ -n "${DISPLAY:-}" ]; then
  exec "${run[@]}"
fi
if ! command -v xvfb-run >/dev/null; then
  echo "run-gui-test: no DISPLAY and no xvfb-run; run packaging/install-deps.sh" >&2
  exit 1
fi
export LIBGL_ALWAYS_SOFTWARE=1
exec xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX +render -noreset" "${run[@]}"
