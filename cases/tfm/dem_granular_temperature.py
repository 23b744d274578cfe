#!/usr/bin/python3
"""The DEM's granular temperature by height band and alpha_s class, on the TFM's 3.333 mm grid:
what Theta the kinetic theory of the TFM reruns should find in the same bed (docs/tfm.md).

Per frame after --from, each cell of the x-y grid (across the whole thickness, as the TFM's
thickness average) with at least --min-centres particle centres gives
Theta = sum |v - <v>_cell|^2 / (3 (n - 1)) and its alpha_s (the centres' sphere volumes over the
cell volume). Prints the median Theta of the cells in each height band and alpha_s class.

usage: dem_granular_temperature.py particles.h5 [--from 1.0] [--min-centres 3]
"""
import argparse

import h5py
import numpy as np

BANDS = ((0.0, 0.01), (0.01, 0.03), (0.03, 0.06), (0.06, 0.09))
CLASSES = ((0.3, 0.45), (0.45, 0.55), (0.55, 0.7))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("particles")
    ap.add_argument("--from", dest="t_from", type=float, default=1.0)
    ap.add_argument("--min-centres", type=int, default=3)
    a = ap.parse_args()
    with h5py.File(a.particles, "r") as f:
        W, H, Z = f.attrs["bed_size"]
        times, offsets, counts = f["frames/time"][:], f["frames/offset"][:], f["frames/count"][:]
        dx = 0.01 / 3
        nx, ny = round(W / dx), round(H / dx)
        y = (np.arange(nx * ny) // nx + 0.5) * dx
        cells = {b: [] for b in BANDS}
        frames = np.where(times >= a.t_from - 1e-9)[0]
        for i in frames:
            rows = slice(int(offsets[i]), int(offsets[i] + counts[i]))
            p, v, d = f["particles/position"][rows], f["particles/velocity"][rows], f["particles/diameter"][rows]
            c = np.clip((p[:, 1] / dx).astype(int), 0, ny - 1) * nx + np.clip((p[:, 0] / dx).astype(int), 0, nx - 1)
            n = np.bincount(c, minlength=nx * ny)
            alpha = np.bincount(c, weights=np.pi / 6 * d ** 3, minlength=nx * ny) / (dx * dx * Z)
            mean = np.stack([np.bincount(c, weights=v[:, k], minlength=nx * ny) for k in range(3)], 1) \
                / np.maximum(n, 1)[:, None]
            theta = np.bincount(c, weights=((v - mean[c]) ** 2).sum(1), minlength=nx * ny) / (3 * np.maximum(n - 1, 1))
            for lo, hi in BANDS:
                keep = (y >= lo) & (y < hi) & (n >= a.min_centres)
                cells[(lo, hi)].append(np.stack([alpha[keep], theta[keep]], 1))
    print(f"{a.particles}: {len(frames)} frames from t = {a.t_from:g} s; median Theta [m^2/s^2] (cells)")
    for band in BANDS:
        x = np.concatenate(cells[band]) if cells[band] else np.zeros((0, 2))
        parts = []
        for lo, hi in CLASSES:
            m = (x[:, 0] >= lo) & (x[:, 0] < hi)
            parts.append(f"alpha_s {lo}-{hi}: {np.median(x[m, 1]):.2e} ({m.sum()})" if m.any() else
                         f"alpha_s {lo}-{hi}: - (0)")
        print(f"  {100 * band[0]:.0f}-{100 * band[1]:.0f} cm: " + "; ".join(parts))


if __name__ == "__main__":
    main()
