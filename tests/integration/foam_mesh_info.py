#!/usr/bin/env python3
"""Smoke test of the OpenFOAM side: blockMesh the bed (45 x 60 x 3 cells of 3.333 mm), run
ligfoamMeshInfo (our application, built by the CMake build) serial or decomposed on 2 ranks, and
check the numbers it prints against the geometry: 8100 cells, volume W*H*Z = 3e-4 m^3 (1e-12
relative: a sum of 8100 equal cube volumes, round-off only), bounds (0 0 0) (0.15 0.2 0.01).

usage: foam_mesh_info.py <ligfoamMeshInfo> <case template> <work dir> [--np 2]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as out:
        rc = subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
    if rc != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {rc}; see {os.path.join(cwd, log)}")
    with open(os.path.join(cwd, log)) as f:
        return f.read()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("app")
    ap.add_argument("template")
    ap.add_argument("workdir")
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args()

    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    shutil.rmtree(a.workdir, ignore_errors=True)
    shutil.copytree(a.template, a.workdir)
    run(["blockMesh"], a.workdir, "log.blockMesh")
    cmd = [a.app]
    if a.np > 1:
        run(["decomposePar", "-force"], a.workdir, "log.decomposePar")
        cmd = ["mpirun", "--allow-run-as-root", "-np", str(a.np), a.app, "-parallel"]
    out = run(cmd, a.workdir, "log.ligfoamMeshInfo")

    def value(key):
        m = re.search(rf"^{key} (.*)$", out, re.M)
        if not m:
            sys.exit(f"FAIL: no '{key}' line in the output:\n{out}")
        return m.group(1)

    errors = []
    n = int(value("nCells"))
    if n != 45 * 60 * 3:
        errors.append(f"nCells {n}, expected 8100")
    vol = float(value("totalVolume"))
    if abs(vol - 0.15 * 0.2 * 0.01) > 1e-12 * 3e-4:
        errors.append(f"totalVolume {vol!r}, expected 3e-4 to 1e-12 relative")
    nums = [float(x) for x in re.findall(r"[-+0-9.eE]+", value("bounds"))]
    if len(nums) != 6 or any(abs(x - y) > 1e-15 for x, y in zip(nums, [0, 0, 0, 0.15, 0.2, 0.01])):
        errors.append(f"bounds {nums}, expected (0 0 0) (0.15 0.2 0.01)")
    if errors:
        sys.exit("FAIL: " + "; ".join(errors))
    print(f"OK on {a.np} rank(s): nCells {n}, totalVolume {vol!r} m^3, bounds {nums}")


if __name__ == "__main__":
    main()
