#!/bin/sh
# Reproduces every figure of docs/performance.md and redraws
# docs/images/scaling.svg from the SCALE lines the benchmarks print.
# Usage: tests/bench/run.sh [build-dir]   (default build-perf; configured Release, GUI off)
#   QUICK=1 tests/bench/run.sh   skips the 1e7 / 6 h cases, the CSV/HDF5 loads and the picture
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=${1:-$ROOT/build-perf}
if [ ! -f "$B/build.ninja" ]; then
  cmake -S "$ROOT" -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGYROPRINT_BUILD_GUI=OFF
fi
ninja -C "$B" bench_emd bench_emd_stop bench_allan bench_allan_extended bench_emdav bench_io gyroprint-cli
BIN=$B/tests/bench
LOG=$B/bench.log
: > "$LOG"
echo "== machine"; date -u; uptime; lscpu | grep -E 'Model name|^CPU\(s\)'; free -m | sed -n 2p
echo "== EMD / EEMD / CEEMDAN (median of 3; wall and process CPU)"
if [ "${QUICK:-0}" = 1 ]; then
  "$BIN/bench_emd" 3 --no-1e7 | tee -a "$LOG"
else
  /usr/bin/time -f "bench_emd peak RSS %M KB" "$BIN/bench_emd" 3 2>&1 | tee -a "$LOG"
  # Peak memory of the default-rule EMD of 1e6 samples on its own.
  /usr/bin/time -f "EMD default 1e6 alone: peak RSS %M KB" "$BIN/bench_emd" one 1e6 default 1 2>&1
fi
echo "== EMD 1e6 fixed 10 target: whole process, median of 5 EMD calls; the library's rule"
echo "   (two-thread sifts unless the machine is loaded), always two threads, one thread"
for split in 1 2 0; do
  /usr/bin/time -f "whole process: wall %e s, user %U s, sys %S s, peak RSS %M KB" \
    "$BIN/bench_emd" one 1e6 fixed 5 9 $split 2>&1
done
echo "== gyroprint-cli emd, 1e6 white-noise samples, HDF5 in and out: whole process"
H5IN=${TMPDIR:-/tmp}/gyroprint_bench_emd_1e6.h5
"$BIN/bench_emd" write-h5 "$H5IN" 1e6
# `product CASE CMD...`: the whole process's wall time (median of 3) against the target and the
# previous release's figure (tests/bench/previous_release.tsv); the summary is printed at the end.
SUMMARY=$B/bench-product.txt
: > "$SUMMARY"
product() {
  name=$1; shift
  walls=
  for _ in 1 2 3; do
    w=$( { /usr/bin/time -f "%e" "$@" >/dev/null 2>/dev/null; } 2>&1 | tail -1)
    walls="$walls $w"
  done
  median=$(printf '%s\n' $walls | sort -g | sed -n 2p)
  awk -v c="$name" -v m="$median" -F'\t' '$1 == c {
      printf "%-22s %6.3f s wall (median of 3)   target <= %s s: %s   previous release %s s: x%.2f\n",
             c, m, $2, (m <= $2 ? "met" : "NOT met"), $3, m / $3 }' \
    "$ROOT/tests/bench/previous_release.tsv" | tee -a "$SUMMARY"
}
for stop in fixed fixed-imf; do
  /usr/bin/time -f "cli emd --stop $stop: wall %e s, user %U s, sys %S s, peak RSS %M KB" \
    "$B/app/gyroprint-cli" emd "$H5IN" --stop $stop --output "${TMPDIR:-/tmp}/gyroprint_bench_emd_out.h5" 2>&1
done
product cli-emd-fixed "$B/app/gyroprint-cli" emd "$H5IN" --stop fixed \
  --output "${TMPDIR:-/tmp}/gyroprint_bench_emd_out.h5"
product cli-emd-default "$B/app/gyroprint-cli" emd "$H5IN" \
  --output "${TMPDIR:-/tmp}/gyroprint_bench_emd_out.h5"
rm -f "$H5IN" "${TMPDIR:-/tmp}/gyroprint_bench_emd_out.h5"
echo "== gyroprint-cli allan oadev, 1e7 samples from HDF5, octave taus: whole process"
H5BIG=${TMPDIR:-/tmp}/gyroprint_bench_allan_1e7.h5
"$BIN/bench_emd" write-h5 "$H5BIG" 1e7
product cli-allan-oadev-1e7 "$B/app/gyroprint-cli" allan "$H5BIG" --estimator oadev --taus octave
rm -f "$H5BIG"
echo "== EMD stop rules on white noise (docs/emd.md table; sifts/IMF, period ratio, IMF fraction)"
if [ "${QUICK:-0}" = 1 ]; then
  "$BIN/bench_emd_stop" 1e4,1e5 3
else
  "$BIN/bench_emd_stop" 1e4,1e5,1e6 3
fi
echo "== oadev (median of 5 calls)"
"$BIN/bench_allan" oadev
echo "== total and Theo estimators, 1e5 and 1e6, octave and all taus (20 s budget per case, then extrapolated)"
if [ "${QUICK:-0}" = 1 ]; then
  "$BIN/bench_allan_extended" 5 | tee -a "$LOG"
else
  "$BIN/bench_allan_extended" 20 | tee -a "$LOG"
fi
echo "== full EMDAV (paper case, 6 h x 200 Hz, scaling 1e4..1e7 default and fixed 10 sifts, peak RSS)"
if [ "${QUICK:-0}" = 1 ]; then
  "$BIN/bench_emdav" --quick | tee -a "$LOG"
else
  /usr/bin/time -f "bench_emdav peak RSS %M KB" "$BIN/bench_emdav" 2>&1 | tee -a "$LOG"
fi
if [ "${QUICK:-0}" != 1 ]; then
  echo "== readers (1e7-line CSV, 1e7-double HDF5)"
  "$BIN/bench_io" 10000000 "${TMPDIR:-/tmp}"
  echo "== scaling picture (process CPU seconds) -> docs/images/scaling.svg"
  series() { awk -v s="$1" '$1 == "SCALE" && $2 == s { printf "%s%s=%s", sep, $3, $4; sep = "," }' "$LOG"; }
  python3 "$ROOT/tests/bench/scaling_svg.py" "$ROOT/docs/images/scaling.svg" \
    "EMD fixed 10 sifts:$(series emd-fixed10)" "EMD default rule:$(series emd-default)" \
    "EMDAV fixed 10 sifts:$(series emdav-fixed10)" "EMDAV default rule:$(series emdav-default)"
fi
echo "== product paths: target and ratio to the previous release"
cat "$SUMMARY"
echo "== load after the run"; uptime
