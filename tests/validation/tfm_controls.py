#!/usr/bin/python3
"""Does a change of the TFM solver's controls keep the statistics? Two runs of the same bed (the
reference's controls and the candidate's), each the field frames of a long bubbling window,
compared metric by metric with batch means.

The window (--from to the last frame both runs share) is cut into batches of --batch seconds,
longer than the bed's correlation time (bubbles cross the bed in about 0.1-0.3 s). Each metric
is computed per batch; its batch means give a mean and a standard error SD / sqrt(K) per run.
The difference of the two means is "within" when it is at most t * sqrt(se_ref^2 + se_cand^2),
t the two-sided Student quantile at --confidence with Welch's degrees of freedom.

Metrics (the comparison's, on the thickness-averaged frames):
  scalars   bubbles per frame, bubble area fraction of the bed, mean bubble diameter, mean
            height of the lowest bubble, bed surface height (hold-up falls below 0.1), mean
            alpha_s variance in time over the bed's cells
  profiles  hold-up per row (alpha_s averaged over x) below the surface, and the solids
            vertical velocity (Favre mean) across x at --profile-height

The rule, fixed before any run was compared: every scalar within; each profile with at most
10 % of its points outside (at 95 % about 5 % fall outside by chance alone).

usage: tfm_controls.py REFERENCE.h5 CANDIDATE.h5 [--from 1] [--batch 1] [--confidence 0.95]
                       [--profile-height 0.055]
       tfm_controls.py --run WORK [--end-time 11] [...]
--run first makes and runs the two narrow-bed cases side by side (cases/tfm/experiments.py's
`shipped`, three outer correctors, and `shipped-outer2`, two; 0.05 m wide, field frames at
100 Hz; about 50 min of both cores) and then compares them.
Exit 0 when the candidate keeps the statistics, 1 when not. Needs Debian's numpy and h5py.
"""
import argparse
import math
import os
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "tfm"))
from experiments import components  # noqa: E402  (4-connected regions, as the experiments find bubbles)

THRESHOLD = 0.3          # alpha_s below this is bubble (the comparison's)
MIN_AREA = 2 * (0.01 / 3) ** 2   # regions smaller than 2 cells of the 3.333 mm grid are left out
SURFACE_HOLD_UP = 0.1
PROFILE_OUTSIDE_SHARE = 0.10


def incomplete_beta(a, b, x):
    """The regularised incomplete beta function I_x(a, b), by its continued fraction (Lentz)."""
    if x <= 0.0 or x >= 1.0:
        return 0.0 if x <= 0.0 else 1.0
    if x > (a + 1) / (a + b + 2):   # the fraction converges fast only below this
        return 1.0 - incomplete_beta(b, a, 1.0 - x)
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)) / a
    tiny = 1e-300
    f, c, d = 1.0, 1.0, 0.0
    for i in range(400):
        m = i // 2
        if i == 0:
            num = 1.0
        elif i % 2 == 0:
            num = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
        else:
            num = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))
        d = 1.0 + num * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + num / c
        c = c if abs(c) > tiny else tiny
        f *= c * d
        if abs(1.0 - c * d) < 1e-14:
            break
    return front * (f - 1.0)


def t_quantile(p, df):
    """Student's t quantile P(T <= t) = p (0.5 <= p < 1) by bisection on the CDF,
    P(T <= t) = 1 - I_{df / (df + t^2)}(df / 2, 1 / 2) / 2 for t >= 0 (no scipy)."""
    lo, hi = 0.0, 1000.0
    for _ in range(60):
        mid = (lo + hi) / 2
        cdf = 1.0 - 0.5 * incomplete_beta(df / 2, 0.5, df / (df + mid * mid))
        lo, hi = (mid, hi) if cdf < p else (lo, mid)
    return (lo + hi) / 2


def load(path, t_from):
    with h5py.File(path, "r") as f:
        times = f["frames/time"][:]
        keep = times >= t_from - 1e-9
        alpha = f["fields/alpha_s"][:len(times)][keep]        # (F, nz, ny, nx)
        vy = f["fields/velocity"][:len(times), ..., 1][keep]  # (F, nz, ny, nx)
        W, H, _ = f.attrs["bed_size"]
    flux = (alpha * vy).mean(axis=1)
    return times[keep], alpha.mean(axis=1), flux, W, H


def batch_metrics(alpha, flux, W, H, profile_row):
    """The metrics of one batch of frames (alpha, flux: (F, ny, nx))."""
    frames, ny, nx = alpha.shape
    dx, dy = W / nx, H / ny
    min_cells = max(1, round(MIN_AREA / (dx * dy)))
    counts, areas, diameters, lowest, bed_cells = [], [], [], [], 0
    for a in alpha:
        found = []
        freeboard = 0
        for r in components((a < THRESHOLD).tolist()):
            if any(y == ny - 1 for y, _ in r):
                freeboard += len(r)
            elif len(r) >= min_cells:
                found.append(r)
        counts.append(len(found))
        bed = ny * nx - freeboard
        bed_cells += bed
        areas.append(sum(len(r) for r in found))
        diameters += [math.sqrt(4 * len(r) * dx * dy / math.pi) for r in found]
        if found:
            lowest.append(min((np.mean([y for y, _ in r]) + 0.5) * dy for r in found))
    hold_up = alpha.mean(axis=(0, 2))
    below = np.nonzero(hold_up < SURFACE_HOLD_UP)[0]
    surface_row = int(below[0]) if below.size else ny
    surface = surface_row * dy
    mean_alpha = alpha.mean(axis=0)
    variance = (alpha ** 2).mean(axis=0) - mean_alpha ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        velocity = flux[:, profile_row, :].sum(axis=0) / alpha[:, profile_row, :].sum(axis=0)
    return {
        "bubbles per frame": float(np.mean(counts)),
        "bubble area fraction": float(np.sum(areas)) / max(bed_cells, 1),
        "mean bubble diameter [m]": float(np.mean(diameters)) if diameters else float("nan"),
        "lowest bubble height [m]": float(np.mean(lowest)) if lowest else float("nan"),
        "bed surface height [m]": surface,
        "alpha_s variance in time, bed cells": float(variance[:surface_row].mean()),
    }, hold_up, velocity


def batches(times, alpha, flux, W, H, batch, profile_height, t_end):
    ny = alpha.shape[1]
    row = min(ny - 1, int(profile_height / (H / ny)))
    t0 = times[0]
    k = int((t_end - t0 + 1e-9) // batch)
    out = []
    for b in range(k):
        sel = (times >= t0 + b * batch - 1e-9) & (times < t0 + (b + 1) * batch - 1e-9)
        out.append(batch_metrics(alpha[sel], flux[sel], W, H, row))
    return out, row


def within(ref, cand, confidence):
    """(difference, allowed, within) of two runs' batch means of one quantity."""
    ref, cand = np.asarray(ref, float), np.asarray(cand, float)
    ref, cand = ref[np.isfinite(ref)], cand[np.isfinite(cand)]
    if len(ref) < 2 or len(cand) < 2:
        return float("nan"), float("nan"), False
    vr, vc = ref.var(ddof=1) / len(ref), cand.var(ddof=1) / len(cand)
    se = math.sqrt(vr + vc)
    if se == 0:
        d = float(cand.mean() - ref.mean())
        return d, 0.0, d == 0
    df = se ** 4 / (vr ** 2 / (len(ref) - 1) + vc ** 2 / (len(cand) - 1)) if vr + vc > 0 else len(ref) - 1
    allowed = t_quantile(0.5 + confidence / 2, max(df, 1.0)) * se
    d = float(cand.mean() - ref.mean())
    return d, allowed, abs(d) <= allowed


EXPERIMENTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "tfm", "experiments.py")


def run_pair(work, end_time):
    """The two narrow-bed runs side by side; returns their field-snapshot files."""
    procs = [subprocess.Popen([sys.executable, EXPERIMENTS, "--out", work, "--only", name, "--width", "0.05",
                               "--end-time", repr(end_time), "--from", "1", "--frame-interval", "0.01", "--nice", "0"])
             for name in ("shipped", "shipped-outer2")]
    if any(p.wait() != 0 for p in procs):
        sys.exit(f"tfm_controls.py: a run failed; see {work}/*/log.twoPhaseEulerFoam")
    return [os.path.join(work, name, "fieldSnapshots.h5") for name in ("shipped", "shipped-outer2")]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference", nargs="?")
    ap.add_argument("candidate", nargs="?")
    ap.add_argument("--run", metavar="WORK", help="run the two narrow-bed cases in WORK first")
    ap.add_argument("--end-time", type=float, default=11.0, help="with --run: the runs' end [s]")
    ap.add_argument("--from", dest="t_from", type=float, default=1.0)
    ap.add_argument("--batch", type=float, default=1.0)
    ap.add_argument("--confidence", type=float, default=0.95)
    ap.add_argument("--profile-height", type=float, default=0.055)
    a = ap.parse_args()
    if a.run:
        a.reference, a.candidate = run_pair(os.path.abspath(a.run), a.end_time)
    elif not (a.reference and a.candidate):
        ap.error("give REFERENCE.h5 and CANDIDATE.h5, or --run WORK")
    runs = [load(p, a.t_from) for p in (a.reference, a.candidate)]
    t_end = min(r[0][-1] for r in runs)
    if t_end - a.t_from < 2 * a.batch:
        sys.exit(f"tfm_controls.py: the runs share {t_end - a.t_from:.2f} s after --from {a.t_from}: fewer than two batches")
    (ref, row), (cand, _) = (batches(*r, a.batch, a.profile_height, t_end) for r in runs)
    H, ny = runs[0][4], runs[0][1].shape[1]
    print(f"window {a.t_from:g}-{t_end:g} s, {len(ref)} and {len(cand)} batches of {a.batch:g} s; "
          f"{a.confidence:.0%} intervals of the difference (Welch)")
    print(f"{'metric':38s} {'reference':>12s} {'candidate':>12s} {'difference':>12s} {'allowed':>10s}")
    ok = True
    for key in ref[0][0]:
        r = [b[0][key] for b in ref]
        c = [b[0][key] for b in cand]
        d, allowed, inside = within(r, c, a.confidence)
        ok &= inside
        print(f"{key:38s} {np.nanmean(r):12.4g} {np.nanmean(c):12.4g} {d:+12.3g} {allowed:10.3g}  "
              f"{'within' if inside else 'OUTSIDE'}")
    for name, index, points in (("hold-up per row below the surface", 1, None),
                                (f"solids v_y across x at {(row + 0.5) * H / ny:.4f} m", 2, None)):
        r = np.array([b[index] for b in ref])
        c = np.array([b[index] for b in cand])
        if index == 1:   # rows below the reference's mean surface
            surface = np.mean([b[0]["bed surface height [m]"] for b in ref])
            r, c = r[:, :int(surface / (H / ny))], c[:, :int(surface / (H / ny))]
        results = [within(r[:, j], c[:, j], a.confidence) for j in range(r.shape[1])]
        outside = sum(1 for _, _, inside in results if not inside)
        share = outside / max(len(results), 1)
        ok &= share <= PROFILE_OUTSIDE_SHARE
        worst = max((abs(d) / al for d, al, _ in results if al > 0), default=float("nan"))
        print(f"{name}: {outside} of {len(results)} points outside ({share:.0%}; allowed "
              f"{PROFILE_OUTSIDE_SHARE:.0%}), largest |difference| / allowed {worst:.2f}  "
              f"{'within' if share <= PROFILE_OUTSIDE_SHARE else 'OUTSIDE'}")
    print("PASS: the candidate keeps the statistics" if ok else "FAIL: the candidate changes the statistics")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
