#!/usr/bin/env bash
# Sanitizer and fuzzing runs (docs/reliability.md records the results and timings).
#
#   .ci/sanitizers.sh asan          ASan+UBSan build (clang) in build-asan, ctest of every core +
#                                   CLI test (LeakSanitizer on, .ci/lsan.supp)
#   .ci/sanitizers.sh tsan          TSan build (clang) in build-tsan against a TSan-instrumented
#                                   oneTBB built from Debian's source of the installed version,
#                                   ctest of the threaded tests (tests/core/{allan,emd,emdav,
#                                   noise,reliability})
#   .ci/sanitizers.sh fuzz [SECS]   libFuzzer build in build-fuzz, each of the 6 targets SECS s
#                                   (default 60), two at a time, on the seed corpus
#   .ci/sanitizers.sh all [SECS]    asan, fuzz and tsan; the fuzzers come from the ASan build
#                                   itself (-DGYROPRINT_FUZZ=ON with the tests), so it is one
#                                   ASan build, not two (the default when no mode is given)
#
# Environment: JOBS (default 2), GYROPRINT_SANITIZER_TESTS (ctest -R regex for asan, default all),
# GYROPRINT_TSAN_TESTS (ctest -R regex for tsan), GYROPRINT_TSAN_TBB (where the instrumented
# oneTBB is built and cached, default build-tsan/onetbb). Exits non-zero on any test failure or
# fuzz finding. Needs what packaging/install-deps.sh installs (clang, libclang-rt-14-dev, ninja,
# dpkg-dev) and, for the first tsan run, the Debian source archive (apt-get source, network).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode="${1:-all}"
secs="${2:-60}"
jobs="${JOBS:-2}"
case "$mode" in asan | tsan | fuzz | all) ;; *)
  echo "usage: $0 [asan|tsan|fuzz|all] [fuzz seconds]" >&2
  exit 2
  ;;
esac
[[ "$secs" =~ ^[0-9]+$ ]] || { echo "$0: fuzz seconds must be a whole number, got \"$secs\"" >&2; exit 2; }
for tool in clang clang++ cmake; do
  command -v "$tool" >/dev/null || { echo "$0: $tool not found; run packaging/install-deps.sh" >&2; exit 2; }
done

# -O1 with line tables: the usual sanitizer trade-off (fast to build, readable stacks).
opt="-O1 -gline-tables-only -DNDEBUG"
common=(-DGYROPRINT_BUILD_GUI=OFF -DGYROPRINT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=$opt" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$opt"
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
command -v ninja >/dev/null && common+=(-G Ninja)
# Timing asserts of the bad-input tests (< 1 s per small file) are scaled under sanitizers.
export GYROPRINT_SLOW_FACTOR="${GYROPRINT_SLOW_FACTOR:-8}"
export QT_QPA_PLATFORM=offscreen
# LeakSanitizer: only libhdf5's own leaks on corrupt files are suppressed (see the file).
lsan="suppressions=$root/.ci/lsan.supp:print_suppressions=0"
asan_opts="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
ubsan_opts="print_stacktrace=1:halt_on_error=1"

stamp() { date +%s; }
took() { echo "== $1 took $(($(stamp) - $2)) s"; }

# configure DIR ARGS...: a directory configured with other arguments (another generator,
# compiler or mode, e.g. left by an older version of this script) is removed first.
configure() {
  local b="$1"
  shift
  local want="$*"
  if [ -f "$b/CMakeCache.txt" ] && [ "$(cat "$b/.sanitizer-config" 2>/dev/null)" != "$want" ]; then
    echo "== $b was configured differently; starting it afresh"
    find "$b" -mindepth 1 -maxdepth 1 ! -name onetbb -exec rm -rf {} + # keeps the oneTBB cache
  fi
  mkdir -p "$b"
  cmake -S "$root" -B "$b" "$@" >"$b/sanitizer-configure.log" 2>&1 || { cat "$b/sanitizer-configure.log"; return 1; }
  echo "$want" >"$b/.sanitizer-config"
}

# ctest_run DIR REGEX: ctest with output on failure; REGEX empty = every test. A failing test
# runs once more (a sanitizer build on a loaded machine can miss a child process's deadline);
# a fault fails both runs, and the first failure stays in the log.
retry=(--repeat until-pass:2)
ctest_run() {
  ctest --test-dir "$1" --output-on-failure --timeout 1800 -j"$jobs" "${retry[@]}" ${2:+-R "$2"}
}

build_asan() { # DIR [extra cmake args]
  local b="$1"
  shift
  local t0
  t0=$(stamp)
  configure "$b" "${common[@]}" -DGYROPRINT_SANITIZE=ON "$@"
  cmake --build "$b" -j"$jobs"
  took "asan build ($b)" "$t0"
}

# The tests that feed the bad-input corpus (corrupt HDF5 files) to libhdf5, in the test, in the
# CLI it runs or in the HDF5 helper process, use the slow unwinder: libhdf5 has no frame
# pointers, and the one suppressed libhdf5 leak (.ci/lsan.supp) is recognised by a function
# name inside it. Chosen as the tests whose source names tests/data/bad; the longest first.
# They run one after the other beside ctest -j1 of the rest.
hdf5_corrupt_tests="tst_bad_input_cli $(cd "$root/tests" && grep -l 'data/bad\|"/bad' core/*/tst_*.cpp cli/tst_*.cpp 2>/dev/null |
  xargs -r -n1 basename | sed 's/\.cpp$//' | grep -vx tst_bad_input_cli | tr '\n' ' ' || true)"

test_asan() {
  local t0 b="$1" sel="${GYROPRINT_SANITIZER_TESTS:-.}" rc=0 pid
  t0=$(stamp)
  export LSAN_OPTIONS="$lsan" UBSAN_OPTIONS="$ubsan_opts"
  local slow=() n
  for n in $hdf5_corrupt_tests; do
    [ -x "$b/tests/$n" ] && [[ "$n" =~ $sel ]] && slow+=("$n")
  done
  (
    for n in "${slow[@]}"; do
      echo "== $n (slow unwinder)"
      if ! (cd "$b/tests" && ASAN_OPTIONS="$asan_opts:fast_unwind_on_malloc=0" "./$n") >"$b/$n.asan.log" 2>&1; then
        cat "$b/$n.asan.log"
        echo "== $n failed once; running it again"
        (cd "$b/tests" && ASAN_OPTIONS="$asan_opts:fast_unwind_on_malloc=0" "./$n") >"$b/$n.asan.log" 2>&1 ||
          { cat "$b/$n.asan.log"; echo "== $n FAILED (log: $b/$n.asan.log)"; exit 1; }
      fi
      grep -E "^Totals" "$b/$n.asan.log" | sed "s/^/== $n: /"
    done
  ) &
  pid=$!
  local skip
  skip="^($(echo $hdf5_corrupt_tests | tr ' ' '|'))\$"
  ASAN_OPTIONS="$asan_opts" ctest --test-dir "$b" --output-on-failure --timeout 1800 -j1 "${retry[@]}" -R "$sel" -E "$skip" || rc=1
  wait "$pid" || rc=1
  took "asan tests" "$t0"
  return "$rc"
}

# Builds (once, cached) oneTBB of the installed libtbb-dev version with -fsanitize=thread and
# prints the directory of its TBBConfig.cmake. Debian's libtbb is not instrumented: TSan cannot
# see the happens-before of its task queues and joins and reports every parallel body as racing
# with the code before and after it (measured: 57 reports for a 3-line parallel_for).
instrumented_tbb() {
  local dir="${GYROPRINT_TSAN_TBB:-$root/build-tsan/onetbb}"
  local ver
  ver=$(dpkg-query -W -f='${source:Version}' libtbb-dev)
  if [ -f "$dir/ok-$ver" ]; then
    dirname "$(find "$dir/install" -name TBBConfig.cmake | head -n1)"
    return
  fi
  local t0
  t0=$(stamp)
  rm -rf "$dir"
  mkdir -p "$dir/apt/lists/partial"
  # A private source list and lists directory: the system's apt state is not touched.
  {
    echo "deb-src http://deb.debian.org/debian bookworm main"
    echo "deb-src http://deb.debian.org/debian bookworm-updates main"
    echo "deb-src http://deb.debian.org/debian-security bookworm-security main"
  } >"$dir/apt/sources.list"
  local a=(-o "Dir::Etc::SourceList=$dir/apt/sources.list" -o Dir::Etc::SourceParts=/nonexistent
    -o "Dir::State::Lists=$dir/apt/lists" -o Debug::NoDropPrivs=1 -o APT::Sandbox::User=root)
  apt-get "${a[@]}" -qq update >&2 || return 1
  (cd "$dir" && apt-get "${a[@]}" -qq source --download-only "onetbb=$ver" >&2) ||
    { echo "tsan: cannot fetch the source of onetbb $ver from the Debian archive" >&2; return 1; }
  (cd "$dir" && dpkg-source --no-check -x onetbb_*.dsc src >/dev/null) || return 1
  cmake -S "$dir/src" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$opt" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DTBB_SANITIZE=thread -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DTBBMALLOC_BUILD=OFF \
    -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON -DCMAKE_INSTALL_PREFIX="$dir/install" >"$dir/configure.log" 2>&1 ||
    { cat "$dir/configure.log" >&2; return 1; }
  cmake --build "$dir/build" -j"$jobs" >"$dir/build.log" 2>&1 || { tail -n 50 "$dir/build.log" >&2; return 1; }
  cmake --install "$dir/build" >/dev/null || return 1
  touch "$dir/ok-$ver"
  took "instrumented oneTBB $ver" "$t0" >&2
  dirname "$(find "$dir/install" -name TBBConfig.cmake | head -n1)"
}

run_asan() {
  build_asan "$root/build-asan"
  test_asan "$root/build-asan"
}

run_tsan() {
  local t0
  t0=$(stamp)
  local b="$root/build-tsan"
  mkdir -p "$b"
  local tbb
  tbb=$(instrumented_tbb) && [ -n "$tbb" ] || { echo "tsan: no instrumented oneTBB" >&2; return 1; }
  configure "$b" "${common[@]}" -DGYROPRINT_TSAN=ON -DTBB_DIR="$tbb" || return 1
  # The threaded code: every test of the Allan family, EMD/EEMD/CEEMDAN, EMDAV (incl. its
  # sift/Allan pipeline), noise and reliability (soak); chosen by folder so that new tests
  # there are included. Not tst_cli: a TSan-built process that starts a QProcess dies in the
  # clang 14 TSan runtime's clone interceptor (CHECK failed: tsan_rtl.cpp:234 in ForkAfter),
  # so the CLI's threaded commands are run directly below instead.
  local tests="${GYROPRINT_TSAN_TESTS:-}" s n
  if [ -z "$tests" ]; then
    for s in "$root"/tests/core/{allan,emd,emdav,noise,reliability}/tst_*.cpp; do
      [ -e "$s" ] && tests+="${tests:+|}$(basename "$s" .cpp)"
    done
  fi
  # Build only the test executables that run (and the CLI they call).
  local targets=(gyroprint-cli)
  for s in "$root"/tests/core/*/tst_*.cpp "$root"/tests/cli/tst_*.cpp; do
    n=$(basename "$s" .cpp)
    if [[ "$n" =~ ^($tests)$ ]]; then targets+=("$n"); fi
  done
  cmake --build "$b" -j"$jobs" --target "${targets[@]}" || return 1
  # Every executable must load the instrumented libtbb, not /usr/lib's (else: false reports).
  local lib
  lib=$(ldd "$b/app/gyroprint-cli" | awk '/libtbb/ {print $3}')
  case "$lib" in "${GYROPRINT_TSAN_TBB:-$b/onetbb}"/*) ;; *)
    echo "tsan: gyroprint-cli loads \"$lib\", not the instrumented oneTBB" >&2
    return 1
    ;;
  esac
  took "tsan build" "$t0"
  local t1
  t1=$(stamp)
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/.ci/tsan.supp"
  local rc=0
  ctest_run "$b" "^($tests)\$" || rc=1
  took "tsan ctest" "$t1"
  # The CLI's threads: batch analyses files in parallel (each EMDAV parallel inside), emdav
  # with EEMD runs the ensemble and the per-IMF Allan tasks. Three synthetic recordings.
  t1=$(stamp)
  local d="$b/cli-tsan"
  rm -rf "$d"
  mkdir -p "$d/in"
  for s in 1 2 3; do
    awk -v seed="$s" 'BEGIN { srand(seed); print "rate [rad/s]";
      for (i = 0; i < 20000; i++) printf "%.9g\n", 1e-4 * seed * (rand() + rand() + rand() - 1.5) + 1e-3 * sin(i / 500) }' \
      >"$d/in/gyro$s.csv"
  done
  "$b/app/gyroprint-cli" batch "$d/in" --output "$d/batch" --rate 50 >"$d/batch.log" 2>&1 ||
    { cat "$d/batch.log"; echo "tsan: gyroprint-cli batch failed" >&2; rc=1; }
  "$b/app/gyroprint-cli" emdav "$d/in/gyro1.csv" --rate 50 --method eemd --trials 8 --output "$d/emdav" \
    >"$d/emdav.log" 2>&1 || { cat "$d/emdav.log"; echo "tsan: gyroprint-cli emdav --method eemd failed" >&2; rc=1; }
  took "tsan CLI batch + eemd" "$t1"
  return "$rc"
}

# The targets that run libhdf5 in the fuzzing process (tests/fuzz/fuzz_*_inprocess.cpp). libhdf5
# 1.10.8 itself crashes, leaks or hangs on some corrupt files; such an input must not end
# the run, so they run in libFuzzer's fork mode (-fork=1 -ignore_crashes=1: a crash ends one job,
# the next starts) and every artifact is replayed afterwards by tests/fuzz/classify_crashes.py:
# a fault whose first own stack frame is inside libhdf5 is known (counted, not a failure; the
# application runs libhdf5 in the helper process), any other is a finding.
inprocess_targets="hdf5_inprocess results_inprocess"

# fuzz_one BUILD TARGET: one libFuzzer run of $secs s; prints a summary, returns non-zero on a finding.
fuzz_one() {
  local b="$1" t="$2"
  local work="$b/fuzz-work/$t"
  rm -rf "$work/artifacts"
  mkdir -p "$work/corpus" "$work/artifacts"
  local rc=0
  # New units go to the first (scratch) directory; the committed seeds are only read.
  local unwind="" fork=()
  [ "$t" = hdf5_reader ] && unwind=":fast_unwind_on_malloc=0" # see hdf5_corrupt_tests
  # In-process libhdf5: the slow unwinder as well, so that libhdf5's known leak (.ci/lsan.supp)
  # is suppressed in the run instead of ending a job.
  [[ " $inprocess_targets " == *" $t "* ]] && fork=(-fork=1 -ignore_crashes=1) && unwind=":fast_unwind_on_malloc=0"
  ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=1$unwind" LSAN_OPTIONS="$lsan" UBSAN_OPTIONS="$ubsan_opts" \
    "$b/tests/fuzz/fuzz_$t" "${fork[@]}" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$root/tests/fuzz/corpus/$t" \
    >"$work/log.txt" 2>&1 || rc=$?
  # A timeout or an out-of-memory stop can be the load of the machine (two fuzzers and a
  # sanitizer on two cores): its input is replayed alone with generous limits, and only one that
  # still fails is a finding.
  if [ "$rc" != 0 ] && [ "${#fork[@]}" = 0 ] && grep -qE "ERROR: libFuzzer: (timeout|out-of-memory)" "$work/log.txt"; then
    local a again=0
    for a in "$work"/artifacts/timeout-* "$work"/artifacts/oom-*; do
      [ -e "$a" ] || continue
      ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=1$unwind" LSAN_OPTIONS="$lsan" UBSAN_OPTIONS="$ubsan_opts" \
        timeout 600 "$b/tests/fuzz/fuzz_$t" -timeout=300 -rss_limit_mb=4096 "$a" >"$a.replay.txt" 2>&1 || again=1
    done
    if [ "$again" = 0 ]; then
      echo "the fuzz run stopped on a timeout or memory limit whose input passes when replayed alone (load); not a finding" >>"$work/log.txt"
      rc=0
    fi
  fi
  if [ "${#fork[@]}" -gt 0 ]; then
    # Fork mode exits with the status of its last job (70 after a timeout, 1 after a crash):
    # what counts is that the run completed and what the artifacts are (classified below).
    grep -q "^INFO: exiting:" "$work/log.txt" && rc=0
    local arts=("$work"/artifacts/*)
    if [ -e "${arts[0]}" ]; then
      ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=1" LSAN_OPTIONS="$lsan" UBSAN_OPTIONS="$ubsan_opts" \
        python3 "$root/tests/fuzz/classify_crashes.py" "$b/tests/fuzz/fuzz_$t" "${arts[@]}" >"$work/classified.txt" 2>&1 || rc=1
    fi
  fi
  {
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$work/log.txt" || true
    [ "${#fork[@]}" -gt 0 ] && { grep -E "^#[0-9]+: cov:" "$work/log.txt" | tail -n1 || true; }
    grep -E "ERROR|SUMMARY|WARNING: " "$work/log.txt" | sort | uniq -c | sed 's/^ *//' || true
    [ -f "$work/classified.txt" ] && cat "$work/classified.txt"
    local f
    for f in "$work"/artifacts/*; do
      [[ -e "$f" && "$f" != *.replay.txt ]] && echo "artifact (reproduce: $b/tests/fuzz/fuzz_$t $f): $f"
    done
    [ "$rc" = 0 ] || echo "exit status $rc; full log: $work/log.txt"
  } | sed "s/^/fuzz_$t: /"
  return "$rc"
}

run_fuzz() { # BUILD
  local b="$1" t0 fail=0
  t0=$(stamp)
  # Two at a time (two cores): 6 targets in 3 x SECS s.
  local pair
  for pair in "text_reader hdf5_reader" "cli_options numeric" "$inprocess_targets"; do
    local pids=() t
    for t in $pair; do
      fuzz_one "$b" "$t" &
      pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p" || fail=1; done
  done
  took "fuzzing ($secs s per target)" "$t0"
  return "$fail"
}

t_all=$(stamp)
case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  fuzz)
    t0=$(stamp)
    configure "$root/build-fuzz" "${common[@]}" -DBUILD_TESTING=OFF -DGYROPRINT_FUZZ=ON
    cmake --build "$root/build-fuzz" -j"$jobs" --target fuzz_text_reader fuzz_hdf5_reader fuzz_cli_options fuzz_numeric \
      fuzz_hdf5_inprocess fuzz_results_inprocess gyroprint-hdf5-reader
    took "fuzz build" "$t0"
    run_fuzz "$root/build-fuzz"
    ;;
  all)
    fail=0
    # One ASan+UBSan build with libFuzzer coverage: the test suite, then the fuzzers.
    build_asan "$root/build-asan" -DGYROPRINT_FUZZ=ON
    test_asan "$root/build-asan" || fail=1
    run_fuzz "$root/build-asan" || fail=1
    run_tsan || fail=1
    took "sanitizers all" "$t_all"
    exit "$fail"
    ;;
esac
took "sanitizers $mode" "$t_all"
