#!/usr/bin/python3
"""The TFM reruns' speed: Debian's stock twoPhaseEulerFoam against ligfoam's build of the same
v1912 solver (foam-side/tfm/solver) with its speed settings, from the same restart, side by side
in one run.

Each variant copies the restart's constant/, system/ and start-time directory, runs --window
simulated seconds (the case's own adaptive step, field snapshots on), and is timed: wall seconds,
and CPU seconds (the process's user + system time). The variants take turns, --repeat rounds,
and the medians are printed per simulated second with each one's speed-up over stock (stock's
time / its time). Then each variant runs 20 fixed steps of 2e-4 s from the restart, and its fields
are compared with stock's: the build variants must be the same answers (within 1e-6 of each
field's largest value, as tests/integration/tfm/solver_identity.py requires; a bubbling bed
grows any difference, so the timed window is too long to tell), and the controls variant is
told apart (it is judged by a long run's statistics, docs/reproduce.md).

Variants:
  stock        /usr/bin/twoPhaseEulerFoam, the case as it is
  build        ligfoamTwoPhaseEulerFoam, the same case (the build alone)
  isothermal   ligfoamTwoPhaseEulerFoam with PIMPLE solveEnergy no (exact for the bed's
               rhoConst/const phases)
  outer2       isothermal and nOuterCorrectors 2 (a control: not the same answers)

usage: tfm_speed.py [--case DIR --start-time T] [--window 0.1] [--repeat 3]
                    [--variants stock,build,isothermal,outer2] [--work /tmp/ligfoam-tfm-speed]
Without --case it first makes case 1's full-bed JJ rerun and runs it to t = 2 s (bubbling), about
15 min of a core (WORK/warm-up, reused when there). Run it on an otherwise idle machine.
"""
import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
from foam_fields import max_relative_difference  # noqa: E402
BUILD = os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(ROOT, "build"))
OURS = os.environ.get("LIGFOAM_TFM_SOLVER", os.path.join(BUILD, "foam-side", "tfm", "ligfoamTwoPhaseEulerFoam"))
STOCK = "twoPhaseEulerFoam"

# name: (solver, {fvSolution PIMPLE entry: value}, same answers as stock?)
VARIANTS = {
    "stock": (STOCK, {}, True),
    "build": (OURS, {"solveEnergy": "yes"}, True),
    "isothermal": (OURS, {"solveEnergy": "no"}, True),
    "outer2": (OURS, {"solveEnergy": "no", "nOuterCorrectors": "2"}, False),
}
COMPARED = ("alpha.particles", "U.particles", "U.air", "p_rgh", "Theta.particles")
# A build's round-off after 20 steps, as far as the linear solvers' tolerances allow (the test's band)
ROUND_OFF = 1e-6
IDENTITY_STEPS, IDENTITY_DT = 20, 2e-4


def set_entry(path, key, value):
    with open(path) as f:
        text = f.read()
    text, n = re.subn(rf"^(\s*{re.escape(key)}\s+)[^;]*;", lambda m: m.group(1) + value + ";", text,
                      count=1, flags=re.M)
    if n == 0:   # a PIMPLE entry the case leaves to its default
        text, n = re.subn(r"^(PIMPLE\s*\n\{\n)", lambda m: m.group(1) + f"    {key} {value};\n", text, flags=re.M)
    if n != 1:
        sys.exit(f"tfm_speed.py: cannot set {key} in {path}")
    with open(path, "w") as f:
        f.write(text)


def time_dir_name(case, t):
    for d in os.listdir(case):
        try:
            if abs(float(d) - t) < 1e-9:
                return d
        except ValueError:
            pass
    sys.exit(f"tfm_speed.py: {case} has no time directory {t}")


def prepare(a, name, start_dir, window, fixed_step=None):
    solver, pimple, _ = VARIANTS[name]
    run = os.path.join(a.work, name + ("-identity" if fixed_step else ""))
    shutil.rmtree(run, ignore_errors=True)
    os.makedirs(run)
    for d in ("constant", "system", start_dir):
        shutil.copytree(os.path.join(a.case, d), os.path.join(run, d))
    end = float(start_dir) + window
    cd = os.path.join(run, "system", "controlDict")
    for key, value in (("startFrom", "startTime"), ("startTime", start_dir), ("endTime", repr(end)),
                       ("writeControl", "adjustableRunTime"), ("writeInterval", repr(window)),
                       ("purgeWrite", "0"), ("writeFormat", "ascii"), ("writePrecision", "17")):
        set_entry(cd, key, value)
    if fixed_step:
        set_entry(cd, "adjustTimeStep", "no")
        set_entry(cd, "deltaT", repr(fixed_step))
    snapshots = os.path.join(run, "system", "fieldSnapshots")
    if os.path.exists(snapshots):
        set_entry(snapshots, "overwrite", "true")
        set_entry(snapshots, "resume", "false")
    for key, value in pimple.items():
        set_entry(os.path.join(run, "system", "fvSolution"), key, value)
    return run, solver, end


def run_once(a, name, start_dir, window, fixed_step=None):
    run, solver, end = prepare(a, name, start_dir, window, fixed_step)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    with open(os.path.join(run, "log.run"), "w") as log:
        rc = subprocess.call([solver], cwd=run, stdout=log, stderr=subprocess.STDOUT)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if rc != 0:
        sys.exit(f"tfm_speed.py: {name} failed (exit {rc}); see {run}/log.run")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    steps = open(os.path.join(run, "log.run")).read().count("\nTime = ")
    return wall, cpu, steps, os.path.join(run, time_dir_name(run, end))


def warm_up(a):
    case = os.path.join(a.work, "warm-up")
    if not os.path.isdir(os.path.join(case, "2")):
        print("tfm_speed.py: making case 1's full-bed JJ rerun and running it to t = 2 s (about 15 min)", flush=True)
        shutil.rmtree(case, ignore_errors=True)
        subprocess.check_call([os.path.join(BUILD, "bin", "ligfoam"), "tfm", "case1", "--wall-bc", "jj",
                               "--end-time", "2", "--out", case])
    return case, 2.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", help="a TFM run with a written time directory --start-time (default: warm up case 1)")
    ap.add_argument("--start-time", type=float, default=2.0)
    ap.add_argument("--window", type=float, default=0.1, help="simulated seconds per run")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--variants", default="stock,build,isothermal,outer2")
    ap.add_argument("--work", default="/tmp/ligfoam-tfm-speed")
    a = ap.parse_args()
    names = a.variants.split(",")
    unknown = [n for n in names if n not in VARIANTS]
    if unknown or "stock" not in names:
        sys.exit(f"tfm_speed.py: --variants {a.variants!r}: needs stock, and only {', '.join(VARIANTS)}")
    if not os.access(OURS, os.X_OK):
        sys.exit(f"tfm_speed.py: no {OURS}: build the project first (scripts/setup.sh)")
    os.makedirs(a.work, exist_ok=True)
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    if a.case is None:
        a.case, a.start_time = warm_up(a)
    start_dir = time_dir_name(a.case, a.start_time)

    times = {n: [] for n in names}
    finals = {}
    for r in range(a.repeat):
        for n in names:
            wall, cpu, steps, _ = run_once(a, n, start_dir, a.window)
            times[n].append((wall, cpu))
            print(f"round {r + 1}: {n:11s} {wall:7.1f} s wall {cpu:7.1f} s CPU, {steps} steps", flush=True)
    for n in names:
        finals[n] = run_once(a, n, start_dir, IDENTITY_STEPS * IDENTITY_DT, IDENTITY_DT)[3]
    print(f"\nfrom {a.case} t = {start_dir}, {a.window} s simulated, median of {a.repeat}:")
    print(f"{'variant':11s} {'wall s/s':>9s} {'CPU s/s':>9s} {'speed-up wall':>14s} {'CPU':>6s}  fields vs stock after {IDENTITY_STEPS} steps")
    wall0 = statistics.median(w for w, _ in times["stock"])
    cpu0 = statistics.median(c for _, c in times["stock"])
    for n in names:
        wall = statistics.median(w for w, _ in times[n])
        cpu = statistics.median(c for _, c in times[n])
        diff = max(max_relative_difference(finals["stock"], finals[n], f) for f in COMPARED)
        same = VARIANTS[n][2]
        verdict = ("-" if n == "stock" else
                   f"max rel. diff {diff:.1e} ({'round-off' if diff < ROUND_OFF else 'NOT round-off'})" if same else
                   f"max rel. diff {diff:.1e} (a control: judge by a long run's statistics)")
        print(f"{n:11s} {wall / a.window:9.0f} {cpu / a.window:9.0f} {wall0 / wall:14.2f} {cpu0 / cpu:6.2f}  {verdict}")
    if "build" in finals and "isothermal" in finals:
        # the same binary with and without the energy equations: nothing of the flow may differ
        diff = max(max_relative_difference(finals["build"], finals["isothermal"], f) for f in COMPARED)
        print(f"isothermal against build (the same binary): max rel. diff {diff:.1e}"
              f" ({'identical' if diff == 0 else 'NOT identical'})")


if __name__ == "__main__":
    main()
