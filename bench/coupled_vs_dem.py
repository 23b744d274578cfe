#!/usr/bin/python3
"""Coupled CFD-DEM wall time versus LIGGGHTS alone for the same particles and DEM steps, in one run.

    bench/coupled_vs_dem.py [--steps N] [--segments K] [--build DIR] [--restart FILE] [--keep]

(a) ligfoamCoupledFoam on case 1 of the full bed (cases/coupled/make_case.py bed, from the packed
    bed restart) for N CFD steps of 1e-4 s, i.e. 25 N DEM steps of 4e-6 s, in K segments, after
    an untimed one of the same length that turns the gas on: each is `-resume`d from the checkpoint
    the previous one ended with (a resumed run is bitwise the uninterrupted one: tests
    solver.resume.*). The solver's `timing per CFD step` lines give total, cfd (gas), dem,
    exchange, output (snapshots), writes (fields) and checkpoints, summed over the segments.
(b) LIGGGHTS alone (bench/dem ligfoam-bench-dem: the same DemParameters of case 1, one rank as the
    coupled solver) from the same particle states: from each segment's starting checkpoint, one
    segment's DEM steps, with the fluid forces that checkpoint holds (the coupled run's last
    ones) frozen in place (couple/cfd/force/implicit). So LIGGGHTS alone steps the same particles
    moving about as they did in the coupled run; only the gas and the exchange are missing. (From
    the same state without the fluid forces the bed falls slack and its DEM step is 23-32 %
    cheaper: the DEM cost depends on how the bed moves. An earlier version of this script stepped
    the packed bed at rest and so credited that to the coupling. The frozen forces are not an
    exact replay either: in segments where its runs before and after agreed within 4 %, LIGGGHTS
    alone was between 18 % faster and 32 % slower than the coupled run's own DEM. The ratio to the coupled run's own DEM time, both timed in one process
    and interleaved every CFD step, is the figure that resolves a few per cent on a noisy
    machine; docs/coupled-solver.md, Cost.)
    Each segment's LIGGGHTS alone runs right before and right after it: the two differ by about
    the change of the machine's load (printed; on this VM up to 46 % within minutes).

Prints per CFD step: the coupled split, LIGGGHTS alone, and the ratio coupled / LIGGGHTS alone
(the target: <= 1.05), over the run and per segment (median and range: the spread is the
machine's noise). Writes: the run has one field write and one checkpoint per segment (K per N
steps); the production template (make_case.py's bed preset) writes fields every 0.02 s (200
steps) and takes a checkpoint every 0.1 s (1000 steps), so the ratio is printed with the measured
cost of one write and of one checkpoint spread over those instead. Start-up (reading restarts, LIGGGHTS
set-up) is outside every timing. Default N = 200, K = 8: about 8 min on this machine. Scratch
goes to a temporary directory (removed unless --keep).
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CFD_DT = 1e-4
sys.path.insert(0, os.path.join(ROOT, "cases", "coupled"))
from make_case import PRESETS  # noqa: E402  (the bed template's write and checkpoint intervals)
PRODUCTION_STEPS_PER_WRITE = round(PRESETS["bed"]["writeInterval"] / CFD_DT)
PRODUCTION_STEPS_PER_CHECKPOINT = round(PRESETS["bed"]["checkpointInterval"] / CFD_DT)
TIMING = re.compile(r"timing per CFD step \[ms\] over (\d+) steps: total (\S+) cfd (\S+) dem (\S+) "
                    r"exchange (\S+) output (\S+) writes (\S+) checkpoints (\S+)")
PARTS = ("total", "cfd", "dem", "exchange", "output", "writes", "checkpoints")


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
    """Case 1's DEM time step from cases/case1.toml (the coupled case and the DEM bench both use
    DemParameters' case-1 defaults; checked here so the DEM step counts really match)."""
    import tomllib
    with open(os.path.join(ROOT, "cases", "case1.toml"), "rb") as f:
        return float(tomllib.load(f)["dem"]["time_step"])


def solver_iterations(log):
    """Linear-solver iterations summed over the log for U (3 components) and p_rgh."""
    its = {"U": 0, "p_rgh": 0}
    for m in re.finditer(r"Solving for (Ux|Uy|Uz|p_rgh), .*No Iterations (\d+)", log):
        its["p_rgh" if m.group(1) == "p_rgh" else "U"] += int(m.group(2))
    return its


def set_end_time(case, end_time):
    path = os.path.join(case, "system", "controlDict")
    text, n = re.subn(r"(?m)^endTime\s+\S+;", f"endTime         {end_time!r};", open(path).read())
    if n != 1:
        sys.exit(f"coupled_vs_dem: no endTime entry in {path}")
    open(path, "w").write(text)


def checkpoint_copy(case, time, destination):
    """Copies the coupled run's DEM restart of the checkpoint at `time` (it keeps only two)."""
    latest = json.load(open(os.path.join(case, "checkpoint", "latest.json")))
    if abs(latest["time"] - time) > 1e-9:
        sys.exit(f"coupled_vs_dem: the last checkpoint is at t = {latest['time']}, expected {time}")
    shutil.copyfile(os.path.join(case, "checkpoint", latest["demRestart"]), destination)
    return destination


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=200, help="CFD steps of 1e-4 s (default 200)")
    ap.add_argument("--segments", type=int, default=8,
                    help="coupled segments = particle states LIGGGHTS alone starts from (default 8)")
    ap.add_argument("--build", default=os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(ROOT, "build")))
    ap.add_argument("--restart", default=os.path.join(ROOT, "run", "packedBed", "packedBed.restart"))
    ap.add_argument("--keep", action="store_true", help="keep the scratch directory")
    a = ap.parse_args()
    if a.segments < 1 or a.steps % a.segments:
        sys.exit(f"coupled_vs_dem: --steps {a.steps} is not a whole number of --segments {a.segments}")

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
    segment_steps = a.steps // a.segments
    segment_time = segment_steps * CFD_DT

    work = tempfile.mkdtemp(prefix="ligfoam-coupled-vs-dem-")
    try:
        def dem_alone(restart, tag):
            """ms per DEM step of LIGGGHTS alone from `restart` over one segment's DEM steps, with
            the restart's fluid forces frozen."""
            cmd = ["mpirun", "-np", "1", dem_bench, "--restart", restart, "--work", os.path.join(work, "dem-" + tag),
                   "--steps", str(segment_steps * dem_per_cfd), "--snapshots", "1", "--fluid-forces",
                   "--restart-forces"]
            out = run(cmd, work, os.path.join(work, f"log.dem-{tag}")).strip().splitlines()[-1]
            return float(dict(zip(out.split()[0::2], out.split()[1::2]))["step_ms"])

        # (a) the coupled run: the case exactly as `ligfoam run case1` makes it (binary fields)
        case = os.path.join(work, "case1")
        run([sys.executable, os.path.join(ROOT, "cases", "coupled", "make_case.py"), "bed", case,
             "--restart", os.path.abspath(a.restart), "--binary", "--end-time", repr(segment_time),
             "--write-interval", repr(segment_time), "--checkpoint-interval", repr(segment_time),
             "--dem", f"timeStep={dem_dt!r}"],
            work, os.path.join(work, "make_case.log"))
        run(["blockMesh"], case, os.path.join(case, "log.blockMesh"))
        # an untimed first segment: the gas on, the particles moving, with fluid forces
        run([solver], case, os.path.join(case, "log.ligfoamCoupledFoam.start"))
        state = checkpoint_copy(case, segment_time, os.path.join(work, "state-0.restart"))
        segments = []   # per segment: the coupled split, LIGGGHTS alone before and after [ms per CFD step]
        its = {"U": 0, "p_rgh": 0}
        for k in range(a.segments):
            # (b) right before and right after the coupled segment, from its starting state: a change
            # of the machine's load shows as a difference of the two
            before = dem_per_cfd * dem_alone(state, f"segment{k}-before")
            end = (k + 2) * segment_time
            set_end_time(case, end)
            log = run([solver, "-resume"], case, os.path.join(case, f"log.ligfoamCoupledFoam.{k}"))
            after = dem_per_cfd * dem_alone(state, f"segment{k}-after")
            m = TIMING.search(log)
            if not m:
                sys.exit(f"coupled_vs_dem: no timing line in {case}/log.ligfoamCoupledFoam.{k}")
            if int(m.group(1)) != segment_steps:
                sys.exit(f"coupled_vs_dem: segment {k} ran {m.group(1)} CFD steps, expected {segment_steps}")
            coupled = dict(zip(PARTS, (float(v) for v in m.groups()[1:])))
            for key, n in solver_iterations(log).items():
                its[key] += n
            segments.append((coupled, before, after))
            state = checkpoint_copy(case, end, os.path.join(work, f"state-{k + 1}.restart"))

        def mean(values):
            values = list(values)
            return sum(values) / len(values)

        coupled = {name: mean(c[name] for c, _, _ in segments) for name in PARTS}
        alone = mean(0.5 * (b + f) for _, b, f in segments)
        per_write = coupled["writes"] * segment_steps             # ms per field write (one per segment)
        per_checkpoint = coupled["checkpoints"] * segment_steps   # ms per checkpoint (one per segment)

        def production(c):
            """Total with the template's field writes and checkpoints instead of one of each per
            segment."""
            return (c["total"] - c["writes"] - c["checkpoints"] + per_write / PRODUCTION_STEPS_PER_WRITE
                    + per_checkpoint / PRODUCTION_STEPS_PER_CHECKPOINT)

        overhead = coupled["cfd"] + coupled["exchange"] + coupled["output"]
        ratios = [production(c) / (0.5 * (b + f)) for c, b, f in segments]

        print(f"full bed, case 1: {a.steps} CFD steps of {CFD_DT:g} s = {a.steps * dem_per_cfd} DEM steps of "
              f"{dem_dt:g} s in {a.segments} segments; LIGGGHTS alone from each segment's particle state with "
              f"its fluid forces frozen, right before and right after the segment")
        print(f"{'ms per CFD step':<34}{'coupled':>10}{'LIGGGHTS alone':>16}")
        print(f"{'total':<34}{coupled['total']:>10.2f}{alone:>16.2f}")
        print(f"{'  dem':<34}{coupled['dem']:>10.2f}{alone:>16.2f}")
        for name, label in (("cfd", "cfd (gas)"), ("exchange", "exchange"), ("output", "output (snapshots)")):
            print(f"{'  ' + label:<34}{coupled[name]:>10.2f}{'-':>16}")
        print(f"{'  writes (' + str(a.segments) + ' field writes)':<34}{coupled['writes']:>10.2f}{'-':>16}")
        print(f"{'  checkpoints (' + str(a.segments) + ')':<34}{coupled['checkpoints']:>10.2f}{'-':>16}")
        production_label = (f"total, template's writes/{PRODUCTION_STEPS_PER_WRITE}, "
                            f"checkpoints/{PRODUCTION_STEPS_PER_CHECKPOINT}")
        print(f"{production_label:<34}{production(coupled):>10.2f}{alone:>16.2f}")
        for k, (c, b, f) in enumerate(segments):
            print(f"segment {k}: coupled {production(c):.1f} (dem {c['dem']:.1f}), LIGGGHTS alone {b:.1f} before / "
                  f"{f:.1f} after ({100 * abs(f - b) / b:.0f} % apart), ratio {ratios[k]:.3f}")
        print(f"gas linear solver iterations per CFD step: U {its['U'] / a.steps:.1f} (3 components), "
              f"p_rgh {its['p_rgh'] / a.steps:.1f}; one field write {per_write:.0f} ms, one checkpoint "
              f"{per_checkpoint:.0f} ms")
        print(f"ratio coupled / LIGGGHTS alone: {production(coupled) / alone:.3f} with the template's writes and "
              f"checkpoints ({coupled['total'] / alone:.3f} as run); per segment median {statistics.median(ratios):.3f}, "
              f"range {min(ratios):.3f} .. {max(ratios):.3f}; target <= 1.05")
        print(f"  of which gas + exchange + snapshots {overhead / alone:+.3f}, "
              f"the coupled run's dem vs LIGGGHTS alone {(coupled['dem'] - alone) / alone:+.3f}")
        print(f"ratio coupled / its own DEM time: {production(coupled) / coupled['dem']:.3f}  "
              f"(overhead {overhead:.2f} ms per CFD step on {coupled['dem']:.2f} ms of DEM)")
    finally:
        if a.keep:
            print(f"scratch kept in {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
