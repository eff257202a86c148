#!/usr/bin/env bash
# Runs one Qt Test executable on a real X server: the caller's display if there is one,
# otherwise a private Xvfb (software OpenGL through Mesa llvmpipe).
set -euo pipefail
# Under ASan (tests/reliability/sanitizers/run-sanitizers.sh sets ASAN_OPTIONS): unwind malloc
# stacks through Mesa's frame-pointer-less code, so the LeakSanitizer suppression of Mesa's
# driver state (lsan.supp) can see the libGLX_mesa frames.
if [ -n "${ASAN_OPTIONS:-}" ]; then
  export ASAN_OPTIONS="${ASAN_OPTIONS}:fast_unwind_on_malloc=0"
fi
if [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
if ! command -v xvfb-run >/dev/null; then
  echo "run-gui-test: no DISPLAY and no xvfb-run; run packaging/install-deps.sh" >&2
  exit 1
fi
export LIBGL_ALWAYS_SOFTWARE=1
exec xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX +render -noreset" "$@"
