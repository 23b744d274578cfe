#!/usr/bin/python3
"""Short TFM closure experiments on a narrow bed (issue: a TFM that bubbles like the bed it models).

Each experiment is the JJ-walled TFM case of case 1 (launcher/ligfoam/tfm_writer.py) narrowed to
--width (default 0.05 m: 15 x 60 x 3 cells), run to --end-time with field frames every
--frame-interval (200 Hz), and changed in one thing from the baseline (EXPERIMENTS below). The
diagnostics of each run's frames after --from: bubbles per frame and bubble area fraction
(alpha_s < 0.3 regions of >= 2 cells not touching the top row, 4-connected, as ligfoam-compare
finds them), the height of the lowest bubble, the alpha_s distribution of the bed cells in
height bands, the time-averaged alpha_s of the bottom band, and the left-right asymmetry (RMS of
the time-averaged map minus its mirror image).

usage: experiments.py --out DIR [--only NAME,...] [--width 0.05] [--end-time 3] [--from 1]
                      [--jobs 1] [--table-only]
Writes DIR/<name>/ (the case, log, fieldSnapshots.h5), DIR/<name>/diagnostics.json and
DIR/experiments.md (the table). Needs the build (build/lib) and Debian's numpy and h5py.
"""
import argparse
import json
import os
import random
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUILD = os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(ROOT, "build"))

sys.path.insert(0, os.path.join(ROOT, "launcher"))
from ligfoam import casefile, tfm as launcher_tfm  # noqa: E402
from ligfoam.tfm_writer import TfmCase, add_field_snapshots, write  # noqa: E402

# Chialvo & Sundaresan (2013): the kinetic theory's effective restitution for frictional spheres,
# e_eff = e - 1.5 mu exp(-3 mu); for the DEM's e = 0.9, mu = 0.577: 0.747.
E_EFFECTIVE = casefile.effective_restitution(0.9, 0.577)
E_EFFECTIVE_3 = float(f"{E_EFFECTIVE:.3f}")   # as the tables give it
# The closures that case 1's file ships ([tfm] and [contact]), as `ligfoam tfm case1` writes them
SHIPPED = launcher_tfm.closures(casefile.load("case1"))


def sub(path, pattern, replacement):
    with open(path) as f:
        text = f.read()
    new, n = re.subn(pattern, replacement, text, flags=re.M)
    if n == 0:
        sys.exit(f"experiments.py: {path}: no /{pattern}/ to change")
    with open(path, "w") as f:
        f.write(new)


def seeded_bed(seed, amplitude=0.05):
    """alpha_s of the initial bed perturbed cell by cell by +-amplitude (relative, uniform), so
    that the bed is not mirror-symmetric; alpha.air follows. Written over setFields' fields."""
    def edit(case, cells):
        nx, ny, nz = cells
        dy = 0.2 / ny
        rng = random.Random(seed)
        alpha = []
        for _ in range(nz):
            for iy in range(ny):
                for _ in range(nx):
                    a = 0.6 * (1 + amplitude * (2 * rng.random() - 1)) if (iy + 0.5) * dy < 0.06 else 0.0
                    alpha.append(min(a, 0.62))
        for name, values in (("alpha.particles", alpha), ("alpha.air", [1 - a for a in alpha])):
            with open(os.path.join(case, "0.orig", name)) as f:
                text = f.read().replace("format      binary;", "format      ascii;")
            field = "internalField   nonuniform List<scalar>\n%d\n(\n%s\n);" % (len(values), "\n".join(f"{v:.6f}" for v in values))
            text, n = re.subn(r"^internalField\s+uniform\s+[-0-9.e]+;", field, text, flags=re.M)
            if n != 1:
                sys.exit(f"experiments.py: {case}/0.orig/{name}: no uniform internalField to replace")
            with open(os.path.join(case, "0", name), "w") as f:
                f.write(text)
    return edit


def schaeffer(case, cells):
    sub(os.path.join(case, "constant", "turbulenceProperties.particles"), r"frictionalStressModel\s+JohnsonJackson;",
        "frictionalStressModel   Schaeffer;\n        SchaefferCoeffs { phi 30; }")


def inlet_noise(seed, amplitude=0.2):
    """A fixed random pattern of the inlet's superficial velocity, +-amplitude (relative, uniform,
    mean kept) face by face: a distributor whose holes are not all alike."""
    def edit(case, cells):
        nx, _, nz = cells
        rng = random.Random(seed)
        factors = [1 + amplitude * (2 * rng.random() - 1) for _ in range(nx * nz)]
        mean = sum(factors) / len(factors)
        path = os.path.join(case, "0", "U.air")
        with open(path) as f:
            text = f.read()
        m = re.search(r"inletVelocity\s+uniform\s+\(0 ([0-9.e+-]+) 0\);", text)
        if not m:
            sys.exit(f"experiments.py: {path}: no uniform inletVelocity")
        u = float(m.group(1))
        values = "\n".join(f"(0 {u * x / mean:.6g} 0)" for x in factors)
        text = text.replace(m.group(0), f"inletVelocity   nonuniform List<vector> {len(factors)}\n(\n{values}\n);")
        with open(path, "w") as f:
            f.write(text)
    return edit


def two_dimensional(case, cells):
    """No front and rear walls: one cell across the thickness, the z faces empty."""
    sub(os.path.join(case, "system", "blockMeshDict"), r"frontWall\s+\{ type wall;", "frontWall  { type empty;")
    sub(os.path.join(case, "system", "blockMeshDict"), r"rearWall\s+\{ type wall;", "rearWall   { type empty;")
    for name in os.listdir(os.path.join(case, "0.orig")):
        path = os.path.join(case, "0.orig", name)
        with open(path) as f:
            text = f.read()
        text = re.sub(r"(frontWall|rearWall)\s*\{[^}]*\}", r"\1 { type empty; }", text)
        text = re.sub(r"boundaryField\s*\{", "boundaryField\n{\n    frontWall { type empty; }\n    rearWall { type empty; }",
                      text, count=1) if "frontWall" not in text else text
        with open(path, "w") as f:
            f.write(text)
    env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam")
    for cmd in (["blockMesh"], ["rm", "-rf", "0"], ["cp", "-r", "0.orig", "0"], ["setFields"]):
        subprocess.run(cmd, cwd=case, check=True, stdout=subprocess.DEVNULL, env=env)


def courant(value):
    def edit(case, cells):
        sub(os.path.join(case, "system", "controlDict"), r"^maxCo\s+[0-9.e-]+;", f"maxCo           {value};")
    return edit


def no_slip_side_walls(case, cells):
    """The side walls (x = 0, W) no-slip for the solids, as OpenFOAM's fluidisedBed tutorial has
    them: the DEM's walls have friction, and a nearly free-slip side wall (JJ, specularity 0.005)
    lets the bed stay uniform across x."""
    for folder in ("0.orig", "0"):
        sub(os.path.join(case, folder, "U.particles"), r"sideWalls\s*\{[^}]*\}",
            "sideWalls   { type noSlip; }")


def phase_pressure(case, cells):
    """OpenFOAM's fluidisedBed tutorial's solids stress: the phasePressure model (a particle
    pressure that only stops packing, no kinetic-theory viscosity or granular temperature). A
    diagnostic, not a candidate closure: it says whether the kinetic theory damps the bubbles."""
    sub(os.path.join(case, "constant", "turbulenceProperties.particles"), r"RASModel\s+kineticTheory;",
        "RASModel        phasePressure;\n    phasePressureCoeffs { preAlphaExp 500; expMax 1000; alphaMax 0.63; g0 1000; }")


def kinetic_theory(**entries):
    """Kinetic-theory entries of turbulenceProperties.particles replaced (viscosityModel none, ...)."""
    def edit(case, cells):
        for key, value in entries.items():
            sub(os.path.join(case, "constant", "turbulenceProperties.particles"), rf"^(\s*){key}\s+[^;]+;",
                rf"\g<1>{key} {value};")
    return edit


def outer_correctors(n):
    """PIMPLE's nOuterCorrectors (the template's 3): a control of the solver, not a closure."""
    def edit(case, cells):
        sub(os.path.join(case, "system", "fvSolution"), r"^(\s*)nOuterCorrectors\s+\d+;", rf"\g<1>nOuterCorrectors {n};")
    return edit


def combined(*edits):
    def edit(case, cells):
        for e in edits:
            e(case, cells)
    return edit


# The 2-D control's grid and walls, and the third round's kinetic theory at the DEM's Theta (no
# J2, e_eff for the DEM's friction; the walls keep e 0.9), shared by the experiments built on them.
TWO_D = {"cells": "NXx60x1"}
TWO_D_NO_SLIP = combined(two_dimensional, no_slip_side_walls)
DEM_THETA = {"restitution": E_EFFECTIVE_3, "wall_restitution": 0.9, "theta_slip_production": "off"}
E_TEXT = f"e = {E_EFFECTIVE:.3f}"

# name: (TfmCase values, an edit of the written case or None, what it changes)
EXPERIMENTS = {
    "baseline": ({}, None, "the first closures: JohnsonJackson friction from alpha_s 0.5, e = 0.9, uniform bed"),
    "shipped": (SHIPPED, None, "case 1's shipped [tfm] closures: no J2, e_eff, friction from alpha_s 0.59 (docs/tfm.md)"),
    "shipped-outer2": (SHIPPED, outer_correctors(2), "the shipped closures with two outer correctors instead of "
                       "three (a solver control: docs/tfm.md)"),
    "friction-0.59": ({"alpha_min_friction": 0.59}, None,
                      "JohnsonJackson friction from alpha_s 0.59 (near the packing limit, as MFIX's usual onset)"),
    "schaeffer-0.59": ({"alpha_min_friction": 0.59}, schaeffer,
                       "Schaeffer's friction (MFIX's usual model) from alpha_s 0.59"),
    "seed-1": ({}, seeded_bed(1), "initial alpha_s perturbed +-5 % cell by cell (seed 1)"),
    "seed-2": ({}, seeded_bed(2), "initial alpha_s perturbed +-5 % cell by cell (seed 2)"),
    "e-eff": ({"restitution": E_EFFECTIVE_3, "wall_restitution": 0.9}, None,
              f"kinetic-theory e = {E_EFFECTIVE:.3f}: the DEM's friction folded in (Chialvo & Sundaresan 2013)"),
    "co-0.25": ({}, courant(0.25), "maxCo 0.25 instead of 0.5"),
    "inlet-noise": ({}, inlet_noise(1), "inlet superficial velocity +-20 % face by face, a fixed random pattern"),
    "drag-gidaspow": ({"drag": "Gidaspow"}, None, "Gidaspow's drag (OpenFOAM's GidaspowErgunWenYu) instead of Beetstra's"),
    "2d": (TWO_D, two_dimensional, "2-D control: no front and rear walls (one cell across, empty)"),
    "2d-noslip-sides": (TWO_D, TWO_D_NO_SLIP,
                        "2-D control with no-slip side walls for the solids"),
    "2d-phase-pressure": (TWO_D, combined(TWO_D_NO_SLIP, phase_pressure),
                          "2-D, no-slip side walls, the tutorial's phasePressure solids stress (no kinetic theory)"),
    "2d-kt-no-viscosity": (TWO_D, combined(TWO_D_NO_SLIP, kinetic_theory(viscosityModel="none")),
                           "2-D, no-slip side walls, kinetic theory without its viscosity (viscosityModel none)"),
    "2d-kt-no-friction": ({**TWO_D, "alpha_min_friction": 0.62}, TWO_D_NO_SLIP,
                          "2-D, no-slip side walls, kinetic theory, friction only from alpha_s 0.62"),
    "2d-kt-equilibrium": (TWO_D, combined(TWO_D_NO_SLIP, kinetic_theory(equilibrium="on")),
                          "2-D, no-slip side walls, kinetic theory with algebraic (equilibrium) Theta"),
    "2d-kt-tutorial": (TWO_D, combined(TWO_D_NO_SLIP, kinetic_theory(
        viscosityModel="Gidaspow", conductivityModel="Gidaspow", granularPressureModel="Lun",
        radialModel="SinclairJackson")),
        "2-D, no-slip side walls, the tutorial's kinetic-theory set (Gidaspow, Lun, SinclairJackson)"),
    "2d-kt-no-slip-production": ({**TWO_D, "theta_slip_production": "off"}, TWO_D_NO_SLIP,
                                 "2-D, no-slip side walls, kinetic theory without v1912's mean-slip production of Theta (J2)"),
    "2d-kt-no-slip-production-e-eff": ({**TWO_D, **DEM_THETA}, TWO_D_NO_SLIP,
                                        f"2-D, no-slip side walls, no J2, and {E_TEXT} (the DEM's friction folded in)"),
    "2d-kt-dem-theta-no-friction": ({**TWO_D, **DEM_THETA, "alpha_min_friction": 0.62}, TWO_D_NO_SLIP,
                                     f"2-D, no-slip side walls, no J2, {E_TEXT}, friction only from alpha_s 0.62"),
    "2d-kt-dem-theta-friction-0.59": ({**TWO_D, **DEM_THETA, "alpha_min_friction": 0.59}, TWO_D_NO_SLIP,
                                       f"2-D, no-slip side walls, no J2, {E_TEXT}, friction from alpha_s 0.59"),
    "2d-kt-dem-theta-alpha-max-0.61": ({**TWO_D, **DEM_THETA, "alpha_max": 0.61, "alpha_min_friction": 0.6},
                                        TWO_D_NO_SLIP, f"2-D, no-slip side walls, no J2, {E_TEXT}, packing limit 0.61 "
                                        "(the DEM's packed bed), friction from 0.60"),
    "2d-kt-dem-theta-schaeffer": ({**TWO_D, **DEM_THETA, "alpha_min_friction": 0.59},
                                   combined(TWO_D_NO_SLIP, schaeffer),
                                   f"2-D, no-slip side walls, no J2, {E_TEXT}, Schaeffer's friction from 0.59"),
    "2d-fine-kt-dem-theta-no-friction": ({"cells": "2NXx120x1", **DEM_THETA, "alpha_min_friction": 0.62},
                                          TWO_D_NO_SLIP, "2d-kt-dem-theta-no-friction on a 1.667 mm grid"),
    "2d-kt-dem-theta-inlet-noise": ({**TWO_D, **DEM_THETA, "alpha_min_friction": 0.62},
                                     combined(TWO_D_NO_SLIP, inlet_noise(1)),
                                     "2d-kt-dem-theta-no-friction with the inlet's +-20 % fixed random pattern"),
    "kt-dem-theta-no-friction": ({**DEM_THETA, "alpha_min_friction": 0.62}, None,
                                 f"the baseline (3-D, JJ walls) with no J2, {E_TEXT}, friction only from alpha_s 0.62"),
    "kt-no-slip-production": ({"theta_slip_production": "off"}, None,
                              "the baseline without v1912's mean-slip production of Theta (J2)"),
    "2d-fine": ({"cells": "2NXx120x1"}, two_dimensional, "2-D control on a 1.667 mm grid (half the cell size)"),
    "noslip-sides": ({}, no_slip_side_walls, "side walls no-slip for the solids (front and rear JJ as the baseline)"),
}


def run_experiment(name, a):
    values, edit, _ = EXPERIMENTS[name]
    case = os.path.join(a.out, name)
    nx = round(a.width / (0.01 / 3))
    values = dict(values)
    # an experiment's own grid ("NX" the width's)
    cells = tuple(int(n) for n in values.pop("cells", "NXx60x3").replace("2NX", str(2 * nx)).replace("NX", str(nx))
                  .split("x"))
    if not os.path.isdir(case):
        write(TfmCase(variant="JJ", lib_dir=os.path.join(BUILD, "lib"), width=a.width, cells=cells,
                      end_time=a.end_time, write_interval=0.5, prepare=True, **values), case)
        if edit:
            edit(case, cells)
        add_field_snapshots(case, os.path.join(BUILD, "lib"), a.frame_interval, cells, variant=name)
    snapshots = os.path.join(case, "fieldSnapshots.h5")
    if not os.path.exists(os.path.join(case, "done")):
        env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam")
        t0 = time.time()
        with open(os.path.join(case, "log.twoPhaseEulerFoam"), "w") as log:
            r = subprocess.run(["nice", "-n", str(a.nice), launcher_tfm.TFM_SOLVER, "-case", case], stdout=log,
                               stderr=subprocess.STDOUT, env=env)
        if r.returncode != 0:
            print(f"{name}: twoPhaseEulerFoam failed (exit {r.returncode}); see {case}/log.twoPhaseEulerFoam")
            return
        with open(os.path.join(case, "done"), "w") as f:
            f.write(f"{time.time() - t0:.0f} wall s\n")
    diagnostics = diagnose(snapshots, a.from_time)
    with open(os.path.join(case, "done")) as f:
        diagnostics["wallSeconds"] = float(f.read().split()[0])
    with open(os.path.join(case, "diagnostics.json"), "w") as f:
        json.dump(diagnostics, f, indent=1)
    print(f"{name}: {diagnostics['bubblesPerFrame']:.2f} bubbles per frame")


def components(mask):
    """4-connected regions of a boolean (ny, nx) list of lists: lists of (iy, ix)."""
    ny, nx = len(mask), len(mask[0])
    seen = [[False] * nx for _ in range(ny)]
    regions = []
    for y0 in range(ny):
        for x0 in range(nx):
            if not mask[y0][x0] or seen[y0][x0]:
                continue
            stack, region = [(y0, x0)], []
            seen[y0][x0] = True
            while stack:
                y, x = stack.pop()
                region.append((y, x))
                for yy, xx in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
                    if 0 <= yy < ny and 0 <= xx < nx and mask[yy][xx] and not seen[yy][xx]:
                        seen[yy][xx] = True
                        stack.append((yy, xx))
            regions.append(region)
    return regions


def diagnose(path, t_from, threshold=0.3, min_area=2 * (0.01 / 3) ** 2, bands=(0.0, 0.03, 0.06, 0.09)):
    import h5py
    import numpy as np
    with h5py.File(path, "r") as f:
        times = f["frames/time"][:]
        alpha = f["fields/alpha_s"][:len(times)].mean(axis=1)   # thickness average: (F, ny, nx)
        W, H, _ = f.attrs["bed_size"]
    keep = times >= t_from - 1e-9
    alpha, times = alpha[keep], times[keep]
    frames, ny, nx = alpha.shape
    dy = H / ny
    min_cells = round(min_area / (dy * W / nx))   # 2 cells of the 3.333 mm grid, on any grid
    bubbles, bubble_cells, bed_cells, lowest = 0, 0, 0, []
    heights = []
    band_hist = {b: np.zeros(4) for b in range(len(bands) - 1)}
    for a in alpha:
        regions = components((a < threshold).tolist())
        freeboard = set()
        frame_bubbles = []
        for r in regions:
            if any(y == ny - 1 for y, _ in r):
                freeboard.update(r)
            elif len(r) >= min_cells:
                frame_bubbles.append(r)
        bubbles += len(frame_bubbles)
        cells_in_bubbles = sum(len(r) for r in frame_bubbles)
        bubble_cells += cells_in_bubbles
        bed_cells += ny * nx - len(freeboard)
        centres = [(np.mean([y for y, _ in r]) + 0.5) * dy for r in frame_bubbles]
        heights += centres
        if centres:
            lowest.append(min(centres))
        for b in range(len(bands) - 1):
            rows = slice(int(round(bands[b] / dy)), int(round(bands[b + 1] / dy)))
            v = a[rows].ravel()
            band_hist[b] += [np.sum(v < 0.3), np.sum((v >= 0.3) & (v < 0.45)), np.sum((v >= 0.45) & (v < 0.55)),
                             np.sum(v >= 0.55)]
    mean_map = alpha.mean(axis=0)
    bed = mean_map > 0.05
    asymmetry = float(np.sqrt(np.mean((mean_map - mean_map[:, ::-1])[bed] ** 2))) if bed.any() else 0.0
    bottom_rows = int(round(0.03 / dy))
    bottom = mean_map[:bottom_rows]
    # Plane voidage waves keep each row of the bottom band uniform across x in every frame; bubbles
    # do not. The frame-by-frame SD across x of each bottom row, averaged, tells them apart.
    across_x = float(alpha[:, :bottom_rows, :].std(axis=2).mean()) if frames else 0.0
    return {
        "frames": int(frames), "window": [float(times[0]), float(times[-1])] if frames else [],
        "bubblesPerFrame": bubbles / max(frames, 1),
        "bubbleAreaFraction": bubble_cells / max(bed_cells, 1),
        "lowestBubbleHeight_m": float(np.mean(lowest)) if lowest else None,
        "shareOfBubblesBelow3cm": float(np.mean(np.array(heights) < 0.03)) if heights else None,
        "framesWithBubbles": len(lowest) / max(frames, 1),
        "bottomBandMeanAlpha": float(bottom.mean()), "bottomBandInstantSpreadAcrossX": across_x, "bottomBandAlphaSpreadAcrossX": float(bottom.mean(axis=0).std()),
        "densestMeanCell": float(mean_map.max()),
        "asymmetryRms": asymmetry,
        "alphaShareByBand": {f"{bands[b]:.2f}-{bands[b + 1]:.2f} m": (band_hist[b] / max(band_hist[b].sum(), 1)).tolist()
                             for b in band_hist},
    }


def table(a):
    rows = ["| experiment | change | bubbles / frame | bubble area | frames with bubbles | lowest bubble [cm] "
            "| bubbles below 3 cm | bottom 3 cm: mean alpha_s (x spread) | bottom 3 cm: SD across x per frame | densest mean cell | asymmetry RMS "
            "| 0-3 cm: alpha_s <0.3 / 0.3-0.45 / 0.45-0.55 / >=0.55 | wall s |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, (_, _, what) in EXPERIMENTS.items():
        path = os.path.join(a.out, name, "diagnostics.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            d = json.load(f)
        low = "–" if d["lowestBubbleHeight_m"] is None else f"{100 * d['lowestBubbleHeight_m']:.1f}"
        below = "–" if d["shareOfBubblesBelow3cm"] is None else f"{d['shareOfBubblesBelow3cm']:.2f}"
        band = next(iter(d["alphaShareByBand"].values()))
        across = f"{d['bottomBandInstantSpreadAcrossX']:.3f}" if "bottomBandInstantSpreadAcrossX" in d else "–"
        rows.append(f"| {name} | {what} | {d['bubblesPerFrame']:.2f} | {d['bubbleAreaFraction']:.3f} "
                    f"| {d['framesWithBubbles']:.2f} | {low} | {below} | {d['bottomBandMeanAlpha']:.3f} "
                    f"({d['bottomBandAlphaSpreadAcrossX']:.3f}) | {across} | {d['densestMeanCell']:.3f} | {d['asymmetryRms']:.4f} "
                    f"| {' / '.join(f'{x:.2f}' for x in band)} | {d['wallSeconds']:.0f} |")
    text = "\n".join(rows) + "\n"
    with open(os.path.join(a.out, "experiments.md"), "w") as f:
        f.write(text)
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--only", help="comma-separated experiment names (default: all): " + ", ".join(EXPERIMENTS))
    ap.add_argument("--width", type=float, default=0.05)
    ap.add_argument("--end-time", type=float, default=3.0)
    ap.add_argument("--from", dest="from_time", type=float, default=1.0, help="start of the diagnostics window [s]")
    ap.add_argument("--frame-interval", type=float, default=0.005)
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--table-only", action="store_true")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    names = a.only.split(",") if a.only else list(EXPERIMENTS)
    unknown = [n for n in names if n not in EXPERIMENTS]
    if unknown:
        sys.exit(f"experiments.py: --only {','.join(unknown)}: unknown; allowed: {', '.join(EXPERIMENTS)}")
    os.makedirs(a.out, exist_ok=True)
    if not a.table_only:
        for name in names:
            run_experiment(name, a)
    table(a)


if __name__ == "__main__":
    main()
