#!/usr/bin/python3
"""The coupled case writer (launcher/ligfoam/coupled_writer.py): its command line
(cases/coupled/make_case.py) writes the same case as the function, the case's DEM values win over
the preset's, and a case it cannot write is refused before anything is.

usage: coupled_writer.py <source dir> <work dir>
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "support"))
from checks import Checks  # noqa: E402  (tests/support)
from written_cases import refused, tree  # noqa: E402

check = Checks()


def main():
    src, work = sys.argv[1], os.path.abspath(sys.argv[2])
    sys.path.insert(0, os.path.join(src, "launcher"))
    from ligfoam.coupled_writer import CaseWriteError, CoupledCase, write
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    restart = os.path.join(work, "packed", "packedBed.restart")
    os.makedirs(os.path.dirname(restart))
    open(restart, "w").close()
    with open(os.path.join(work, "packed", "packedBed.json"), "w") as f:
        f.write('{"particles": 1234}')

    # the function and the command line write the same case
    case = CoupledCase("bed", restart=restart, velocity=0.9, width=0.05, cell_size=0.005, np=2, decompose="y",
                       dem={"restitution": 0.5, "timeStep": 2e-6}, contact_model="hertz", binary=True,
                       pressure_tolerance=1e-12, end_time=2.0)
    box, cells = write(case, os.path.join(work, "function"))
    check(box == (0.05, 0.2, 0.01) and cells == (10, 40, 2), f"the grid in 5 mm cubes: {box}, {cells}")
    r = subprocess.run([sys.executable, os.path.join(src, "cases", "coupled", "make_case.py"), "bed",
                        os.path.join(work, "cli"), "--restart", restart, "--velocity", "0.9", "--width", "0.05",
                        "--cell-size", "0.005", "--np", "2", "--decompose", "y", "--dem", "restitution=0.5",
                        "--dem", "timeStep=2e-6", "--contact-model", "hertz", "--binary",
                        "--pressure-tolerance", "1e-12", "--end-time", "2"], capture_output=True, text=True)
    check(r.returncode == 0, f"make_case.py: {r.stderr}")
    a, b = tree(os.path.join(work, "function")), tree(os.path.join(work, "cli"))
    check(a == b, f"make_case.py's case is the function's: {sorted(f for f in set(a) | set(b) if a.get(f) != b.get(f))}")

    # the case's DEM values win over the preset's, the packing's count is read, the law named
    text = open(os.path.join(work, "function", "constant", "couplingProperties")).read()
    for line in ("restitution          0.5;", "particleCount        1234;", "contactModel         hertz;",
                 "frictionCoefficient  0.5773502691896257;"):
        check(line in text, f"couplingProperties: '{line}'")
    check(re.search(r"n\s+\(1 2 1\);", open(os.path.join(work, "function", "system", "decomposeParDict")).read()),
          "split across x")

    # refusals that say what and what is allowed, before a file is written
    for bad, says in ((CoupledCase("nope"), "no such preset (known: bed, budget"),
                      (CoupledCase("bed"), "preset bed needs --restart"),
                      (CoupledCase("settling", cell_size=0.01), "--cell-size is for the bed presets (bed, sweep)"),
                      (CoupledCase("sweep", restart=restart), "the sweep preset needs --sweep"),
                      (CoupledCase("bed", restart=restart, dem={"box": 1.0}), "--dem box=1.0: expected KEY=NUMBER"),
                      (CoupledCase("bed", restart=restart, np=0), "--np 0: must be at least 1"),
                      (CoupledCase("bed", restart=restart, width=0.051), "the width 0.051 m is 15.3 cells")):
        refused(check, write, bad, os.path.join(work, "refused"), says, CaseWriteError)
    r = subprocess.run([sys.executable, os.path.join(src, "cases", "coupled", "make_case.py"), "bed",
                        os.path.join(work, "x"), "--restart", restart, "--dem", "restitution=high"],
                       capture_output=True, text=True)
    check(r.returncode != 0 and "make_case.py: --dem 'restitution=high': expected KEY=NUMBER" in r.stderr,
          f"a --dem that is not a number: {r.stderr}")
    check.finish("launcher.coupledWriter")


if __name__ == "__main__":
    main()
