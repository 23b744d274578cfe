#!/usr/bin/python3
"""Coupled CFD-DEM wall time versus LIGGGHTS alone, same particles and DEM steps, in one run.

    bench/coupled_vs_dem.py [--steps N] [--build DIR] [--restart FILE] [--keep]

(a) ligfoamCoupledFoam on case 1 of the full bed (cases/coupled/make_case.py bed, from the packed
    bed restart) for N CFD steps of 1e-4 s, i.e. 25 N DEM steps of 4e-6 s; the solver's own
    `timing per CFD step [ms]` line gives total, cfd (gas), dem, exchange and output;
(b) LIGGGHTS alone (bench/dem ligfoam-bench-dem, the same DemParameters of case 1 and the same
    restart) for the same 25 N DEM steps, on one rank as the coupled solver: half of them right
    before the coupled run and half right after (each from the restart), so that a change of the
    machine's load during the run shows as a difference of the two halves (printed) instead of
    silently biasing the ratio.

Prints both side by side per CFD step and the ratio coupled / LIGGGHTS alone (issue 4's target:
<= 1.05). Both runs exclude their start-up (reading the restart, LIGGGHTS setup). The default
N = 200 is one snapshot and one field write at 50 Hz (as a production run); about 3 min on this
machine. Scratch cases go to a temporary directory (removed unless --keep).

LIGGGHTS alone advances the packed bed at rest; in the coupled run the bed starts to fluidize, and
a loosening bed has fewer contacts: its DEM step gets cheaper (the script prints the coupled DEM
step cost of the first and last quarter of the run from LIGGGHTS' own loop times). The ratio to
LIGGGHTS alone therefore flatters the coupling; the second ratio printed, total / the coupled
run's own DEM time, is the coupling's overhead on the DEM it actually drives.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CFD_DT = 1e-4


def env():
    e = dict(os.environ)
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    e.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return e


def run(cmd, cwd, log):
    with open(log, "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=env())
    if r.returncode != 0:
        sys.exit(f"coupled_vs_dem: {' '.join(cmd)} exited with {r.returncode}; tail of {log}:\n"
                 + open(log).read()[-3000:])
    return open(log).read()


def dem_time_step():
    """Case 1's DEM time step from cases/table2.csv (the coupled case and the DEM bench both use
    DemParameters' case-1 defaults; checked here so the DEM step counts really match)."""
    for line in open(os.path.join(ROOT, "cases", "table2.csv")):
        if line.startswith("case1,"):
            return float(line.strip().split(",")[4])
    sys.exit("coupled_vs_dem: case1 missing from cases/table2.csv")


def solver_iterations(log):
    """Mean linear-solver iterations per CFD step for U (3 components) and p_rgh."""
    its = {"U": 0, "p_rgh": 0}
    for m in re.finditer(r"Solving for (Ux|Uy|Uz|p_rgh), .*No Iterations (\d+)", log):
        its["p_rgh" if m.group(1) == "p_rgh" else "U"] += int(m.group(2))
    return its


def dem_step_trend(case):
    """Mean ms per DEM step of the first and the last quarter of the coupled run's LIGGGHTS chunks."""
    chunks = [float(m.group(1)) / int(m.group(2)) for m in
              re.finditer(r"Loop time of (\S+) on \d+ procs for (\d+) steps", open(os.path.join(case, "log.liggghts")).read())
              if int(m.group(2)) > 0]
    q = max(len(chunks) // 4, 1)
    return 1e3 * sum(chunks[:q]) / q, 1e3 * sum(chunks[-q:]) / q


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=200, help="CFD steps of 1e-4 s (default 200)")
    ap.add_argument("--build", default=os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(ROOT, "build")))
    ap.add_argument("--restart", default=os.path.join(ROOT, "run", "packedBed", "packedBed.restart"))
    ap.add_argument("--keep", action="store_true", help="keep the scratch directory")
    a = ap.parse_args()

    a.build = os.path.abspath(a.build)
    solver = os.path.join(a.build, "foam-side", "solvers", "ligfoamCoupledFoam")
    dem_bench = os.path.join(a.build, "bench", "dem", "ligfoam-bench-dem")
    for exe in (solver, dem_bench):
        if not os.access(exe, os.X_OK):
            sys.exit(f"coupled_vs_dem: {exe} missing (build the targets ligfoamCoupledFoam and ligfoam-bench-dem)")
    if not os.path.exists(a.restart):
        sys.exit(f"coupled_vs_dem: {a.restart} missing (ligfoam pack-bed makes it)")
    dem_dt = dem_time_step()
    dem_per_cfd = round(CFD_DT / dem_dt)
    dem_steps = a.steps * dem_per_cfd

    work = tempfile.mkdtemp(prefix="ligfoam-coupled-vs-dem-")
    try:
        def dem_alone(steps, tag):
            out = run(["mpirun", "-np", "1", dem_bench, "--restart", os.path.abspath(a.restart),
                       "--work", os.path.join(work, "dem-" + tag), "--steps", str(steps), "--snapshots", "1"],
                      work, os.path.join(work, f"log.dem-{tag}")).strip().splitlines()[-1]
            return dict(zip(out.split()[0::2], out.split()[1::2]))

        # (b, first half) LIGGGHTS alone, same restart, one rank
        first_half = dem_alone(dem_steps // 2, "before")

        # (a) the coupled run: the case exactly as `ligfoam run case1` makes it (binary fields)
        case = os.path.join(work, "case1")
        run([sys.executable, os.path.join(ROOT, "cases", "coupled", "make_case.py"), "bed", case,
             "--restart", os.path.abspath(a.restart), "--binary", "--end-time", repr(a.steps * CFD_DT),
             "--dem", f"timeStep={dem_dt!r}"], work, os.path.join(work, "make_case.log"))
        run(["blockMesh"], case, os.path.join(case, "log.blockMesh"))
        t0 = time.time()
        log = run([solver], case, os.path.join(case, "log.ligfoamCoupledFoam"))
        coupled_wall = time.time() - t0
        m = re.search(r"timing per CFD step \[ms\] over (\d+) steps: total (\S+) cfd (\S+) dem (\S+) "
                      r"exchange (\S+) output (\S+)", log)
        if not m:
            sys.exit(f"coupled_vs_dem: no timing line in {case}/log.ligfoamCoupledFoam")
        steps = int(m.group(1))
        total, cfd, dem, exchange, output = (float(m.group(i)) for i in range(2, 7))
        if steps != a.steps:
            sys.exit(f"coupled_vs_dem: the solver ran {steps} CFD steps, expected {a.steps}")
        its = solver_iterations(log)
        dem_first, dem_last = dem_step_trend(case)

        # (b, second half)
        f = dem_alone(dem_steps - dem_steps // 2, "after")
        step_before, step_after = float(first_half["step_ms"]), float(f["step_ms"])
        dem_step = 0.5 * (step_before + step_after)
        dem_alone = dem_step * dem_per_cfd
        snapshot_alone = 0.5 * (float(first_half["snapshot_ms"]) + float(f["snapshot_ms"]))

        print(f"full bed, case 1: {f['particles']} particles, {a.steps} CFD steps of {CFD_DT:g} s = "
              f"{dem_steps} DEM steps of {dem_dt:g} s (coupled wall {coupled_wall:.0f} s incl. start-up)")
        print(f"{'ms per CFD step':<22}{'coupled':>10}{'LIGGGHTS alone':>16}")
        print(f"{'total':<22}{total:>10.2f}{dem_alone:>16.2f}")
        print(f"{'  dem':<22}{dem:>10.2f}{dem_alone:>16.2f}")
        print(f"{'  cfd (gas)':<22}{cfd:>10.2f}{'-':>16}")
        print(f"{'  exchange':<22}{exchange:>10.2f}{'-':>16}")
        print(f"{'  output':<22}{output:>10.2f}{'-':>16}")
        print(f"gas linear solver iterations per CFD step: U {its['U'] / steps:.1f} (3 components), "
              f"p_rgh {its['p_rgh'] / steps:.1f}; one HDF5 snapshot alone {snapshot_alone:.1f} ms")
        print(f"DEM step: LIGGGHTS alone (packed bed at rest) {dem_step:.2f} ms ({step_before:.2f} before the coupled "
              f"run, {step_after:.2f} after: {100 * abs(step_after - step_before) / dem_step:.0f} % apart = the load "
              f"changed by about that); coupled (bed fluidizing) {dem_first:.2f} ms in the first quarter of the run, "
              f"{dem_last:.2f} ms in the last")
        print(f"ratio coupled / LIGGGHTS alone: {total / dem_alone:.3f}  (dem part {dem / dem_alone:.3f}, "
              f"coupling overhead (cfd + exchange + output) {(cfd + exchange + output) / dem_alone:.3f}; target <= 1.05)")
        print(f"ratio coupled / its own DEM time: {total / dem:.3f}  (overhead {cfd + exchange + output:.2f} ms per "
              f"CFD step on {dem:.2f} ms of DEM)")
    finally:
        if a.keep:
            print(f"scratch kept in {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
