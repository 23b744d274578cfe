#!/usr/bin/python3
"""Parallel efficiency of the coupled run: the full bed (case 1) from the packed bed,
the same CFD steps on 1 and on 2 ranks, printed side by side from one invocation.

    bench/coupled_parallel.py [--restart run/packedBed/packedBed.restart] [--steps 40]
                              [--solver build/foam-side/solvers/ligfoamCoupledFoam] [--work DIR]

Per CFD step (from the solver's closing `timing per CFD step` line; in parallel the split is rank
0's, the total is the wall time of the run): total, gas (cfd), dem, exchange, output [ms];
efficiency = T1 / (2 T2); exchange share = exchange / total. Start-up (reading the restart,
LIGGGHTS set-up) is not in the per-step figures. With 2 cores, anything else running on the
machine distorts the 2-rank figure: the load average is printed with it.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

from coupled_vs_dem import env  # mpirun as root, WM_PROJECT_DIR (bench/ is on sys.path)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIMING = re.compile(r"timing per CFD step \[ms\] over (\d+) steps: total (\S+) cfd (\S+) dem (\S+) "
                    r"exchange (\S+) output (\S+)")


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({r.returncode}); see {os.path.join(cwd, log)}")


def bench(a, ranks):
    case = os.path.join(a.work, f"np{ranks}")
    shutil.rmtree(case, ignore_errors=True)
    subprocess.run([sys.executable, os.path.join(ROOT, "cases/coupled/make_case.py"), "bed", case,
                    "--restart", a.restart, "--end-time", f"{a.steps * 1e-4:.6g}", "--write-interval", "1",
                    "--snapshot-rate", "0", "--np", str(ranks)], check=True, stdout=subprocess.DEVNULL)
    run(["blockMesh"], case, "log.blockMesh")
    if ranks == 1:
        run([a.solver], case, "log.run")
    else:
        run(["decomposePar"], case, "log.decomposePar")
        run(["mpirun", "--allow-run-as-root", "-np", str(ranks), a.solver, "-parallel"], case, "log.run")
    m = TIMING.search(open(os.path.join(case, "log.run")).read())
    if m is None:
        sys.exit(f"no timing line in {case}/log.run")
    return [float(g) for g in m.groups()[1:]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--restart", default=os.path.join(ROOT, "run/packedBed/packedBed.restart"))
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--solver", default=os.path.join(ROOT, "build/foam-side/solvers/ligfoamCoupledFoam"))
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    if not os.path.exists(a.restart):
        sys.exit(f"{a.restart} missing: pack the full bed first (build/bin/ligfoam pack-bed)")
    os.environ.update(env())
    a.work = a.work or tempfile.mkdtemp(prefix="ligfoam-bench-parallel-")
    load = os.getloadavg()[0]
    t1 = bench(a, 1)
    t2 = bench(a, 2)
    names = ["total", "gas", "dem", "exchange", "output"]
    print(f"full bed, {a.steps} CFD steps of 1e-4 s (25 DEM steps each); load average before: {load:.2f}")
    print(f"{'ms per CFD step':<18}" + "".join(f"{n:>10}" for n in names) + f"{'exch. share':>13}")
    for label, t in (("1 rank", t1), ("2 ranks", t2)):
        print(f"{label:<18}" + "".join(f"{v:10.1f}" for v in t) + f"{t[3] / t[0]:13.3f}")
    print(f"{'speed-up':<18}" + "".join(f"{x / y:10.2f}" if y > 0 else f"{'-':>10}" for x, y in zip(t1, t2)))
    print(f"parallel efficiency T1 / (2 T2) = {t1[0] / (2 * t2[0]):.3f} (target >= 0.9)")
    print(f"cases in {a.work}")


if __name__ == "__main__":
    main()
