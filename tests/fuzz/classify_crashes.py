#!/usr/bin/env python3
"""Replays libFuzzer artifacts of the in-process HDF5 targets and sorts them into known libhdf5
faults and findings (.ci/sanitizers.sh, docs/reliability.md section 5).

    classify_crashes.py FUZZ_BINARY ARTIFACT...

fuzz_hdf5_inprocess and fuzz_results_inprocess run libhdf5 in the fuzzing process, and Debian's
libhdf5 1.10.8 crashes, leaks or hangs on some corrupt files by itself. They run with
-fork=1 -ignore_crashes=1, so such an input ends one fuzzing job, not the run; its artifact is
replayed here with the full (slow) unwinder. Verdict per artifact, from the first stack frame
that is not the sanitizer runtime or an allocator:
  known-libhdf5  the frame is inside libhdf5 (for a leak report: every leaked block's frame):
                 libhdf5's own fault; the application runs libhdf5 in the helper process
                 gyroprint-hdf5-reader, which turns it into an InputError
  FINDING        anywhere else (Gyroprint's code, the harness): exit status 1
  not-reproduced the replay exits 0 (timing-dependent), or is killed after 60 s without any
                 report (no stack to judge by); reported, not a failure
Frames in libc and libstdc++ (memcpy, string functions) are skipped: their caller decides.
"""
import os
import re
import subprocess
import sys

FRAME = re.compile(r"^\s*#\d+ 0x[0-9a-f]+ (?:in (\S+) )?(.*)$")
SKIP = ("__asan", "__interceptor_", "__sanitizer", "__lsan", "__ubsan", "compiler-rt", "libclang_rt",
        "libFuzzer", "fuzzer::", "sysdeps/", "/libc.so", "/libc-", "/libstdc++")
ALLOC = {"malloc", "calloc", "realloc", "free", "operator", "aligned_alloc", "posix_memalign", "strdup"}


def first_own_frame(frames):
    for fn, where in frames:
        name = fn or ""
        if any(s in name or s in where for s in SKIP) or name in ALLOC or name.startswith("operator"):
            continue
        return name, where
    return None


def stacks(log):
    """Each stack trace of the report, as [(function, location)]."""
    out, cur = [], []
    for line in log.splitlines():
        m = FRAME.match(line)
        if m:
            cur.append((m.group(1), m.group(2)))
        elif cur:
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return out


def classify(binary, artifact):
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":fast_unwind_on_malloc=0:symbolize=1"
    try:
        # The fuzz run's memory limits: an out-of-memory then stops in the malloc hook with the
        # allocating stack (without them libFuzzer's RSS thread reports it at main, no owner).
        r = subprocess.run([binary, "-timeout=10", "-rss_limit_mb=2048", "-malloc_limit_mb=1024", artifact], env=env, capture_output=True, text=True, errors="replace", timeout=60)
        log, rc = r.stderr + r.stdout, r.returncode
    except subprocess.TimeoutExpired as e:
        # libFuzzer's own -timeout did not stop it (a loop where its alarm cannot report): no
        # stack to judge by, so it is reported, not counted.
        log = (e.stderr or b"").decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return "not-reproduced", "replay killed after 60 s without a report", log
    if rc == 0:
        return "not-reproduced", "replay exits 0", log
    st = stacks(log)
    if "LeakSanitizer" in log:
        # The first stack after each "Direct/Indirect leak" line.
        blocks = re.split(r"\n(?:Direct|Indirect) leak of ", log)[1:]
        tops = [first_own_frame(stacks(b)[0]) if stacks(b) else None for b in blocks]
        if tops and all(t and "libhdf5" in t[1] for t in tops):
            return "known-libhdf5", "leak inside libhdf5: " + (tops[0][0] or tops[0][1]), log
        bad = next((t for t in tops if not (t and "libhdf5" in t[1])), None)
        return "FINDING", "leak: " + (" ".join(bad) if bad else "no stack"), log
    top = first_own_frame(st[0]) if st else None
    if top and "libhdf5" in top[1]:
        return "known-libhdf5", (top[0] or "?") + " " + top[1], log
    headline = next((l for l in log.splitlines() if "ERROR:" in l or "runtime error:" in l), "exit status %d" % rc)
    return "FINDING", headline.strip() + (" at " + " ".join(x for x in top if x) if top else ""), log


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    binary, found = sys.argv[1], 0
    for a in sys.argv[2:]:
        verdict, what, log = classify(binary, a)
        print("%s: %s: %s" % (verdict, os.path.basename(a), what))
        with open(a + ".replay.txt", "w") as f:
            f.write(log)
        found += verdict == "FINDING"
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
