#!/usr/bin/python3
"""Where the sweep's U_mf (validation.coupled.umfSweep) can sit above Beetstra's at the bed's bulk
alpha_s, each effect on its own, from a packed bed's particles (the first frame of a particles.h5):

  fit        the sweep's own estimate (a quadratic through its fixed-bed points, crossed with the
             plateau) applied to Beetstra's exact uniform-bed curve: its bias alone;
  columns    the gas through the CFD's cell columns side by side (one pressure gradient, each
             column its own alpha_s): channelling through the looser wall columns;
  rows       the bed's cell rows in series, the weight of all its particles: its loose bottom row
             and its partly filled top row, which the bulk alpha_s (interior rows) leaves out;
  structure  rows and columns together: every CFD cell its own alpha_s and Beetstra's closed form,
             the gas's redistribution between the cells solved (network_pressure_drop) and bounded
             from both sides (structure_pressure_drop), crossed with the weight by the sweep's own
             estimate: validation.coupled.umfUp's reference.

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


def cell_solids_fractions(x, d, W, H, Z, cell, lattice=14):
    """alpha_s of every CFD cell, shape (rows, columns = nx * nz): each sphere's exact volume shared
    by the points of a regular lattice inside it (lattice^3 pi / 6 of them, ~1440), not the
    solver's weights."""
    nx, ny, nz = (max(1, round(L / cell)) for L in (W, H, Z))
    grid = (np.arange(lattice) + 0.5) / lattice * 2.0 - 1.0
    unit = np.stack(np.meshgrid(grid, grid, grid, indexing="ij"), axis=-1).reshape(-1, 3)
    unit = unit[(unit ** 2).sum(axis=1) <= 1.0]
    vol = np.zeros((ny, nx, nz))
    r = 0.5 * np.asarray(d, dtype=float)
    for lo in range(0, len(r), 256):
        c, rr = x[lo:lo + 256], r[lo:lo + 256]
        p = (c[:, None, :] + rr[:, None, None] * unit[None, :, :]).reshape(-1, 3)
        share = np.repeat(4.0 / 3.0 * np.pi * rr ** 3 / len(unit), len(unit))
        idx = [np.clip((p[:, k] / L * n).astype(int), 0, n - 1) for k, (L, n) in enumerate(((W, nx), (H, ny), (Z, nz)))]
        np.add.at(vol, (idx[1], idx[0], idx[2]), share)
    return vol.reshape(ny, nx * nz) / ((W / nx) * (H / ny) * (Z / nz))


def _bisect_array(f, target, lo, hi, steps=60):
    """Elementwise x in [lo, hi] with f(x) = target, f increasing."""
    lo, hi = np.broadcast_arrays(np.asarray(lo, dtype=float), np.asarray(hi, dtype=float))
    lo, hi = lo.copy(), hi.copy()
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        below = f(mid) < target
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    return 0.5 * (lo + hi)


def structure_pressure_drop(cells, U, d, H, law="Beetstra", u_max=50.0):
    """Bounds on the dynamic pressure drop [Pa] of a fixed bed at superficial U whose CFD cells
    hold the solids fractions `cells` (rows, columns), each cell a uniform bed of `law` (Beetstra,
    Gidaspow, DiFelice), the rows in series: (low, high).
      low   in each row the cells side by side under one gradient whose mean flow is U: the gas
            free to redistribute between rows at no cost (an empty cell takes any flow);
      high  every cell at U: the gas kept from redistributing at all.
    The gas's own flow lies between for a Darcy resistance: it is divergence-free like `high` and
    dissipates least among such flows, so it costs no more than `high` and no less than `low`,
    which drops the constraint. With the inertial term (resistance growing with u) only roughly;
    validation.coupled.umfUp checks that the network lies within them."""
    phi = np.asarray(cells, dtype=float)
    solid = phi > 1e-9
    dy = H / phi.shape[0]
    high = float(np.sum(ref.law_bed_gradient(np.where(solid, phi, 0.5), U, d, law) * solid) * dy / phi.shape[1])

    def cell_flow(G):   # superficial velocity through each cell under its row's gradient G
        g = np.broadcast_to(np.asarray(G)[:, None], phi.shape)
        u = _bisect_array(lambda u: ref.law_bed_gradient(np.where(solid, phi, 0.5), u, d, law), g, 0.0, u_max)
        return np.where(solid, u, u_max)

    # the row's gradient lies between a uniform bed at its loosest cell and at its densest
    g_lo = np.where(solid.all(axis=1), ref.law_bed_gradient(np.where(solid, phi, 0.7).min(axis=1), U, d, law), 0.0)
    g_hi = ref.law_bed_gradient(np.where(solid, phi, 0.0).max(axis=1), U, d, law)
    low = float(_bisect_array(lambda G: cell_flow(G).mean(axis=1), U, g_lo, g_hi).sum() * dy)
    return low, high


def network_pressure_drop(cells, shape, U, d, W, H, Z, law="Beetstra", iterations=40):
    """Dynamic pressure drop [Pa] of a fixed bed at superficial U from the gas's own redistribution
    between the CFD cells (rows x columns `cells`, columns = nx * nz of `shape` (nx, nz)): each cell
    a uniform bed of `law`, -grad p = R(alpha_s, |u|) u with u the local superficial velocity, two
    half cells in series across each face, U through every inlet face, p = 0 above the top row;
    R from |u| by fixed-point iteration. Returns the inlet's mean pressure."""
    nx, nz = shape
    ny = cells.shape[0]
    phi = np.asarray(cells, dtype=float).reshape(ny, nx, nz)
    h = np.array([H / ny, W / nx, Z / nz])            # cell size along y, x, z
    area = np.array([h[1] * h[2], h[0] * h[2], h[0] * h[1]])
    idx = np.arange(phi.size).reshape(phi.shape)
    speed = np.full(phi.shape, float(U))
    for _ in range(iterations):
        R = ref.law_bed_gradient(phi, np.maximum(speed, 1e-9), d, law) / np.maximum(speed, 1e-9)
        R = np.maximum(R, 1e-6 * R.max())             # empty cells: no resistance worth counting
        A, b = np.zeros((phi.size, phi.size)), np.zeros(phi.size)
        T = []                                        # per axis: the faces' flux per pressure difference
        for axis in range(3):
            Ra, ia = np.moveaxis(R, axis, 0), np.moveaxis(idx, axis, 0)
            T.append(area[axis] / (0.5 * h[axis] * (Ra[:-1] + Ra[1:])))
            i, j, t = ia[:-1].ravel(), ia[1:].ravel(), T[-1].ravel()
            np.add.at(A, (i, i), t); np.add.at(A, (j, j), t)
            np.add.at(A, (i, j), -t); np.add.at(A, (j, i), -t)
        t_out = area[0] / (0.5 * h[0] * R[-1])        # the top row's half cells to p = 0
        A[idx[-1].ravel(), idx[-1].ravel()] += t_out.ravel()
        b[idx[0].ravel()] = U * area[0]
        p = np.linalg.solve(A, b).reshape(phi.shape)
        # the cell's superficial velocity: the mean of its two face velocities along each axis
        u = np.zeros((3,) + phi.shape)
        for axis in range(3):
            inner = T[axis] * -np.diff(np.moveaxis(p, axis, 0), axis=0) / area[axis]
            wall = np.zeros_like(inner[:1])
            lo, hi = (np.full_like(wall, U), t_out[None] * p[-1][None] / area[0]) if axis == 0 else (wall, wall)
            faces = np.concatenate([lo, inner, hi])
            u[axis] = np.moveaxis(0.5 * (faces[:-1] + faces[1:]), 0, axis)
        new = np.sqrt((u ** 2).sum(axis=0))
        if np.max(np.abs(new - speed)) < 1e-12 * U:
            break
        speed = new
    return float(np.mean(p[0] + R[0] * U * 0.5 * h[0]))


def sweep_crossing(points, plateau, weight=None, u_max=0.55):
    """The sweep's estimate of U_mf: the quadratic through its fixed-bed holds (points (U, dp)
    with U <= u_max below 0.9 of the weight, the plateau if not given) met with the plateau;
    NaN if they never meet."""
    fixed = [(u, p) for u, p in points if u <= u_max and p < 0.9 * (plateau if weight is None else weight)]
    coeff = np.polyfit([u for u, _ in fixed], [p for _, p in fixed], 2)
    roots = [z.real for z in np.roots(coeff - np.array([0, 0, plateau])) if abs(z.imag) < 1e-12 and z.real > 0]
    return min(roots) if roots else float("nan")


def buoyant_weight(d, W, Z, rho_s=RHO_S):
    """The bed's buoyant weight per section area [Pa]."""
    return float((np.pi / 6.0 * np.asarray(d, dtype=float) ** 3).sum() * (rho_s - ref.RHO_G) * ref.G / (W * Z))


def structure_umf(x, d, W, H, Z, cell, speeds=(0.15, 0.3, 0.45, 0.55), law="Beetstra"):
    """The bed's structure priced in: per fixed-bed speed the network's pressure drop and its
    bounds (network, low, high), and the U_mf the sweep's estimate finds on each curve crossed with
    the buoyant weight (network, from the high bound, from the low bound). Also the cells' alpha_s."""
    cells = cell_solids_fractions(x, d, W, H, Z, cell)
    shape = tuple(max(1, round(L / cell)) for L in (W, Z))
    dp_ = float(np.mean(d))
    curves = [(network_pressure_drop(cells, shape, u, dp_, W, H, Z, law), *structure_pressure_drop(cells, u, dp_, H, law))
              for u in speeds]
    weight = buoyant_weight(d, W, Z)
    umf = tuple(sweep_crossing([(u, c[k]) for u, c in zip(speeds, curves)], weight) for k in (0, 2, 1))
    return curves, umf, cells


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
    fit = sweep_crossing([(u, ref.uniform_bed_gradient(bulk, u, dp_)) for u in (0.15, 0.3, 0.45, 0.55)], grad_w)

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
    weight = buoyant_weight(d, W, Z)
    u_rows = bisect(lambda u: sum(ref.uniform_bed_gradient(p, u, dp_) * H / ny for p in rows if p > 1e-6), weight)

    print(f"{n} particles in {W:g} x {H:g} x {Z:g} m; bulk alpha_s {bulk:.4f} (interior rows), Beetstra U_mf "
          f"{u_bulk:.4f} m/s")
    print(f"  fit      the sweep's quadratic on the exact curve crosses at {fit:.4f} ({fit / u_bulk - 1:+.2%})")
    print(f"  columns  {nx} x {nz} cell columns, alpha_s {columns.min():.3f} .. {columns.max():.3f}: "
          f"{u_columns:.4f} ({u_columns / u_bulk - 1:+.2%})")
    print(f"  rows     bottom row {rows[0]:.3f}, top rows {', '.join(f'{p:.3f}' for p in rows[rows > 0.01][-2:])}: "
          f"{u_rows:.4f} ({u_rows / u_bulk - 1:+.2%})")
    _, (u_net, u_low, u_high), cells = structure_umf(x, d, W, H, Z, a.cell)
    print(f"  structure {cells.shape[0]} x {cells.shape[1]} cells, the gas's redistribution solved, the sweep's "
          f"estimate: {u_net:.4f} ({u_net / u_bulk - 1:+.2%}); its bounds {u_low:.4f} .. {u_high:.4f}")


if __name__ == "__main__":
    main()
