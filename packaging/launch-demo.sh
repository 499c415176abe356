#!/usr/bin/env bash
# Sets up, builds and starts Gyroprint on its bundled demo recordings (FOG vs MEMS).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/packaging/build.sh"
build="${GYROPRINT_BUILD_DIR:-$root/build}"
if [ -x "$build/app/gui/gyroprint" ]; then
  if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "launch-demo: no display; writing a screenshot instead: $root/gyroprint-demo.png"
    exec xvfb-run -a -s "-screen 0 1920x1200x24" env QT_XCB_GL_INTEGRATION=xcb_glx \
      "$build/app/gui/gyroprint" --demo --screenshot "$root/gyroprint-demo.png"
  fi
  exec env QT_XCB_GL_INTEGRATION=xcb_glx "$build/app/gui/gyroprint" --demo
fi
# Without the GUI: the command-line analysis of the demo recordings.
for gyro in fog_demo mems_demo; do
  out="$root/out/$gyro"
  "$build/app/gyroprint-cli" emdav "$root/resources/demo/$gyro.csv" --output "$out"
  echo "== $gyro: $out/coefficients.csv"
  cat "$out/coefficients.csv"
done
