#!/usr/bin/env bash
# Sanitizer and fuzzing runs of issue 6 (docs/reliability.md records the results and timings).
#
#   .ci/sanitizers.sh asan          ASan+UBSan build in build-asan, ctest of every core + CLI test
#   .ci/sanitizers.sh tsan          TSan build in build-tsan, ctest of the threaded tests
#                                   (EMD ensembles, Allan family, EMDAV, CLI)
#   .ci/sanitizers.sh fuzz [SECS]   libFuzzer build (clang) in build-fuzz, each target SECS s
#                                   (default 60) on a copy of its seed corpus
#   .ci/sanitizers.sh all [SECS]    the three in turn (the default when no mode is given)
#
# Environment: JOBS (default 2), GYROPRINT_SANITIZER_TESTS (ctest -R regex for asan, default all),
# GYROPRINT_TSAN_TESTS (regex for tsan). Exits non-zero on any test failure or fuzz finding.
# Needs what packaging/install-deps.sh installs (clang for the fuzz mode).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode="${1:-all}"
secs="${2:-60}"
jobs="${JOBS:-2}"
common=(-DGYROPRINT_BUILD_GUI=OFF -DGYROPRINT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo)
# Timing asserts of the bad-input tests (< 1 s per small file) are scaled under sanitizers.
export GYROPRINT_SLOW_FACTOR="${GYROPRINT_SLOW_FACTOR:-8}"
export QT_QPA_PLATFORM=offscreen

stamp() { date +%s; }
took() { echo "== $1 took $(( $(stamp) - $2 )) s"; }

run_asan() {
  local t0; t0=$(stamp)
  local b="$root/build-asan"
  cmake -S "$root" -B "$b" "${common[@]}" -DGYROPRINT_SANITIZE=ON
  cmake --build "$b" -j"$jobs"
  took "asan build" "$t0"
  local t1; t1=$(stamp)
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir "$b" --output-on-failure --timeout 1800 -j"$jobs" \
      ${GYROPRINT_SANITIZER_TESTS:+-R "$GYROPRINT_SANITIZER_TESTS"}
  took "asan ctest" "$t1"
}

run_tsan() {
  local t0; t0=$(stamp)
  local b="$root/build-tsan"
  cmake -S "$root" -B "$b" "${common[@]}" -DGYROPRINT_TSAN=ON
  local tests="${GYROPRINT_TSAN_TESTS:-tst_ensemble|tst_nbs14|tst_confidence|tst_emdav|tst_cli|tst_soak}"
  # Build only the test executables that run (and the CLI they call).
  local targets=(gyroprint-cli)
  for s in $(cd "$root/tests" && ls core/*/tst_*.cpp cli/tst_*.cpp 2>/dev/null); do
    n=$(basename "$s" .cpp)
    if [[ "$n" =~ ^($tests)$ ]]; then targets+=("$n"); fi
  done
  cmake --build "$b" -j"$jobs" --target "${targets[@]}"
  took "tsan build" "$t0"
  local t1; t1=$(stamp)
  # oneTBB is Debian's uninstrumented build: its own synchronisation is invisible to TSan,
  # so reports whose every frame is inside libtbb are suppressed (docs/reliability.md).
  printf 'race:libtbb.so\nrace:tbb::detail::r1::\nthread:libtbb.so\n' > "$b/tsan.supp"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$b/tsan.supp" \
    ctest --test-dir "$b" --output-on-failure --timeout 1800 -j"$jobs" -R "^($tests)\$"
  took "tsan ctest" "$t1"
}

run_fuzz() {
  local t0; t0=$(stamp)
  local b="$root/build-fuzz"
  cmake -S "$root" -B "$b" "${common[@]}" -DBUILD_TESTING=OFF -DGYROPRINT_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
  cmake --build "$b" -j"$jobs" --target fuzz_text_reader fuzz_hdf5_reader fuzz_cli_options fuzz_numeric
  took "fuzz build" "$t0"
  local fail=0
  for t in text_reader hdf5_reader cli_options numeric; do
    local work="$b/fuzz-work/$t"
    mkdir -p "$work/corpus" "$work/artifacts"
    cp -n "$root/tests/fuzz/corpus/$t/"* "$work/corpus/" 2>/dev/null || true
    local t1; t1=$(stamp)
    ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      "$b/tests/fuzz/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
        -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" \
        > "$work/log.txt" 2>&1 || fail=1
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|ERROR|SUMMARY" "$work/log.txt" | sed "s/^/fuzz_$t: /" || true
    ls "$work/artifacts" | sed "s/^/fuzz_$t artifact: /" || true
    took "fuzz_$t" "$t1"
  done
  return "$fail"
}

case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  fuzz) run_fuzz ;;
  all) run_asan; run_tsan; run_fuzz ;;
  *) echo "usage: $0 [asan|tsan|fuzz|all] [fuzz seconds]" >&2; exit 2 ;;
esac
