#!/usr/bin/python3
"""End-to-end smoke test of the `ligfoam` launcher: pack a 0.01 m wide bed (4,641 spheres), then
`ligfoam pipeline case1` for 0.2 s — coupled CFD-DEM, calibration, both TFM reruns, comparison —
and check that every stage left what the next one reads, with sane contents:
  - the packed bed's height within 0.060 +- 0.004 m (the narrow column packs a little looser);
  - particle snapshots at 50 Hz: 11 frames of 4,641 particles over 0 .. 0.2 s;
  - a calibration with finite A and B and the include file the TFM patch reads;
  - field snapshots of both TFM runs and a report naming all three sources.
The physics of each stage is validated elsewhere; this test guards the glue.

usage: pipeline_smoke.py <build/bin/ligfoam> <work dir>
"""
import json
import math
import os
import shutil
import subprocess
import sys

import h5py


def main():
    ligfoam, work = sys.argv[1], os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, LIGFOAM_RUN_DIR=work)
    errors = []

    def run(*args):
        r = subprocess.run([ligfoam, *args], env=env, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"FAIL: ligfoam {' '.join(args)} exited {r.returncode}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
        return r.stdout

    run("pack-bed", "--width", "0.01")
    packed = json.load(open(os.path.join(work, "packedBed-w0.01", "packedBed.json")))
    if packed["particles"] != 4641 or abs(packed["bedHeight"] - 0.060) > 0.004:
        errors.append(f"packed bed: {packed['particles']} particles, height {packed['bedHeight']:.4f} m")
    if os.path.exists(os.path.join(work, "packedBed-w0.01.partial")):
        errors.append("the .partial folder of the packing is still there")

    # the coupled run on 2 ranks, as in the demo
    run("pipeline", "case1", "--np", "2", "--width", "0.01", "--end-time", "0.2", "--calibrate-from", "0.05")
    top = os.path.join(work, "case1-pipeline")
    with h5py.File(os.path.join(top, "coupled", "particles.h5"), "r") as f:
        times, counts = f["frames/time"][:], f["frames/count"][:]
    if len(times) != 11 or abs(times[-1] - 0.2) > 1e-9 or any(c != 4641 for c in counts):
        errors.append(f"particle snapshots: times {list(times)}, counts {sorted(set(counts))}")
    cal = json.load(open(os.path.join(top, "calibration", "calibration.json")))
    fit = cal.get("fit", cal)
    a, b = fit.get("A"), fit.get("B")
    if not (isinstance(a, float) and isinstance(b, float) and math.isfinite(a) and math.isfinite(b)):
        errors.append(f"calibration A, B not finite numbers: {a}, {b}")
    include = open(os.path.join(top, "calibration", "wallCalibration")).read()
    if not all(f"\n{k} " in include for k in ("A", "B", "Z")):
        errors.append("wallCalibration lacks A, B or Z")
    for variant in ("tfm-newBC", "tfm-JJ"):
        with h5py.File(os.path.join(top, variant, "fieldSnapshots.h5"), "r") as f:
            n = len(f["frames/time"])
        if n < 10:
            errors.append(f"{variant}: {n} field frames, expected 11 at 50 Hz over 0.2 s")
    report = open(os.path.join(top, "compare", "report.md")).read()
    for source in ("DEM", "TFM new BC", "TFM JJ"):
        if source not in report:
            errors.append(f"report does not mention {source}")
    if errors:
        sys.exit("FAIL: " + "; ".join(errors))
    print(f"OK: packed {packed['bedHeight']:.4f} m; {len(times)} particle frames; A = {a:.4g}, B = {b:.4g}; report with 3 sources")


if __name__ == "__main__":
    main()
