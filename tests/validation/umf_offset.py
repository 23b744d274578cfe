#!/usr/bin/python3
"""Where the sweep's U_mf (validation.coupled.umfSweep) can sit above Beetstra's at the bed's bulk
alpha_s, each effect on its own, from a packed bed's particles (the first frame of a particles.h5):

  fit        the sweep's own estimate (a quadratic through its fixed-bed points, crossed with the
             plateau) applied to Beetstra's exact uniform-bed curve: its bias alone;
  columns    the gas through the CFD's cell columns side by side (one pressure gradient, each
             column its own alpha_s): channelling through the looser wall columns;
  rows       the bed's cell rows in series, the weight of all its particles: its loose bottom row
             and its partly filled top row, which the bulk alpha_s (interior rows) leaves out.

Each is printed as U_mf relative to Beetstra at the bulk alpha_s. Not a test: a measurement.

usage: umf_offset.py <particles.h5> [--cell M]   (cell: the CFD cell, default 0.01/3 m)
"""
import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import beetstra_reference as ref  # noqa: E402

RHO_S = 2500.0


def slab(c, r, a, b):
    """The volumes of spheres (centres c, radii r) between the planes a < b of one axis."""
    lo, hi = np.clip(a - c, -r, r), np.clip(b - c, -r, r)
    return np.pi * (r * r * (hi - lo) - (hi ** 3 - lo ** 3) / 3.0)


def bisect(f, target, lo=0.05, hi=3.0):
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < target else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("particles")
    ap.add_argument("--cell", type=float, default=0.01 / 3)
    a = ap.parse_args()
    with h5py.File(a.particles, "r") as f:
        n = int(f["frames/count"][0])
        x, d = f["particles/position"][:n], f["particles/diameter"][:n]
        W, H, Z = (float(v) for v in f.attrs["bed_size"])
    r = 0.5 * d
    dp_ = float(np.mean(d))
    ny = round(H / a.cell)
    rows = np.array([slab(x[:, 1], r, k * H / ny, (k + 1) * H / ny).sum() for k in range(ny)]) / (W * Z * H / ny)
    filled = rows[rows > 0.5]
    bulk = float(np.mean(filled[2:-2]))   # the sweep's estimate: interior rows
    u_bulk = ref.minimum_fluidization_velocity(bulk, dp_, RHO_S)
    grad_w = bulk * (RHO_S - ref.RHO_G) * ref.G

    # fit: the sweep's quadratic through its fixed-bed speeds on the exact curve
    pts = [(u, ref.uniform_bed_gradient(bulk, u, dp_)) for u in (0.15, 0.3, 0.45, 0.55)]
    fixed = [(u, p) for u, p in pts if p < 0.9 * grad_w]
    c = np.polyfit([u for u, _ in fixed], [p for _, p in fixed], 2)
    fit = min(z.real for z in np.roots(c - np.array([0, 0, grad_w])) if abs(z.imag) < 1e-12 and z.real > 0)

    # columns: the interior rows' particles by CFD cell column (x, z), by sampled points in each sphere
    y_lo, y_hi = (np.nonzero(rows > 0.5)[0][[2, -3]] + [0, 1]) * H / ny
    inside = (x[:, 1] > y_lo) & (x[:, 1] < y_hi)
    nx, nz = max(1, round(W / a.cell)), max(1, round(Z / a.cell))
    rng = np.random.default_rng(20130501)
    unit = rng.uniform(-1, 1, size=(20000, 3))
    unit = unit[(unit ** 2).sum(axis=1) <= 1.0][:2000]
    vol = np.zeros((nx, nz))
    for centre, radius in zip(x[inside], r[inside]):
        p = centre + radius * unit
        ix = np.clip((p[:, 0] / W * nx).astype(int), 0, nx - 1)
        iz = np.clip((p[:, 2] / Z * nz).astype(int), 0, nz - 1)
        np.add.at(vol, (ix, iz), 4.0 / 3.0 * np.pi * radius ** 3 / len(p))
    columns = vol / ((W / nx) * (Z / nz) * (y_hi - y_lo))

    def column_flow(phi):   # the superficial velocity the weight's gradient drives through a column
        return bisect(lambda u: ref.uniform_bed_gradient(phi, u, dp_), grad_w)
    u_columns = float(np.mean([column_flow(p) for p in columns.ravel()]))

    # rows in series, the weight of every particle
    weight = (4.0 / 3.0 * np.pi * r ** 3).sum() * (RHO_S - ref.RHO_G) * ref.G / (W * Z)
    u_rows = bisect(lambda u: sum(ref.uniform_bed_gradient(p, u, dp_) * H / ny for p in rows if p > 1e-6), weight)

    print(f"{n} particles in {W:g} x {H:g} x {Z:g} m; bulk alpha_s {bulk:.4f} (interior rows), Beetstra U_mf "
          f"{u_bulk:.4f} m/s")
    print(f"  fit      the sweep's quadratic on the exact curve crosses at {fit:.4f} ({fit / u_bulk - 1:+.2%})")
    print(f"  columns  {nx} x {nz} cell columns, alpha_s {columns.min():.3f} .. {columns.max():.3f}: "
          f"{u_columns:.4f} ({u_columns / u_bulk - 1:+.2%})")
    print(f"  rows     bottom row {rows[0]:.3f}, top rows {', '.join(f'{p:.3f}' for p in rows[rows > 0.01][-2:])}: "
          f"{u_rows:.4f} ({u_rows / u_bulk - 1:+.2%})")


if __name__ == "__main__":
    main()
