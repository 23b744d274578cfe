#!/usr/bin/python3
"""Scale-out of the coupled solver beyond 2 ranks, for correctness and traffic (not speed: on a
2-core machine 4 and 8 ranks are oversubscribed). Weak scaling: a bed 0.01 m wide per rank, 2320
spheres each (the column bed of the tests, side by side), P = 2, 4, 8.

usage: bench/scale_out.py [--ranks 2,4,8] [--work DIR] [--build DIR] [--pressure-tolerance 1e-12]

For each P: the bed packed once (ligfoam-pack-bed), then 20 CFD steps (every pressure solve to
1e-12, or --pressure-tolerance) on 1 rank, on 1 rank with the inlet 1e-12 higher (the round-off twin of
tests/integration/solver/solver_parallel.py), and on P ranks (OpenFOAM split in x like
LIGGGHTS). Prints, side by side:
  - per rank: DEM particles, copies routed and the off-rank ones per coupling step, bytes sent,
    peak memory (the solver's "exchange traffic" lines), against the model of
    docs/parallel-exchange.md: copies = n (1 + h), off-rank = n h with h the fraction of a rank's
    particles whose sphere crosses one of its x faces (measured from the particles at t = 0, and
    the model's d / (2 L) per face), 22 doubles a copy;
  - P ranks against 1 rank, per particle and per cell, as the ratio to the twin's divergence
    (solver.parallel.dynamic passes at 20).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import types

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "integration", "solver"))
import solver_parallel as sp  # noqa: E402

SHARE_WIDTH, SHARE_PARTICLES, STEPS = 0.01, 2320, 20
TRAFFIC = re.compile(r"^\[(\d+)\] exchange traffic per coupling step: (\S+) particle copies routed \((\S+) off-rank\) "
                     r"of (\d+) DEM particles; (\S+) bytes sent \((\S+) off-rank\); peak memory (\S+) MB")


def pack(build, work, ranks):
    out = os.path.join(work, f"packed-{ranks}")
    restart = os.path.join(out, "packedBed.restart")
    if not os.path.isfile(restart):
        cmd = ["mpirun", "--allow-run-as-root", "-np", str(min(ranks, 2)), os.path.join(build, "dem-side", "ligfoam-pack-bed"),
               "-o", out, "--particles", str(SHARE_PARTICLES * ranks), "--width", repr(SHARE_WIDTH * ranks)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return restart


def runs(build, work, ranks, restart, pressure_tolerance):
    a = types.SimpleNamespace(solver=os.path.join(build, "foam-side", "solvers", "ligfoamCoupledFoam"),
                              make_case=os.path.join(ROOT, "cases", "coupled", "make_case.py"),
                              blockmesh="/usr/bin/blockMesh", mpiexec="/usr/bin/mpiexec", restart=restart,
                              work=os.path.join(work, f"P{ranks}"))
    os.makedirs(a.work, exist_ok=True)
    width = ["--width", repr(SHARE_WIDTH * ranks), "--pressure-tolerance", pressure_tolerance]
    last = f"{STEPS * sp.DT:.6g}"

    def run(name, np_, extra=()):
        # coupled_run takes the bed width of the column tests; this bed is P times wider
        return sp.coupled_run(a, name, np_, steps=STEPS, snapshot_rate=1 / sp.DT, reconstruct=last,
                              extra=list(width) + list(extra))
    serial = run("np1", 1)
    twin = run("np1.twin", 1, ["--velocity", repr(sp.BED_VELOCITY * (1 + sp.TWIN_PERTURBATION))])
    case = run(f"np{ranks}", ranks)
    return serial, twin, case, last


def crossing_fraction(case, ranks):
    """h per rank from the particles at t = 0: spheres that cross an x face of its slab."""
    import h5py
    with h5py.File(os.path.join(case, "particles.h5"), "r") as f:
        n = int(f["frames/count"][0])
        x = f["particles/position"][:n, 0]
        d = f["particles/diameter"][:n]
    h = []
    for r in range(ranks):
        lo, hi = r * SHARE_WIDTH, (r + 1) * SHARE_WIDTH
        mine = (x >= lo) & (x < hi)
        faces = [f for f in (lo, hi) if 0 < f < ranks * SHARE_WIDTH]
        crossing = np.zeros(mine.sum(), bool)
        for face in faces:
            crossing |= np.abs(x[mine] - face) < d[mine] / 2
        h.append(crossing.mean())
    return h


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ranks", default="2,4,8")
    ap.add_argument("--work", default=os.path.join(ROOT, "run", "bench-scale-out"))
    ap.add_argument("--build", default=os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(ROOT, "build")))
    ap.add_argument("--pressure-tolerance", default=sp.PRESSURE_TOLERANCE,
                    help="every pressure solve's tolerance (serial: cartesianMG-PCG, decomposed: GAMG)")
    a = ap.parse_args()
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                      OMPI_MCA_rmaps_base_oversubscribe="1", WM_PROJECT_DIR="/usr/share/openfoam")
    report = {}
    for ranks in [int(r) for r in a.ranks.split(",")]:
        restart = pack(a.build, a.work, ranks)
        serial, twin, case, last = runs(a.build, a.work, ranks, restart, a.pressure_tolerance)
        lines = [TRAFFIC.match(l) for l in open(os.path.join(case, "log.run"))]
        per_rank = sorted((int(m.group(1)), [float(g) for g in m.groups()[1:]]) for m in lines if m)
        h = crossing_fraction(case, ranks)
        print(f"\n== {ranks} ranks: bed {SHARE_WIDTH * ranks:g} m wide, {SHARE_PARTICLES * ranks} spheres ==")
        print("rank  DEM particles  copies (model n(1+h))  off-rank (model n h)  h measured (d/2L a face)  "
              "kB sent (off-rank)  bytes per copy  peak MB")
        rows = []
        for (r, (copies, off, n, sent, off_sent, mem)), hr in zip(per_rank, h):
            faces = 1 if r in (0, ranks - 1) else 2
            rows.append({"rank": r, "particles": n, "copies": copies, "offRankCopies": off, "h": hr,
                         "bytesSent": sent, "offRankBytesSent": off_sent, "peakMemoryMB": mem})
            print(f"{r:4d}  {n:13.0f}  {copies:8.0f} ({n * (1 + hr):8.0f})    {off:8.0f} ({n * hr:7.0f})     "
                  f"{hr:.3f} ({faces * 1.14e-3 / (2 * SHARE_WIDTH):.3f})             {sent / 1e3:7.1f} ({off_sent / 1e3:6.1f})"
                  f"   {sent / max(copies, 1):8.1f}        {mem:6.1f}")
        ratios, absolute = {}, {}
        for what, envelope, got in zip(("particle dx", "particle dv"), sp.particle_differences(serial, twin),
                                       sp.particle_differences(serial, case)):
            ratios[what], absolute[what] = got / envelope, (envelope, got)
        for field in ("U", "p_rgh", "voidfraction", "Ksl", "dragSource"):
            absolute[field] = (sp.field_difference(serial, twin, last, field), sp.field_difference(serial, case, last, field))
            ratios[field] = absolute[field][1] / absolute[field][0]
        print(f"{ranks} ranks against 1, over {STEPS} steps, as multiples of the round-off twin's divergence "
              f"(the test's limit: {STEPS}): " + ", ".join(f"{k} {v:.2f}" for k, v in ratios.items()))
        print("  the differences themselves, twin / P ranks: "
              + ", ".join(f"{k} {t:.2e} / {g:.2e}" for k, (t, g) in absolute.items()))
        report[ranks] = {"ranks": rows, "againstSerialOverTwin": ratios, "pressureTolerance": a.pressure_tolerance,
                         "differences": {k: {"twin": t, "ranks": g} for k, (t, g) in absolute.items()}}
    with open(os.path.join(a.work, "scale_out.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(f"\n{a.work}/scale_out.json")


if __name__ == "__main__":
    main()
