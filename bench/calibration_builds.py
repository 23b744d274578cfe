#!/usr/bin/python3
"""Two builds of ligfoam_bench_calibration side by side: run alternately on the same frames, each
`pairs` times, and print their rates (particle-frames/s) and the ratio new / old per pair, so that
the machine's drift between runs moves both alike.

usage: calibration_builds.py OLD_BENCH NEW_BENCH [pairs=3] [frames=20]
"""
import re
import subprocess
import sys

ROWS = ("C++ HDF5 read only", "C++ binning only (in memory)", "C++ read + binning")


def rates(binary, frames):
    out = subprocess.run([binary, str(frames)], capture_output=True, text=True, check=True).stdout
    got = {}
    for row in ROWS:
        m = re.search(re.escape(row) + r"\s+([0-9.e+]+)", out)
        got[row] = float(m.group(1))
    bins = re.search(r"C\+\+   points per bin (\[.*\])", out).group(1)
    return got, bins


def main():
    old, new = sys.argv[1], sys.argv[2]
    pairs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    frames = int(sys.argv[4]) if len(sys.argv) > 4 else 20
    print(f"{pairs} pairs, {frames} frames each; particle-frames/s, old | new | new/old")
    ratios = {row: [] for row in ROWS}
    for i in range(pairs):
        a, bins_a = rates(old, frames)
        b, bins_b = rates(new, frames)
        if bins_a != bins_b:
            sys.exit(f"the builds bin differently: {bins_a} against {bins_b}")
        for row in ROWS:
            ratios[row].append(b[row] / a[row])
            print(f"  pair {i + 1} {row:30} {a[row]:.3e} | {b[row]:.3e} | {b[row] / a[row]:.3f}")
    for row in ROWS:
        print(f"{row:30} new/old {min(ratios[row]):.3f}-{max(ratios[row]):.3f}")


if __name__ == "__main__":
    main()
