#!/usr/bin/env python3
"""Writes the hostile-input corpus of tests/data/bad/.

    python3 tests/data/bad/generate.py            # rewrite the small committed files
    python3 tests/data/bad/generate.py --big DIR  # also write big_2gb.csv (2 GiB) into DIR

The small files are committed; this script is their source of truth. The HDF5 files are
written by make_hdf5.c (compiled here with h5cc) so that every HDF5 fault -- missing dataset,
string type, rank 3, no sample rate, truncation, corrupt bytes -- is made on purpose and not
by hand. Every output is deterministic (fixed LCG, no time stamps, no random module).

What each file must do is listed in expectations.tsv (read by tests/cli/tst_bad_input_cli.cpp)
and in docs/reliability.md.
"""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


class Lcg:
    """Deterministic uniform numbers in [-1, 1) (Park-Miller, as NBS14)."""

    def __init__(self, seed=1234567890):
        self.n = seed

    def __call__(self):
        self.n = (16807 * self.n) % 2147483647
        return 2.0 * self.n / 2147483647.0 - 1.0


def rates(n, seed=1234567890, scale=0.01):
    g = Lcg(seed)
    return [scale * g() for _ in range(n)]


def g17(v):
    return repr(float(v))  # shortest round-trip repr, parses back to the same double


def write(name, data, mode="w"):
    path = os.path.join(HERE, name)
    if isinstance(data, str):
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(data)
    else:
        with open(path, "wb") as f:
            f.write(data)


# ---- the canonical valid recording and its unusual-but-valid spellings ------------------------
N_VALID = 256
RATE_HZ = 100.0
TIMES = [i / RATE_HZ for i in range(N_VALID)]
VALUES = rates(N_VALID)


def canonical():
    lines = ["time,gyro_x"] + [f"{g17(t)},{g17(v)}" for t, v in zip(TIMES, VALUES)]
    return "\n".join(lines) + "\n"


def valid_unusual():
    rows = list(zip(TIMES, VALUES))
    out = {}
    out["valid_canonical.csv"] = canonical()
    out["valid_bom.csv"] = "\ufeff" + canonical()
    out["valid_crlf.csv"] = canonical().replace("\n", "\r\n")
    out["valid_trailing_blank_lines.csv"] = canonical() + "\n\n   \n\t\n\n"
    out["valid_tabs.tsv"] = "time\tgyro_x\n" + "".join(f"{g17(t)}\t{g17(v)}\n" for t, v in rows)
    out["valid_comments.csv"] = (
        "# Gyroprint corpus: comment lines before, inside and after the data\n"
        "// logger v1.2, static test\n"
        "time,gyro_x\n"
        + "".join(
            (f"# block {i // 64}\n" if i % 64 == 0 and i else "") + f"{g17(t)},{g17(v)}\n"
            for i, (t, v) in enumerate(rows)
        )
        + "// end of file\n"
    )
    out["valid_exponents.csv"] = "time,gyro_x\n" + "".join(
        f"{t:.16e},{v:.16E}\n" for t, v in rows
    )
    out["valid_leading_plus.csv"] = "time,gyro_x\n" + "".join(
        f"{'+' if t > 0 else ''}{g17(t)},{'+' if v >= 0 else ''}{g17(v)}\n" for t, v in rows
    )
    out["valid_spaces_around.csv"] = "time , gyro_x\n" + "".join(
        f"  {g17(t)} ,\t{g17(v)}  \n" for t, v in rows
    )
    # Classic Mac OS line ends (CR alone); a delimiter ending every line (Excel, loggers); a
    # Latin-1 degree sign in the header (deg/s, the default unit, so the output is unchanged).
    out["valid_cr_only.csv"] = canonical().replace("\n", "\r")
    out["valid_trailing_delimiter.csv"] = canonical().replace("\n", ",\n")
    out["valid_latin1_header.csv"] = canonical().replace("gyro_x", "gyro_x [\u00b0/s]", 1).encode("latin-1")
    return out


# ---- bad text files ---------------------------------------------------------------------------
def bad_text():
    b = {}
    data = [f"{g17(t)},{g17(v)}" for t, v in zip(TIMES, VALUES)]
    hdr = "time,gyro_x"

    def body(lines):
        return "\n".join([hdr] + lines) + "\n"

    b["empty.csv"] = ""
    b["only_blank_lines.csv"] = "\n\n  \n\t\n"
    b["only_comments.csv"] = "# nothing here\n// nor here\n"
    b["header_only.csv"] = hdr + "\n"
    b["header_only_no_newline.csv"] = hdr
    g = Lcg(99)
    b["binary_garbage.bin"] = bytes(int((g() + 1) * 127.99) for _ in range(4096))
    # Garbage without NUL bytes: high-bit bytes and punctuation, no digits at all.
    b["binary_no_nul.bin"] = bytes(0x80 + (int((g() + 1) * 63.99)) for _ in range(4096))
    u16 = canonical()
    b["utf16le_bom.csv"] = b"\xff\xfe" + u16.encode("utf-16-le")
    b["utf16be_bom.csv"] = b"\xfe\xff" + u16.encode("utf-16-be")
    b["utf16le_nobom.csv"] = u16.encode("utf-16-le")
    lines = list(data)
    lines[10] = lines[10].replace(",", ";")
    b["mixed_delimiters.csv"] = body(lines)                                  # line 12
    lines = list(data)
    lines[20] = lines[20] + ",0.5"
    b["ragged_long_row.csv"] = body(lines)                                   # line 22
    lines = list(data)
    lines[30] = lines[30].split(",")[0]
    b["ragged_short_row.csv"] = body(lines)                                  # line 32
    lines = list(data)
    lines[100] = lines[100].split(",")[0] + ",overflow"
    b["text_in_column.csv"] = body(lines)                                    # line 102
    lines = list(data)
    lines[40] = lines[40].split(",")[0] + ",NaN"
    b["nan_cell.csv"] = body(lines)                                          # line 42
    lines = list(data)
    lines[41] = lines[41].split(",")[0] + ",-inf"
    b["inf_cell.csv"] = body(lines)                                          # line 43
    lines = list(data)
    lines[42] = lines[42].split(",")[0] + ","
    b["blank_cell.csv"] = body(lines)                                        # line 44
    lines = list(data)
    lines[43] = lines[43].split(",")[0] + ",1e400"
    b["huge_exponent.csv"] = body(lines)                                     # line 45
    lines = list(data)
    lines[44] = lines[44].split(",")[0] + ",1,5"
    b["decimal_comma.csv"] = body(lines)                                     # line 46
    lines = list(data)
    lines[50] = lines[50].split(",")[0] + ",++1"
    b["double_plus.csv"] = body(lines)                                       # line 52
    b["one_sample.csv"] = body(data[:1])                                     # line 2
    b["one_number.txt"] = "0.5\n"
    b["two_samples.csv"] = body(data[:2])
    b["constant.csv"] = body([f"{g17(t)},0.125" for t in TIMES])
    b["constant_no_time.txt"] = "".join("3.5\n" for _ in range(500))
    b["short_for_emd.txt"] = "0.1\n0.3\n-0.2\n0.4\n"
    lines = list(data)
    lines[60], lines[61] = lines[61], lines[60]
    b["time_backwards.csv"] = body(lines)                                    # line 63
    lines = list(data)
    lines[70] = lines[69].split(",")[0] + "," + lines[70].split(",")[1]
    b["time_duplicated.csv"] = body(lines)                                   # line 72
    lines = data[:150] + data[160:]
    b["time_gap.csv"] = body(lines)                                          # line 152
    lines = data[:150] + [f"{g17(1e9 + t)},{g17(v)}" for t, v in zip(TIMES[150:], VALUES[150:])]
    b["time_huge_gap.csv"] = body(lines)                                     # line 152
    # Epoch nanoseconds in a column the header says is in seconds.
    b["time_ns_labelled_s.csv"] = "time [s],gyro_x\n" + "".join(
        f"{1700000000000000000 + i * 10000000},{g17(v)}\n" for i, v in enumerate(VALUES)
    )
    b["time_unknown_unit.csv"] = "time [fortnights],gyro_x\n" + "\n".join(data) + "\n"
    # Integer milliseconds under a header without a unit: 0.1 Hz as seconds, 100 Hz as ms.
    b["time_ms_unitless.csv"] = "time,gyro_x\n" + "".join(f"{i * 10},{g17(v)}\n" for i, v in enumerate(VALUES))
    # No time column: the rate from a comment line, or two rates that disagree.
    b["rate_in_comment.txt"] = "# logger 2.1, static, 100 Hz, gyro deg/s\n" + "".join(f"{g17(v)}\n" for v in VALUES)
    b["rates_conflict.txt"] = "# decimated from 1000 Hz to 100 Hz\n" + "".join(f"{g17(v)}\n" for v in VALUES)
    b["rate_unknown_unit.csv"] = "time,gyro_x [furlongs/s]\n" + "\n".join(data) + "\n"
    b["header_count_mismatch.csv"] = "time,gyro_x,gyro_y\n" + "\n".join(data) + "\n"
    b["no_numeric_column.csv"] = "time,label\n" + "".join(f"{g17(t)},abc\n" for t in TIMES)
    b["nul_in_middle.csv"] = body(data[:20]) + "\0" + "\n".join(data[20:]) + "\n"
    # The last line cut in the middle of a number, no newline (a logger killed mid-write).
    b["cut_mid_number.csv"] = body(data) + "2.56,1.2e"                     # line 258
    # A recording compressed as a whole (zstd frame magic, then anything): decompress it first.
    b["compressed_standalone.mcap.zstd"] = b"\x28\xb5\x2f\xfd" + bytes(range(256))
    return b


def build_hdf5(outdir):
    h5cc = shutil.which("h5cc")
    if not h5cc:
        print("h5cc not found (libhdf5-dev); HDF5 files not regenerated", file=sys.stderr)
        return
    with tempfile.TemporaryDirectory() as tmp:
        exe = os.path.join(tmp, "make_hdf5")
        subprocess.run([h5cc, "-O1", "-o", exe, os.path.join(HERE, "make_hdf5.c")], check=True, cwd=tmp)
        subprocess.run([exe, outdir], check=True)
    # Truncated and corrupt copies of the valid file, made here by byte editing.
    with open(os.path.join(outdir, "h5_valid.h5"), "rb") as f:
        valid = f.read()
    write("h5_truncated_half.h5", valid[: len(valid) // 2])
    write("h5_truncated_superblock.h5", valid[:40])
    write("h5_signature_only.h5", valid[:8])
    corrupt = bytearray(valid)
    # Zero 256 bytes after the superblock: root group / object headers are destroyed.
    for i in range(96, 352):
        corrupt[i] = 0
    write("h5_corrupt_headers.h5", bytes(corrupt))
    corrupt = bytearray(valid)
    g = Lcg(7)
    for i in range(200, len(corrupt), 97):   # sprinkle flipped bytes all over the file
        corrupt[i] ^= 1 + int((g() + 1) * 127)
    write("h5_corrupt_sprinkled.h5", bytes(corrupt))


def big(outdir, target_bytes=2 * 1024 ** 3):
    """~2 GiB valid CSV (time,gyro_x,gyro_y,gyro_z) written in chunks, never held in memory."""
    path = os.path.join(outdir, "big_2gb.csv")
    g = Lcg(4242)
    written = 0
    i = 0
    with open(path, "w", buffering=1 << 22) as f:
        f.write("time,gyro_x,gyro_y,gyro_z\n")
        while written < target_bytes:
            chunk = []
            for _ in range(100000):
                chunk.append(f"{i / 400.0:.6f},{g():.9f},{g():.9f},{g():.9f}\n")
                i += 1
            s = "".join(chunk)
            f.write(s)
            written += len(s)
    print(f"{path}: {written} bytes, {i} samples")
    return path


# ---- a recording for standard input ------------------------------------------------------------
# A reader that probes a stream with a buffered read (8191 bytes) and then reads on from the
# stream loses those bytes; when the loss ends exactly at a line start, what is left still parses
# (as numbers without their header). This file has a line starting at byte 8191, so that reading
# it through a pipe must give the same result as reading the file.
PROBE_CUT = 8191


def stdin_probe_cut():
    n = 1024
    rows = [f"{g17(i / RATE_HZ)},{g17(v)}\n" for i, v in enumerate(rates(n, seed=97531))]
    head = "time [s],gyro_x [deg/s]\n"
    starts, pos = [], len(head)
    for r in rows:
        starts.append(pos)
        pos += len(r)
    # A leading comment line of the right length moves one of the line starts onto the cut.
    s = max(x for x in starts if PROBE_CUT - x >= 3)
    comment = "#" + "-" * (PROBE_CUT - s - 2) + "\n"
    text = comment + head + "".join(rows)
    assert text[PROBE_CUT - 1] == "\n"
    return {"stdin_probe_cut.csv": text}


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "--big":
        big(sys.argv[2] if len(sys.argv) > 2 else tempfile.gettempdir())
        return
    for name, data in {**valid_unusual(), **bad_text(), **stdin_probe_cut()}.items():
        write(name, data)
    build_hdf5(HERE)


if __name__ == "__main__":
    main()
