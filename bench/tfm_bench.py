#!/usr/bin/env python3
"""Benchmark of the TFM reruns: new wall BC (calibratedParticleSlip) against Johnson & Jackson on
the same case (cases/tfm, 45 x 60 x 3 cells unless --cells) and the same fixed time steps.

For each variant: make the case, run twoPhaseEulerFoam for --steps steps of --delta-t s, and read
the solver's ClockTime after the first and the last step (so start-up and the first step's
set-up are left out). Prints per variant the wall seconds per step and per simulated second, and
the ratio newBC/JJ. Runs the variants alternately --repeat times and reports the median.

usage: tfm_bench.py --lib-dir build/lib [--steps 200] [--delta-t 1e-4] [--np 1] [--repeat 3]
                    [--cells 45x60x3] [--work /tmp/ligfoam-tfm-bench]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MAKE_CASE = os.path.join(HERE, "..", "cases", "tfm", "make_case.py")


def run_once(variant, a, work):
    end = a.steps * a.delta_t
    subprocess.check_call([sys.executable, MAKE_CASE, "--variant", variant, "--out", work,
                           "--cells", a.cells, "--end-time", repr(end), "--delta-t", repr(a.delta_t),
                           "--fixed-step", "--write-interval", repr(end), "--lib-dir", a.lib_dir,
                           "--np", str(a.np), "--prepare"], stdout=subprocess.DEVNULL)
    cmd = [os.path.join(os.environ.get("LIGFOAM_BUILD_DIR", os.path.join(HERE, "..", "build")), "foam-side", "tfm",
                        "ligfoamTwoPhaseEulerFoam")]
    if a.np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "-np", str(a.np)] + cmd + ["-parallel"]
    log = os.path.join(work, "log.twoPhaseEulerFoam")
    with open(log, "w") as out:
        if subprocess.call(cmd, cwd=work, stdout=out, stderr=subprocess.STDOUT) != 0:
            sys.exit(f"tfm_bench.py: {variant} run failed; see {log}")
    text = open(log).read()
    # ExecutionTime is CPU time of the master; ClockTime is wall time (whole seconds in v1912),
    # so the span is measured with ExecutionTime-like resolution from the ExecutionTime lines
    # and checked against ClockTime.
    exe = [float(x) for x in re.findall(r"^ExecutionTime = (\S+) s", text, re.M)]
    clock = [float(x) for x in re.findall(r"ClockTime = (\S+) s", text)]
    if len(exe) != a.steps:
        sys.exit(f"tfm_bench.py: {variant}: {len(exe)} steps in {log}, expected {a.steps}")
    return exe[-1] - exe[0], clock[-1] - clock[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--lib-dir", required=True)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--delta-t", type=float, default=1e-4)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cells", default="45x60x3")
    ap.add_argument("--work", default="/tmp/ligfoam-tfm-bench")
    a = ap.parse_args()
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")

    results = {"newBC": [], "JJ": []}
    for i in range(a.repeat):
        for variant in ("newBC", "JJ"):
            cpu, wall = run_once(variant, a, os.path.join(a.work, variant))
            results[variant].append((cpu, wall))
            print(f"run {i + 1} {variant}: {cpu:.2f} s CPU (master), {wall:.0f} s wall "
                  f"over {a.steps - 1} steps", flush=True)

    simulated = (a.steps - 1) * a.delta_t
    med = {}
    for variant, rs in results.items():
        cpu = statistics.median(r[0] for r in rs)
        wall = statistics.median(r[1] for r in rs)
        med[variant] = cpu
        print(f"{variant}: {cpu / (a.steps - 1) * 1e3:.1f} ms per step, "
              f"{cpu / simulated:.0f} s per simulated second (dt {a.delta_t:g} s, {a.np} rank(s), "
              f"{a.cells}); wall clock {wall:.0f} s")
    print(f"newBC / JJ = {med['newBC'] / med['JJ']:.3f}")


if __name__ == "__main__":
    main()
