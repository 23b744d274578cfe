#!/usr/bin/python3
"""The regression tier: the key numbers of a short full pipeline (the user's bed of
tests/integration/launcher/pipeline_smoke.py, 0.2 s) against committed reference values.

    pipeline_regression.py check <pipeline folder> <reference.json>
    pipeline_regression.py reference <build/bin/ligfoam> <work dir> <reference.json>

`check` compares each number with its reference within the tolerance stored beside it. The
numbers are bit for bit the same from run to run on one machine; a change of the code's floating
point order, or another CPU's libm, starts a chaotic divergence. `reference` measures how far such
a divergence carries each number in 0.2 s: it runs the pipeline five times, the case as it is and
with its restitution moved by 1e-12 ... 4e-12 (relative), and stores each number's value with the
tolerance max(5 x the spread of the five, 1e-9 x |value|). (Three runs were too few: a fourth
fell outside 5 x their spread.) A result outside it is a change
of behaviour, which a new reference must explain in its commit.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "launcher"))
import pipeline_smoke  # noqa: E402  (the user's bed and its case file)

SPREAD_FACTOR = 5.0
FLOOR = 1e-9


def numbers(top):
    """The key numbers of the pipeline in `top` (the folder `ligfoam pipeline` made)."""
    log = os.path.join(top, "coupled", "log.ligfoamCoupledFoam")
    num = r"([-+0-9.eE]+)"
    times, heights, velocities, drops = [], [], [], []
    t = None
    with open(log) as f:
        for line in f:
            m = re.match(rf"particles t = {num} meanVelocity \({num} {num} {num}\) meanPosition \({num} {num} {num}\)", line)
            if m:
                t = float(m.group(1))
                times.append(t)
                velocities.append(float(m.group(3)))
                heights.append(float(m.group(6)))
                continue
            m = re.match(rf"bedPressure inlet {num} outlet {num}", line)
            if m and t is not None:
                drops.append((t, float(m.group(1)) - float(m.group(2))))
    times, heights, velocities = map(np.array, (times, heights, velocities))
    late = times >= 0.1
    out = {
        "coupled: bed pressure drop, mean over t >= 0.1 s [Pa]": float(np.mean([p for s, p in drops if s >= 0.1])),
        "coupled: mean particle height, mean over t >= 0.1 s [m]": float(np.mean(heights[late])),
        "coupled: mean particle height at the end [m]": float(heights[-1]),
        "coupled: rms of the mean vertical particle velocity over t >= 0.1 s [m/s]":
            float(np.sqrt(np.mean(velocities[late] ** 2))),
    }
    with open(os.path.join(top, "calibration", "calibration.json")) as f:
        cal = json.load(f)
    out["calibration: A"] = cal["A"]
    out["calibration: B"] = cal["B"]
    with open(os.path.join(top, "compare", "compare.json")) as f:
        cmp_ = json.load(f)
    for s in cmp_["sources"]:
        out[f"{s['label']}: solids height [m]"] = s["holdup"]["solidsHeight_m"]
        out[f"{s['label']}: bed surface height [m]"] = s["holdup"]["surfaceHeight_m"]
    return out


def run_pipeline(ligfoam, work, name, restitution_scale):
    folder = os.path.join(work, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    case = os.path.join(folder, "bed.toml")
    if pipeline_smoke.CASE.count("restitution = 0.85\n") != 1:
        sys.exit("FAIL: pipeline_smoke.CASE has no one 'restitution = 0.85' line to perturb")
    with open(case, "w") as f:
        f.write(pipeline_smoke.CASE.replace("restitution = 0.85\n", f"restitution = {0.85 * restitution_scale!r}\n"))
    env = dict(os.environ, LIGFOAM_RUN_DIR=folder)
    for args in (["pack-bed", case], ["pipeline", case, "--np", "2", "--end-time", "0.2", "--calibrate-from", "0.05"]):
        r = subprocess.run([ligfoam, *args], env=env, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"FAIL: ligfoam {' '.join(args)}: exit {r.returncode}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    return numbers(os.path.join(folder, "bed-pipeline"))


def make_reference(ligfoam, work, path):
    # the packing is part of the perturbed run: the restitution acts from the pouring on
    runs = [run_pipeline(ligfoam, work, f"run{i}", 1.0 + s) for i, s in enumerate((0.0, 1e-12, 2e-12, 3e-12, 4e-12))]
    write_reference(runs, path)


def write_reference(runs, path):
    reference = {"about": "tests/regression/pipeline_regression.py: the user's bed of pipeline_smoke.py, 0.2 s; "
                          f"tolerance = max(5 x the spread of {len(runs)} runs whose restitution differs by 1e-12 "
                          "steps, 1e-9 x |value|)", "numbers": {}}
    for key, value in runs[0].items():
        values = [r[key] for r in runs]
        spread = max(values) - min(values)
        reference["numbers"][key] = {"value": value, "tolerance": max(SPREAD_FACTOR * spread, FLOOR * abs(value)),
                                     "spreadOfRuns": spread}
        print(f"{key}: {value:.9g}, spread {spread:.2e}")
    with open(path, "w") as f:
        json.dump(reference, f, indent=1)
        f.write("\n")


def check(top, path):
    with open(path) as f:
        reference = json.load(f)["numbers"]
    got = numbers(top)
    failures = []
    for key, ref in reference.items():
        value = got.get(key)
        ok = value is not None and math.isfinite(value) and abs(value - ref["value"]) <= ref["tolerance"]
        print(f"{'ok  ' if ok else 'FAIL'} {key}: {value!r} against {ref['value']:.9g} ± {ref['tolerance']:.2e}")
        if not ok:
            failures.append(key)
    if set(got) - set(reference):
        failures.append(f"numbers without a reference: {sorted(set(got) - set(reference))}")
    if failures:
        sys.exit(f"FAIL: {len(failures)} of {len(reference)} numbers moved: {failures}")
    print(f"OK: {len(reference)} numbers of the pipeline within their tolerances")


if __name__ == "__main__":
    if sys.argv[1:2] == ["check"] and len(sys.argv) == 4:
        check(sys.argv[2], sys.argv[3])
    elif sys.argv[1:2] == ["reference"] and len(sys.argv) == 5:
        make_reference(sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4])
    else:
        sys.exit(__doc__)
