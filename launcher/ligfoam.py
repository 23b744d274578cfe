#!/usr/bin/python3
"""ligfoam: one command per use of the ligfoam pipeline.

  ligfoam cases                          the Table 2 cases and their derived parameters
  ligfoam check <case>                   validate a case without running; print every problem
  ligfoam pack-bed [--np N] ...          fill and settle the packed bed all cases start from
  ligfoam tfm <case> --wall-bc <result.foam|jj> [--np N] [--end-time T]
                                         a twoPhaseEulerFoam rerun with the calibrated or the
                                         Johnson & Jackson front/rear-wall BC

Coming with their issues: run (coupled CFD-DEM), calibrate, compare, pipeline, demo.
Every subcommand has --help.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.environ.get("LIGFOAM_ROOT", "@LIGFOAM_SOURCE_DIR@")
BUILD = os.environ.get("LIGFOAM_BUILD_DIR", "@LIGFOAM_BINARY_DIR@")
U_MF = 0.62  # m/s, Table 1
CASE_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def fail(msg):
    sys.exit(f"ligfoam: {msg}")


def mpi_env():
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return env


def table():
    path = os.path.join(ROOT, "cases", "table2.csv")
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    cases = {}
    for line, r in enumerate(rows, start=2):
        name = r["case"]
        if not CASE_NAME.match(name):
            fail(f"{path}: case name {name!r} (row {line}): use letters, digits, '_', '.', '-' only")
        angle = float(r["frictionAngleDeg"])
        cases[name] = {
            "superficialVelocity": float(r["U_over_Umf"]) * U_MF,
            "U_over_Umf": float(r["U_over_Umf"]),
            "restitution": float(r["restitution"]),
            "frictionAngleDeg": angle,
            "frictionCoefficient": math.tan(math.radians(angle)),
            "timeStep": float(r["demTimeStep"]),
        }
    return cases


def case_or_fail(name):
    if not CASE_NAME.match(name):
        fail(f"case name {name!r}: use letters, digits, '_', '.', '-' only (no spaces or quotes)")
    cases = table()
    if name not in cases:
        fail(f"unknown case {name!r}; cases/table2.csv has: {', '.join(cases)}")
    return cases[name]


def cmd_cases(args):
    print(f"{'case':8} {'U/Umf':>6} {'U [m/s]':>8} {'e':>5} {'angle':>6} {'mu':>6} {'DEM dt [s]':>10}")
    for name, c in table().items():
        print(f"{name:8} {c['U_over_Umf']:6.2f} {c['superficialVelocity']:8.3f} {c['restitution']:5.2f} "
              f"{c['frictionAngleDeg']:6.2f} {c['frictionCoefficient']:6.3f} {c['timeStep']:10.1e}")


def dem_values(case):
    return {k: case[k] for k in ("restitution", "frictionCoefficient", "timeStep")}


def cmd_check(args):
    case = case_or_fail(args.case)
    tool = os.path.join(BUILD, "dem-side", "ligfoam-dem-check")
    values = [f"{k}={v!r}" for k, v in dem_values(case).items()]
    r = subprocess.run([tool, "--where", f"cases/table2.csv:{args.case}", *values], capture_output=True, text=True)
    sys.stdout.write(r.stdout)
    sys.stderr.write(r.stderr)
    if r.returncode == 0:
        print(f"ligfoam check {args.case}: no problems")
    sys.exit(r.returncode)


def cmd_pack_bed(args, extra):
    tool = os.path.join(BUILD, "dem-side", "ligfoam-pack-bed")
    cmd = ["mpirun", "-np", str(args.np), tool, "-o", args.output, *extra]
    sys.exit(subprocess.call(cmd, env=mpi_env()))


def cmd_tfm(args):
    case_or_fail(args.case)
    out = args.out or os.path.join(ROOT, "run", f"{args.case}-tfm-{'jj' if args.wall_bc == 'jj' else 'newBC'}")
    if os.path.exists(out):
        fail(f"{out} exists already; ligfoam never overwrites a run (choose --out)")
    make = [sys.executable, os.path.join(ROOT, "cases", "tfm", "make_case.py"), "--out", out,
            "--lib-dir", os.path.join(BUILD, "lib"), "--np", str(args.np), "--prepare"]
    if args.wall_bc == "jj":
        make += ["--variant", "JJ"]
    else:
        if not os.path.isfile(args.wall_bc):
            fail(f"--wall-bc {args.wall_bc!r}: no such calibration file (give the OpenFOAM include file "
                 "written by the calibration, or 'jj')")
        make += ["--variant", "newBC", "--calibration", args.wall_bc]
    if args.end_time:
        make += ["--end-time", str(args.end_time)]
    if subprocess.call(make, env=mpi_env()) != 0:
        fail("making the TFM case failed")
    solver = ["twoPhaseEulerFoam"] if args.np == 1 else ["mpirun", "-np", str(args.np), "twoPhaseEulerFoam", "-parallel"]
    with open(os.path.join(out, "log.twoPhaseEulerFoam"), "w") as log:
        rc = subprocess.call(solver, cwd=out, stdout=log, stderr=subprocess.STDOUT, env=mpi_env())
    print(f"ligfoam tfm: {'finished' if rc == 0 else 'FAILED'}; case and log in {out}")
    sys.exit(rc)


def main():
    ap = argparse.ArgumentParser(prog="ligfoam", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("cases", help="list the Table 2 cases with derived parameters")
    p = sub.add_parser("check", help="validate a case without running; print every problem")
    p.add_argument("case")
    p = sub.add_parser("pack-bed", help="fill and settle the packed bed (other options go to ligfoam-pack-bed; "
                                        "see ligfoam-pack-bed --help)")
    p.add_argument("--np", type=int, default=2, help="MPI ranks (default 2)")
    p.add_argument("--output", default=os.path.join(ROOT, "run", "packedBed"), help="output directory")
    p = sub.add_parser("tfm", help="twoPhaseEulerFoam rerun with the new or the JJ front/rear-wall BC")
    p.add_argument("case")
    p.add_argument("--wall-bc", required=True, help="calibration include file (newBC) or 'jj'")
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--end-time", type=float)
    p.add_argument("--out", help="run directory (default run/<case>-tfm-<bc>)")
    args, extra = ap.parse_known_args()
    if args.command != "pack-bed" and extra:
        ap.error(f"unrecognized arguments: {' '.join(extra)}")
    {"cases": lambda: cmd_cases(args), "check": lambda: cmd_check(args),
     "pack-bed": lambda: cmd_pack_bed(args, extra), "tfm": lambda: cmd_tfm(args)}[args.command]()


if __name__ == "__main__":
    main()
