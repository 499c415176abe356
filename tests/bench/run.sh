#!/bin/sh
# Reproduces every figure of docs/performance.md (issue 4 targets).
# Usage: tests/bench/run.sh [build-dir]   (default build-perf; configured Release, GUI off)
#   QUICK=1 tests/bench/run.sh   skips the 1e7 / 6 h EMDAV cases and the CSV/HDF5 loads
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=${1:-$ROOT/build-perf}
if [ ! -f "$B/build.ninja" ]; then
  cmake -S "$ROOT" -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGYROPRINT_BUILD_GUI=OFF
fi
ninja -C "$B" bench_emd bench_allan bench_emdav bench_io
BIN=$B/tests/bench
echo "== machine"; date -u; uptime; lscpu | grep -E 'Model name|^CPU\(s\)'; free -m | sed -n 2p
echo "== EMD / EEMD / CEEMDAN (median of 3; wall and process CPU)"
/usr/bin/time -f "bench_emd peak RSS %M KB" "$BIN/bench_emd" 3
echo "== oadev (median of 5 calls)"
"$BIN/bench_allan" oadev
echo "== full EMDAV (paper case, scaling 1e4..1e7, 6 h x 200 Hz, peak RSS)"
if [ "${QUICK:-0}" = 1 ]; then "$BIN/bench_emdav" --quick; else /usr/bin/time -f "bench_emdav peak RSS %M KB" "$BIN/bench_emdav"; fi
if [ "${QUICK:-0}" != 1 ]; then
  echo "== readers (1e7-line CSV, 1e7-double HDF5)"
  "$BIN/bench_io" 10000000 "${TMPDIR:-/tmp}"
fi
echo "== load after the run"; uptime
