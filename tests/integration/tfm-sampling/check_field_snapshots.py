#!/usr/bin/env python3
"""Integration test of the ligfoamFieldSnapshots function object: a tiny TFM case (9 x 12 x 3
cells, 30 fixed steps of 1e-4 s, frames every 1e-3 s) run serial or on 2 ranks; the HDF5 frames
(alpha_s, the solids velocity and the kinetic theory's Theta) must equal the fields OpenFOAM wrote
at the same times (ASCII, 8 significant digits), cell by cell.

usage: check_field_snapshots.py SOURCE_DIR LIB_DIR WORK_DIR --np N"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

NX, NY, NZ = 9, 12, 3


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as out:
        rc = subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
    if rc != 0:
        with open(os.path.join(cwd, log)) as f:
            sys.exit(f"FAIL: {' '.join(cmd)} exited {rc}:\n" + f.read()[-3000:])


def internal_field(path, n, width):
    """internalField of an ASCII OpenFOAM field file: n x width array."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    if m:
        v = np.array([float(x) for x in m.group(1).strip("() ").split()])
        return np.tile(v, (n, 1))
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if not m or int(m.group(1)) != n:
        sys.exit(f"FAIL: cannot read an internalField of {n} values in {path}")
    values = np.array([float(x) for x in m.group(2).replace("(", " ").replace(")", " ").split()])
    return values.reshape(n, width)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("source")
    ap.add_argument("libdir")
    ap.add_argument("work")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--solver", required=True, help="the TFM solver (ligfoamTwoPhaseEulerFoam)")
    a = ap.parse_args()
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    os.environ["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    os.environ["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    case = os.path.abspath(a.work)
    shutil.rmtree(case, ignore_errors=True)
    tfm = os.path.join(a.source, "cases", "tfm")
    subprocess.check_call([sys.executable, os.path.join(tfm, "make_case.py"), "--variant", "newBC", "--out", case,
                           "--lib-dir", a.libdir, "--cells", f"{NX}x{NY}x{NZ}", "--end-time", "0.003",
                           "--delta-t", "1e-4", "--fixed-step", "--write-interval", "0.001", "--np", str(a.np),
                           "--prepare"])
    subprocess.check_call([sys.executable, os.path.join(tfm, "add_field_snapshots.py"), "--case", case,
                           "--lib-dir", a.libdir, "--interval", "0.001", "--cells", f"{NX}x{NY}x{NZ}"])
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    with open(control, "w") as f:
        f.write(re.sub(r"^writeFormat\s+\w+;", "writeFormat     ascii;", text, flags=re.M))
    if a.np > 1:
        run(["mpirun", "--oversubscribe", "-np", str(a.np), a.solver, "-parallel"], case, "log.run")
        run(["reconstructPar", "-noFunctionObjects"], case, "log.reconstructPar")
    else:
        run([a.solver], case, "log.run")

    n = NX * NY * NZ
    failures = []
    with h5py.File(os.path.join(case, "fieldSnapshots.h5"), "r") as h:
        attrs = dict(h.attrs)
        schema = attrs["schema"].decode() if isinstance(attrs["schema"], bytes) else attrs["schema"]
        if schema != "ligfoam-fields" or int(attrs["schema_version"][0]) != 1:
            failures.append(f"schema attributes {schema} {attrs['schema_version']}")
        if not np.allclose(attrs["bed_size"], [0.15, 0.2, 0.01], rtol=1e-12):
            failures.append(f"bed_size {attrs['bed_size']}")
        if list(attrs["grid_cells"]) != [NX, NY, NZ]:
            failures.append(f"grid_cells {attrs['grid_cells']}")
        case_json = json.loads(attrs["case"])
        if case_json.get("variant") != "newBC" or case_json["velocityPatchTypes"].get("frontWall") != \
                "calibratedParticleSlip":
            failures.append(f"case JSON {case_json}")
        units = json.loads(attrs["units"])
        if units.get("fields/velocity") != "m/s" or units.get("fields/Theta") != "m^2/s^2" \
                or case_json.get("granularTemperatureField") != "Theta.particles":
            failures.append(f"units {units}")
        times = h["frames/time"][:]
        steps = h["frames/step"][:]
        # 1e-12: adjustableRunTime lands on the frame times to round-off of 10 steps of 1e-4 s
        if len(times) != 3 or not np.allclose(times, [0.001, 0.002, 0.003], rtol=0, atol=1e-12):
            failures.append(f"frame times {times}")
        if list(steps) != [10, 20, 30]:
            failures.append(f"frame steps {steps}")
        for k, t in enumerate(["0.001", "0.002", "0.003"]):
            if k >= len(times):
                break
            alpha = internal_field(os.path.join(case, t, "alpha.particles"), n, 1)[:, 0]
            u = internal_field(os.path.join(case, t, "U.particles"), n, 3)
            theta = internal_field(os.path.join(case, t, "Theta.particles"), n, 1)[:, 0]
            # blockMesh numbers cells x fastest, then y, then z: the file's (z, y, x) order
            ha = h["fields/alpha_s"][k].reshape(n)
            hu = h["fields/velocity"][k].reshape(n, 3)
            ht = h["fields/Theta"][k].reshape(n) if "fields/Theta" in h else np.full(n, np.nan)
            # 1e-7 relative: ASCII fields carry 8 significant digits (writePrecision 8)
            for name, got, ref in (("alpha_s", ha, alpha), ("velocity", hu, u), ("Theta", ht, theta)):
                err = np.abs(got - ref) - 1e-7 * np.abs(ref) - 1e-14
                if not (err <= 0).all():   # NaN: not in the file
                    failures.append(f"t = {t}: {name} differs from OpenFOAM's in {(err > 0).sum()} values, "
                                    f"largest {np.abs(got - ref).max():.3e}")
            if np.abs(hu).max() == 0.0 or alpha.min() == alpha.max() or theta.min() == theta.max():
                failures.append(f"t = {t}: trivial fields (the comparison would prove nothing)")
    if failures:
        sys.exit("FAIL np " + str(a.np) + ":\n  " + "\n  ".join(failures))
    print(f"OK np {a.np}: 3 frames at 0.001, 0.002, 0.003 s equal OpenFOAM's fields ({n} cells)")


if __name__ == "__main__":
    main()
