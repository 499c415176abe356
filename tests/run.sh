#!/usr/bin/env bash
# Sets up, builds and runs the whole Gyroprint test suite (README's test command; CI runs it).
# GUI tests need an X server: one Xvfb is started here for the whole suite.
# Built with warnings as errors (GYROPRINT_STRICT): the same tree is packaged by CI.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/packaging/build.sh" -DGYROPRINT_STRICT=ON "$@"
build="${GYROPRINT_BUILD_DIR:-$root/build}"

xvfb_pid=""
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT
if [ -z "${DISPLAY:-}" ]; then
  for n in $(seq 90 130); do
    if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then
      Xvfb ":$n" -screen 0 1920x1200x24 -nolisten tcp >/dev/null 2>&1 &
      xvfb_pid=$!
      export DISPLAY=":$n"
      break
    fi
  done
  for _ in $(seq 1 50); do [ -e "/tmp/.X11-unix/X${DISPLAY#:}" ] && break; sleep 0.1; done
fi
export QT_XCB_GL_INTEGRATION=xcb_glx
ctest --test-dir "$build" --output-on-failure --timeout 600 -j2
