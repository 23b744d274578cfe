#!/usr/bin/env python3
"""Figures 4-6 of the DEM/TFM comparison from ligfoam-compare's compare.json (Debian's
matplotlib, Agg). Writes fig4_alpha_map.png, fig5_holdup_velocity.png, fig6_bubbles.png beside
the JSON. usage: plot_compare.py compare.json"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_json  # noqa: E402  (beside this script)

STYLE = {"DEM": ("k", "o"), "TFM new BC": ("tab:blue", "s"), "TFM JJ": ("tab:red", "^"), "TFM LB": ("tab:green", "D")}


def arr(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def centres(edges):
    e = arr(edges)
    return 0.5 * (e[:-1] + e[1:])


def main(path):
    r = compare_json.load(path)
    out = os.path.dirname(os.path.abspath(path))
    sources = r["sources"]
    n = len(sources)

    # Figure 4: time-averaged alpha_s with solids velocity vectors
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 5.2), squeeze=False)
    for ax, s in zip(axes[0], sources):
        g = s["grid"]
        nx, ny, dx, dy = g["nx"], g["ny"], g["dx_m"], g["dy_m"]
        a = arr(s["map"]["alpha_s"]).reshape(ny, nx)
        u = arr(s["map"]["velocityX_m_per_s"]).reshape(ny, nx)
        v = arr(s["map"]["velocityY_m_per_s"]).reshape(ny, nx)
        im = ax.imshow(a, origin="lower", extent=[0, nx * dx * 100, 0, ny * dy * 100], vmin=0, vmax=0.65,
                       cmap="viridis", aspect="equal")
        step = 3
        x = (np.arange(nx) + 0.5) * dx * 100
        y = (np.arange(ny) + 0.5) * dy * 100
        X, Y = np.meshgrid(x[::step], y[::step])
        mask = a[::step, ::step] > 0.05
        ax.quiver(X[mask], Y[mask], u[::step, ::step][mask], v[::step, ::step][mask], color="w", scale=3.0,
                  width=0.004)
        ax.set_title(s["label"])
        ax.set_xlabel("x [cm]")
        ax.set_ylabel("y [cm]")
        fig.colorbar(im, ax=ax, fraction=0.046, label="α_s")
    fig.suptitle("Figure 4: time-averaged solids fraction and solids velocity")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_alpha_map.png"), dpi=110)
    plt.close(fig)

    # Figure 5: hold-up along the height; vertical solids velocity across x at the profile height
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.5))
    for s in sources:
        c, m = STYLE.get(s["label"], ("gray", "x"))
        g = s["grid"]
        y = (np.arange(g["ny"]) + 0.5) * g["dy_m"] * 100
        a1.plot(arr(s["holdup"]["alpha_s"]), y, color=c, label=s["label"])
        x = (np.arange(g["nx"]) + 0.5) * g["dx_m"] * 100
        p = s["velocityProfile"]
        a2.plot(x, arr(p["velocityY_m_per_s"]), color=c, marker=m, ms=3,
                label=f'{s["label"]} ({p["convectionCells"]} cells)')
        iv = s.get("intervals")
        if iv:   # the batch-means intervals as bands (docs/compare.md)
            a1.fill_betweenx(y, arr(iv["holdup"]["lower"]), arr(iv["holdup"]["upper"]), color=c, alpha=0.2, lw=0)
            prof = iv["profileVelocityY_m_per_s"]
            a2.fill_between(x, arr(prof["lower"]), arr(prof["upper"]), color=c, alpha=0.2, lw=0)
    a1.set_xlabel("solids hold-up α_s")
    a1.set_ylabel("y [cm]")
    a1.set_title("a) solids hold-up")
    a1.legend()
    h = sources[0]["velocityProfile"]["height_m"] * 100
    a2.axhline(0, color="gray", lw=0.5)
    a2.set_xlabel("x [cm]")
    a2.set_ylabel("V_y [m/s]")
    a2.set_title(f"b) vertical solids velocity at y = {h:.2f} cm")
    if any("intervals" in s for s in sources):
        fig.text(0.01, 0.01, f'bands: {100 * r["options"]["confidence"]:.0f} % batch-means intervals '
                 f'({r["options"]["batchLength_s"]:g} s batches)', fontsize=7)
    a2.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_holdup_velocity.png"), dpi=110)
    plt.close(fig)

    # Figure 6: bubble diameter versus height; rise velocity versus diameter
    fig, (b1, b2) = plt.subplots(1, 2, figsize=(10, 4.5))
    dmax = 0.0
    for s in sources:
        c, m = STYLE.get(s["label"], ("gray", "x"))
        b = s["bubbles"]
        d = b["diameterByHeight"]
        ok = np.array(d["count"]) > 0
        b1.errorbar(centres(d["edges"])[ok] * 100, arr(d["mean"])[ok] * 100, yerr=arr(d["std"])[ok] * 100,
                    color=c, marker=m, capsize=3, label=s["label"])
        v = b["riseVelocityByDiameter"]
        ok = np.array(v["count"]) > 0
        dc = centres(v["edges"])
        if ok.any():
            dmax = max(dmax, dc[ok].max())
        b2.errorbar(dc[ok] * 100, arr(v["mean"])[ok], yerr=arr(v["std"])[ok], color=c, marker=m, capsize=3,
                    label=s["label"])
    g = r["options"]["gravity_m_per_s2"]
    dd = np.linspace(0, max(dmax, 0.01) * 1.1, 50)
    b2.plot(dd * 100, 0.711 * np.sqrt(g * dd), "k--", lw=0.8, label="0.711 √(g D_b) (3-D)")
    b1.set_xlabel("y [cm]")
    b1.set_ylabel("D_b [cm]")
    b1.set_title("a) bubble diameter versus height")
    b1.legend()
    b2.set_xlabel("D_b [cm]")
    b2.set_ylabel("rise velocity [m/s]")
    b2.set_title("b) bubble rise velocity versus diameter")
    b2.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_bubbles.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
