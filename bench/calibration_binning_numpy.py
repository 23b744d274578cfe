#!/usr/bin/python3
"""A straightforward numpy implementation of the calibration binning, for the throughput
comparison of ligfoam_bench_calibration (bench/calibration_throughput.cpp).

Per frame, the same work as analysis::WallSampler + the alpha_s bins: h5py reads the frame's
rows; particle centres are binned into 3.33 mm x 3.33 mm x Z/6 slab cells (counts and sums of
V_y with np.bincount); alpha_s of the two wall regions and of the column come from the exact
sphere-box volume (the same closed forms, vectorised over particles; each sphere is cut by at
most one x and one y plane because d_p < the cell size); then the distributor, surface and
minimum-count exclusions, V_wall, dV/dn and the regression sums per alpha_s bin.

usage: calibration_binning_numpy.py FILE   prints "particle_frames_per_s <rate>"
"""
import sys
import time

import h5py
import numpy as np

PI = np.pi


def P(z):
    return z - z ** 3 / 3.0


def disc_terms(a, z):
    k2 = 1.0 - a * a
    s = np.sqrt(np.maximum(0.0, k2 - z * z))
    asn = np.arctan2(z, s)
    g = np.arctan2(a, s)
    G = P(z) * g - (a / 3.0) * ((0.5 * k2 - 2.0) * asn - 0.5 * z * s) - (2.0 / 3.0) * np.arctan2(a * z, s)
    H = 0.5 * (z * s + k2 * asn)
    return G, H


def cap(c):
    c = np.clip(c, -1.0, 1.0)
    return PI / 3.0 * (1.0 - c) ** 2 * (2.0 + c)


def wedge_pos(b, c):
    inside = b * b + c * c < 1.0
    zm = np.sqrt(np.maximum(0.0, 1.0 - b * b))
    Gu, Hu = disc_terms(b, zm)
    Gl, Hl = disc_terms(b, c)
    up = 0.25 * PI * P(zm) - 0.5 * Gu - 0.5 * b * Hu
    lo = 0.25 * PI * P(c) - 0.5 * Gl - 0.5 * b * Hl
    return np.where(inside, np.maximum(0.0, 2.0 * (up - lo)), 0.0)


def corner_pos(a, b, c):
    inside = a * a + b * b + c * c < 1.0
    zm = np.sqrt(np.maximum(0.0, 1.0 - a * a - b * b))

    def prim(z):
        Ga, Ha = disc_terms(a, z)
        Gb, Hb = disc_terms(b, z)
        return 0.25 * PI * P(z) - 0.5 * (Ga + Gb) - 0.5 * (a * Ha + b * Hb) + a * b * z

    return np.where(inside, np.maximum(0.0, prim(zm) - prim(c)), 0.0)


def wedge(b, c):   # {y >= b, z >= c}, any signs
    b = np.clip(b, -1.0, 1.0)
    c = np.clip(c, -1.0, 1.0)
    nb, nc = b < 0, c < 0
    ab, ac = np.abs(b), np.abs(c)
    wp = wedge_pos(ab, ac)
    inner = np.where(nc, cap(ab) - wp, wp)
    return np.where(nb, cap(c) - inner, inner)


def corner(a, b, c):   # {x >= a, y >= b, z >= c}, any signs
    a = np.clip(a, -1.0, 1.0)
    b = np.clip(b, -1.0, 1.0)
    c = np.clip(c, -1.0, 1.0)
    aa, ab, ac = np.abs(a), np.abs(b), np.abs(c)
    v = corner_pos(aa, ab, ac)
    v = np.where(c < 0, wedge(aa, ab) - v, v)
    v = np.where(b < 0, wedge(aa, c) - v, v)
    return np.where(a < 0, wedge(b, c) - v, v)


def orthant(u, v, w):   # unit-ball volume of {x <= u, y <= v, z <= w}; u >= 1 means no constraint
    return corner(-u, -v, -w)


def frame_binning(pos, vel, dia, W, H, Z, nx, ny, state):
    dx, dy, dz = W / nx, H / ny, Z / 6.0
    r = 0.5 * dia
    ix = np.clip(np.floor(pos[:, 0] / dx).astype(np.int64), 0, nx - 1)
    iy = np.clip(np.floor(pos[:, 1] / dy).astype(np.int64), 0, ny - 1)
    iz = np.clip(np.floor(pos[:, 2] / dz).astype(np.int64), 0, 5)
    cell = (iy * nx + ix) * 6 + iz
    ncell = nx * ny * 6
    count = np.bincount(cell, minlength=ncell).reshape(ny, nx, 6)
    sumv = np.bincount(cell, weights=vel[:, 1], minlength=ncell).reshape(ny, nx, 6)

    # exact volumes: lower cells ix0, iy0 and the cut planes X, Y (unit-ball coordinates)
    ix0 = np.clip(np.floor((pos[:, 0] - r) / dx).astype(np.int64), 0, nx - 1)
    iy0 = np.clip(np.floor((pos[:, 1] - r) / dy).astype(np.int64), 0, ny - 1)
    ux = np.minimum(((ix0 + 1) * dx - pos[:, 0]) / r, 1.0)
    uy = np.minimum(((iy0 + 1) * dy - pos[:, 1]) / r, 1.0)
    r3 = r ** 3
    depth = 2.0 * dz
    zplanes = {"column": (0.0, Z), "front": (0.0, depth), "rear": (Z - depth, Z)}
    volumes = {}
    for name, (z0, z1) in zplanes.items():
        w1 = np.minimum((z1 - pos[:, 2]) / r, 1.0)
        w0 = np.minimum((z0 - pos[:, 2]) / r, 1.0)
        # cumulative volumes at the cut corners; a free axis drops a dimension
        vol = {
            ("lo", "lo"): orthant(ux, uy, w1) - orthant(ux, uy, w0),
            ("hi", "lo"): wedge(-uy, -w1) - wedge(-uy, -w0),
            ("lo", "hi"): wedge(-ux, -w1) - wedge(-ux, -w0),
            ("hi", "hi"): cap(-w1) - cap(-w0),
        }
        # the four x-y pieces by differencing the cumulative values
        pieces = {
            (0, 0): vol[("lo", "lo")],
            (1, 0): vol[("hi", "lo")] - vol[("lo", "lo")],
            (0, 1): vol[("lo", "hi")] - vol[("lo", "lo")],
            (1, 1): vol[("hi", "hi")] - vol[("hi", "lo")] - vol[("lo", "hi")] + vol[("lo", "lo")],
        }
        total = np.zeros(nx * ny)
        for (ox, oy), v in pieces.items():
            jx = np.minimum(ix0 + ox, nx - 1)
            jy = np.minimum(iy0 + oy, ny - 1)
            total += np.bincount(jy * nx + jx, weights=v * r3, minlength=nx * ny)
        volumes[name] = total.reshape(ny, nx)

    colalpha = volumes["column"] / (dx * dy * Z)
    rows = np.arange(ny)
    has = colalpha >= 0.05
    surface = np.where(has.any(axis=0), ny - 1 - np.argmax(has[::-1, :], axis=0), -1)
    yc = (rows + 0.5) * dy
    ok = (yc[:, None] >= 0.01) & (surface[None, :] >= 0) & (yc[:, None] <= (surface[None, :] + 1) * dy - 0.01)
    bins_lo, bins_w, nb = 0.05, 0.05, 12
    for wall, s1, s2 in (("front", 0, 1), ("rear", 5, 4)):
        n1, n2 = count[:, :, s1], count[:, :, s2]
        good = ok & (n1 >= 1) & (n2 >= 1)
        v1 = sumv[:, :, s1][good] / n1[good]
        v2 = sumv[:, :, s2][good] / n2[good]
        alpha = volumes[wall][good] / (dx * dy * depth)
        vwall = 1.5 * v1 - 0.5 * v2
        dvdn = (v2 - v1) / dz
        k = np.floor((alpha - bins_lo) / bins_w + 1e-9).astype(np.int64)
        inb = (k >= 0) & (k < nb)
        k = k[inb]
        for name, values in (("n", np.ones(k.size)), ("x", vwall[inb]), ("y", dvdn[inb]),
                             ("xx", vwall[inb] ** 2), ("xy", vwall[inb] * dvdn[inb]), ("yy", dvdn[inb] ** 2)):
            state[name] += np.bincount(k, weights=values, minlength=nb)


def main():
    path = sys.argv[1]
    with h5py.File(path, "r") as f:
        W, H, Z = (float(v) for v in f.attrs["bed_size"])
        nx, ny = int(round(W / (0.01 / 3))), int(round(H / (0.01 / 3)))
        offsets, counts = f["frames/offset"][:], f["frames/count"][:]
        state = {k: np.zeros(12) for k in ("n", "x", "y", "xx", "xy", "yy")}
        t0 = time.process_time()   # CPU time, as the C++ side
        total = 0
        for o, n in zip(offsets, counts):
            pos = f["particles/position"][o:o + n]
            vel = f["particles/velocity"][o:o + n]
            dia = f["particles/diameter"][o:o + n]
            frame_binning(pos, vel, dia, W, H, Z, nx, ny, state)
            total += n
        elapsed = time.process_time() - t0
    print(f"points per bin {state['n'].astype(int).tolist()}")
    print(f"particle_frames_per_s {total / elapsed:.6g}")


if __name__ == "__main__":
    main()
