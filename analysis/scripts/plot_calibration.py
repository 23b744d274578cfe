#!/usr/bin/python3
"""Figures 1-3 of the wall calibration from ligfoam-calibrate output folders.

usage: plot_calibration.py RESULT_DIR [RESULT_DIR ...] [-o OUT_DIR] [--labels L1,L2,...]

Each RESULT_DIR holds calibration.json, bins.csv, scatter.csv and johnsonJackson.csv.
  figure1_scatter.png   (first result) dV_y/dn at the wall against V_wall per alpha_s bin, with
                        each bin's regression line
  figure2_hwZ.png       h_w Z against alpha_s with standard errors, the fit A ln(alpha_s) + B of
                        every result and the Johnson & Jackson curve of the first; beside the
                        noise-corrected bins, the paper estimator's on the same frames; and, where
                        calibration.json holds it, a panel of the particles' noise per bin: the
                        within-cell SD of V_y in the two wall slabs, the share of wall-slab cells
                        with one particle, and the bias that noise gives the paper's estimator
  figure3_AB.png        A and B (with standard errors and bootstrap intervals) across the results
Prints the names of the files it wrote. Needs Debian's numpy and matplotlib (Agg backend).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def load(result_dir):
    need = ["calibration.json", "bins.csv", "scatter.csv", "johnsonJackson.csv"]
    missing = [n for n in need if not os.path.exists(os.path.join(result_dir, n))]
    if missing:
        sys.exit(f"plot_calibration.py: {result_dir}: missing {', '.join(missing)} (run ligfoam-calibrate -o {result_dir})")
    with open(os.path.join(result_dir, "calibration.json")) as f:
        result = json.load(f)
    return {
        "json": result,
        "bins": read_csv(os.path.join(result_dir, "bins.csv")),
        "scatter": read_csv(os.path.join(result_dir, "scatter.csv")),
        "jj": read_csv(os.path.join(result_dir, "johnsonJackson.csv")),
    }


def figure1(r, label, path):
    bins, sc, z = r["bins"], r["scatter"], r["json"]["Z_m"]
    n = len(bins["lower"])
    cols = 4
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows), squeeze=False)
    sbin = sc["bin"].astype(int) if sc else np.array([], dtype=int)
    for k in range(n):
        ax = axes[k // cols][k % cols]
        lo, hi = float(bins["lower"][k]), float(bins["upper"][k])
        if sc:
            m = sbin == k
            x = sc["v_wall_m_per_s"][m].astype(float)
            y = sc["dvdn_per_s"][m].astype(float)
            ax.plot(x, y, ".", ms=2, alpha=0.4)
            if x.size:
                xs = np.linspace(x.min(), x.max(), 2)
                slope = float(bins["hwZ"][k]) / z
                ax.plot(xs, slope * xs + float(bins["intercept_per_s"][k]), "r-", lw=1.2)
                paper = r["json"].get("binsByEstimator", {}).get("paper")
                if r["json"].get("estimator", "paper") != "paper" and paper:
                    # the scatter is the paper's pair; its own OLS line, beside the noise-corrected h_w
                    ps = paper[k]["hwZ"] / z
                    ax.plot(xs, ps * xs + paper[k]["intercept_per_s"], "k--", lw=0.8)
        ax.set_title(f"{lo:.2f} <= alpha_s < {hi:.2f}  (n={int(bins['points'][k])})", fontsize=8)
        ax.tick_params(labelsize=7)
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.supxlabel("V_y,wall [m/s]")
    fig.supylabel("(dV_y/dn)_wall [1/s]")
    estimator = r["json"].get("estimator", "paper")
    fig.suptitle(f"Figure 1: wall-face scatter per alpha_s bin, {label} (red: {estimator} h_w"
                 + ("; dashed: the paper's OLS of this scatter)" if estimator != "paper" else ")"))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def bins_of(r, estimator):
    """A result's bins of one estimator as arrays (mean alpha, h_w Z, SE, used), or None."""
    bins = r["json"].get("binsByEstimator", {}).get(estimator)
    if not bins:
        return None
    return (np.array([b["meanAlpha"] for b in bins]), np.array([b["hwZ"] for b in bins]),
            np.array([b["hwZStandardError"] for b in bins]), np.array([bool(b["usedInFit"]) for b in bins]))


def noise_panels(ax_sd, ax_bias, results, labels, colours):
    """The particles' noise per bin: within-cell SD of V_y in the two wall slabs with the share of
    single-particle wall-slab cells, and the bias that noise gives the paper's h_w Z beside it."""
    share_axis = ax_sd.twinx()
    for r, label, colour in zip(results, labels, colours):
        noise, paper = r["json"].get("noise"), bins_of(r, "paper")
        if not noise or paper is None:
            continue
        a = paper[0]
        value = lambda key: np.array([np.nan if n[key] is None else n[key] for n in noise])  # noqa: E731
        has = a > 0
        ax_sd.plot(a[has], value("wallSlabVelocitySD_m_per_s")[has], "-o", ms=3, color=colour,
                   label=f"{label}: wall slab")
        ax_sd.plot(a[has], value("innerSlabVelocitySD_m_per_s")[has], ":s", ms=3, color=colour,
                   label=f"{label}: next slab")
        share_axis.plot(a[has], np.array([n["wallSlabCountShare"][0] for n in noise])[has], "--", color=colour, lw=0.8,
                        label=f"{label}: 1-particle wall-slab cells")
        ax_bias.plot(a[has], paper[1][has], "s", mfc="none", color=colour, label=f"{label}: the paper's h_w Z")
        ax_bias.plot(a[has], value("paperNoiseBias")[has], "v-", color=colour, label=f"{label}: its noise bias")
    ax_sd.set_xlabel("alpha_s [-]")
    ax_sd.set_ylabel("within-cell SD of V_y [m/s]")
    share_axis.set_ylabel("share of wall-slab cells with 1 particle")
    share_axis.set_ylim(0.0, 1.0)
    ax_sd.set_title("The particles' own velocity noise", fontsize=9)
    lines, more = ax_sd.get_legend_handles_labels(), share_axis.get_legend_handles_labels()
    ax_sd.legend(lines[0] + more[0], lines[1] + more[1], fontsize=6)
    ax_bias.axhline(0.0, color="grey", lw=0.6)
    ax_bias.set_xlabel("alpha_s [-]")
    ax_bias.set_ylabel("h_w Z [-]")
    ax_bias.set_title("What the noise alone gives the paper's estimator", fontsize=9)
    ax_bias.legend(fontsize=6)


def figure2(results, labels, path):
    with_noise = any(r["json"].get("noise") for r in results)
    fig, axes = plt.subplots(1, 3 if with_noise else 1, figsize=(17 if with_noise else 6, 4.5), squeeze=False)
    ax = axes[0][0]
    colours = []
    for r, label in zip(results, labels):
        b = r["bins"]
        used = b["used_in_fit"].astype(int) == 1
        a = b["mean_alpha"].astype(float)
        h = b["hwZ"].astype(float)
        se = b["hwZ_se"].astype(float)
        estimator = r["json"].get("estimator", "paper")
        line = ax.errorbar(a[used], h[used], yerr=se[used], fmt="o", ms=4, capsize=2,
                           label=f"{label}: bins ({estimator})")
        colours.append(line[0].get_color())
        grid = np.linspace(max(a[used].min(), 1e-3), a[used].max(), 100)
        A, B = r["json"]["A"], r["json"]["B"]
        ax.plot(grid, A * np.log(grid) + B, "-", color=colours[-1],
                label=f"{label}: {A:.3g} ln(alpha_s) + {B:.3g}")
        paper = bins_of(r, "paper")
        if estimator != "paper" and paper is not None:
            pa, ph, pse, pused = paper
            ax.errorbar(pa[pused], ph[pused], yerr=pse[pused], fmt="s", mfc="none", ms=4, capsize=2,
                        color=colours[-1], alpha=0.6, label=f"{label}: the paper's estimator, same frames")
    jj = results[0]["jj"]
    spec = results[0]["json"]["options"]["specularity"]
    ax.plot(jj["alpha"].astype(float), jj["hJJ_Z"].astype(float), "k--", label=f"Johnson & Jackson, phi' = {spec}")
    ax.axhline(0.0, color="grey", lw=0.6)
    ax.set_xlabel("alpha_s [-]")
    ax.set_ylabel("h_w Z [-]")
    ax.set_title("Figure 2: normalised partial-slip coefficient")
    ax.legend(fontsize=7)
    if with_noise:
        noise_panels(axes[0][1], axes[0][2], results, labels, colours)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure3(results, labels, path):
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.5))
    x = np.arange(len(results))
    for ax, key in zip(axes, ["A", "B"]):
        values = np.array([r["json"][key] for r in results])
        errors = np.array([r["json"][f"standardError{key}"] for r in results])
        ax.errorbar(x, values, yerr=errors, fmt="o", capsize=3, label="fit (1 SE)")
        for i, r in enumerate(results):
            boot = r["json"]["bootstrap"]
            if boot.get("done"):
                ax.plot([i, i], boot[key], "r-", lw=4, alpha=0.3, label="bootstrap interval" if i == 0 else None)
        ax.set_xticks(x)
        ax.set_xticklabels(labels, rotation=30, fontsize=8)
        ax.set_ylabel(key)
        ax.legend(fontsize=7)
    fig.suptitle("Figure 3: A and B of h_w Z = A ln(alpha_s) + B across cases")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results", nargs="+", help="ligfoam-calibrate output folders")
    p.add_argument("-o", "--out", default=".", help="folder for the PNG files")
    p.add_argument("--labels", default=None, help="comma-separated labels (default: folder names)")
    args = p.parse_args()
    results = [load(d) for d in args.results]
    labels = args.labels.split(",") if args.labels else [os.path.basename(os.path.normpath(d)) for d in args.results]
    if len(labels) != len(results):
        sys.exit(f"plot_calibration.py: {len(labels)} labels for {len(results)} results")
    os.makedirs(args.out, exist_ok=True)
    outputs = [os.path.join(args.out, n) for n in ("figure1_scatter.png", "figure2_hwZ.png", "figure3_AB.png")]
    figure1(results[0], labels[0], outputs[0])
    figure2(results, labels, outputs[1])
    figure3(results, labels, outputs[2])
    for o in outputs:
        print(o)


if __name__ == "__main__":
    main()
