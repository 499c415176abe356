#!/usr/bin/env python3
"""Writes the corrupt EMDAV results files of tests/data/bad/results/ (goal: a results
file corrupt beyond its first probe must not crash the GUI that reopens it).

    python3 tests/data/bad/results/generate.py                       # from the committed results_valid.h5
    python3 tests/data/bad/results/generate.py --cli build/app/gyroprint-cli   # first rewrite results_valid.h5

results_valid.h5 is what `gyroprint-cli emdav valid_canonical.csv --results` writes (256 samples,
100 Hz, 6 levels, IMFs kept). Every other file is a copy of it, truncated or with bytes
overwritten at places found with h5ls / h5dump (hdf5-tools): object headers and the raw data of
chosen datasets, all past /gyroprint, so the first probe (/gyroprint@kind) still succeeds and the
fault is met later in the read. Deterministic. Not written here: results_libhdf5_*_fuzz.h5, the
fuzz findings of fuzz_results_inprocess on which libhdf5 1.10.8 itself overflows a heap buffer
(H5HG_read), reads through a bad pointer (results_libhdf5_segv_fuzz.h5) or loops
(H5HG / H5C_protect) while reading a string attribute (docs/reliability.md).
What each file must do: expectations.tsv here
(read by tests/core/io/tst_results_corrupt.cpp and tests/cli/tst_bad_input_cli.cpp).
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VALID = os.path.join(HERE, "results_valid.h5")


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def object_header(path, obj):
    """File offset of an object's header (h5ls -v: "Location: 1:OFFSET")."""
    out = run("h5ls", "-v", path + obj)
    return int(re.search(r"Location:\s+\d+:(\d+)", out).group(1))


def data_offset(path, ds):
    """File offset of a contiguous dataset's raw data (h5dump -p -H: "OFFSET N")."""
    out = run("h5dump", "-p", "-H", "-d", ds, path)
    return int(re.search(r"OFFSET (\d+)", out).group(1))


def regenerate_valid(cli):
    with tempfile.TemporaryDirectory() as tmp:
        # Run from tests/data/bad so that the stored source is the relative "valid_canonical.csv".
        subprocess.run([os.path.abspath(cli), "emdav", "valid_canonical.csv", "--results", VALID,
                        "--output", os.path.join(tmp, "out")], cwd=os.path.dirname(HERE), check=True)


def main():
    if "--cli" in sys.argv:
        regenerate_valid(sys.argv[sys.argv.index("--cli") + 1])
    base = open(VALID, "rb").read()

    def variant(name, edits=(), cut=None):
        b = bytearray(base if cut is None else base[:cut])
        for off, data in edits:
            b[off:off + len(data)] = data
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(bytes(b))

    hdr = lambda o: object_header(VALID, o)
    dat = lambda d: data_offset(VALID, d)
    nan = struct.pack("<d", float("nan"))
    # Truncations: libhdf5 compares the file size with the end-of-file address stored in the
    # superblock, so any cut is caught when the file is opened (the first probe).
    variant("results_truncated_60.h5", cut=len(base) * 6 // 10)
    variant("results_truncated_last_byte.h5", cut=len(base) - 1)
    # Object headers zeroed (32 bytes from the header's start): the dataset cannot be opened.
    variant("results_adev_header_zeroed.h5", [(hdr("/results/adev"), bytes(32))])
    variant("results_taus_header_zeroed.h5", [(hdr("/results/taus"), bytes(32))])
    # The IMFs are optional (files written without them), but a corrupt IMF dataset is an error.
    variant("results_imfs_header_zeroed.h5", [(hdr("/results/imfs"), bytes(32))])
    # The /results group's own header: the attributes and the links to every dataset.
    variant("results_group_header_zeroed.h5", [(hdr("/results"), bytes(64))])
    # Raw data: values that are not what the dataset holds (casting them would be undefined).
    variant("results_ms_nan.h5", [(dat("/results/ms"), nan * 8)])
    variant("results_ms_huge.h5", [(dat("/results/ms") + 8, struct.pack("<d", 1e300))])
    variant("results_taus_inf.h5", [(dat("/results/taus") + 24, struct.pack("<d", float("inf")))])
    variant("results_alpha_nan.h5", [(dat("/results/alpha"), nan)])
    variant("results_nterms_negative.h5", [(dat("/results/n_terms"), struct.pack("<d", -3.0))])
    variant("results_imf_info_huge.h5", [(dat("/results/imf_info"), struct.pack("<d", 3e9))])
    # The sample rate attribute (~100 Hz) replaced by NaN. A version-1 attribute message: name
    # padded to 16 bytes, the float datatype (24 bytes), the scalar dataspace (8), the value.
    i = base.index(b"sample_rate_hz\0") + 16 + 24 + 8
    assert abs(struct.unpack("<d", base[i:i + 8])[0] - 100.0) < 1e-9, "layout of the rate attribute changed"
    variant("results_rate_nan.h5", [(i, nan)])
    # One byte in 61 inverted from the first dataset header on (past /gyroprint and /results).
    start = min(hdr(d) for d in ("/results/taus", "/results/ms", "/results/adev"))
    variant("results_sprinkled.h5", [(o, bytes([base[o] ^ 0xFF])) for o in range(start, len(base), 61)])


if __name__ == "__main__":
    main()
