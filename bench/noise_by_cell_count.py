#!/usr/bin/python3
# Within-cell variance of V_y in the wall slabs by the slab cell's particle count, per class of
# the wall region's centre count (a proxy of alpha_s): does a fuller cell's particle fluctuate as
# a lone one would? (The pooled-variance assumption of the noise-corrected estimator.)
#
# usage: /usr/bin/python3 bench/noise_by_cell_count.py particles.h5 [t_from]  (the paper's bed)
import sys

import h5py
import numpy as np

f = h5py.File(sys.argv[1], 'r')
t_from = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
t = f['frames/time'][:]; off = f['frames/offset'][:]; cnt = f['frames/count'][:]
W, H, Z = 0.15, 0.2, 0.01; nx, ny = 45, 60; dz = Z / 6
vp = np.pi / 6 * 1.14e-3 ** 3; vcell = (W / nx) * (H / ny) * 2 * dz
acc = {}
for i in np.where(t >= t_from - 1e-9)[0]:
    x = f['particles/position'][off[i]:off[i] + cnt[i]]; v = f['particles/velocity'][off[i]:off[i] + cnt[i], 1]
    ix = np.clip((x[:, 0] / (W / nx)).astype(int), 0, nx - 1); iy = np.clip((x[:, 1] / (H / ny)).astype(int), 0, ny - 1)
    iz = np.clip((x[:, 2] / dz).astype(int), 0, 5)
    keep = iy >= 3   # above the distributor exclusion
    for wall, slabs in ((0, (0, 1)), (1, (5, 4))):
        region = np.isin(iz, slabs) & keep
        col = ix * ny + iy
        n_region = np.bincount(col[region], minlength=nx * ny)
        s1 = (iz == slabs[0]) & keep
        n1 = np.bincount(col[s1], minlength=nx * ny)
        sv = np.bincount(col[s1], weights=v[s1], minlength=nx * ny)
        sv2 = np.bincount(col[s1], weights=v[s1] ** 2, minlength=nx * ny)
        alpha = n_region * vp / vcell   # centre count proxy of the wall region's alpha_s
        for c in np.where(n1 >= 2)[0]:
            a = min(int(alpha[c] / 0.05), 12); n = min(int(n1[c]), 5)
            var = (sv2[c] - sv[c] ** 2 / n1[c]) / (n1[c] - 1)
            s = acc.setdefault((a, n), [0.0, 0.0, 0])
            s[0] += var * (n1[c] - 1); s[1] += n1[c] - 1; s[2] += 1
print("alpha class (centre count) | pooled SD of V_y in the wall slab [m/s] by its particle count 2 / 3 / 4 / 5+ (cells)")
for a in range(1, 6):
    row = []
    for n in (2, 3, 4, 5):
        s = acc.get((a, n))
        row.append(f"{np.sqrt(s[0] / s[1]):.4f} ({s[2]})" if s and s[1] > 0 else "-")
    print(f"{0.05 * a:.2f}-{0.05 * (a + 1):.2f}: " + " / ".join(row))
