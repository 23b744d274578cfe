#!/usr/bin/python3
"""The TFM case writer (launcher/ligfoam/tfm_writer.py): its ranges are the case file's key table,
its command line (cases/tfm/make_case.py) writes the same case as the function, values land in
the files twoPhaseEulerFoam reads, and a case it cannot write is refused before anything is.

usage: tfm_writer.py <source dir> <work dir>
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


def entries(path, key):
    with open(path) as f:
        return re.findall(rf"^\s*{re.escape(key)}\s+([^;]+);", f.read(), re.M)


def main():
    src, work = sys.argv[1], os.path.abspath(sys.argv[2])
    sys.path.insert(0, os.path.join(src, "launcher"))
    from ligfoam.casefile_keys import KEYS
    from ligfoam.tfm_writer import RANGE_KEYS, CaseWriteError, TfmCase, problems, write
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # the ranges are the case file's: each value's key exists, and a value just outside it is refused
    # naming the key, one just inside accepted
    for name, key in RANGE_KEYS.items():
        check(key in KEYS, f"{name}: its key [{key[0]}] {key[1]} is in the case-file table")
        k = KEYS[key]
        above = problems(TfmCase(variant="JJ", **{name: k.high * 1.01 + 1e-9}))
        check(len(above) == 1 and f"[{key[0]}] {key[1]}" in above[0] and f"{k.high:g}]" in above[0],
              f"{name} above {k.high}: {above}")
        check(problems(TfmCase(variant="JJ", **{name: k.high})) == [], f"{name} = {k.high} (the top) accepted")
        low = problems(TfmCase(variant="JJ", **{name: k.low}))
        check((low == []) == k.low_included, f"{name} = {k.low}: {'accepted' if k.low_included else 'refused'}: {low}")

    # refusals that say what was given and what is allowed, before a file is written
    for case, says in ((TfmCase(variant="XX"), "no such wall variant (known: newBC, JJ, LB)"),
                       (TfmCase(variant="LB"), "--variant LB needs --lib-dir"),
                       (TfmCase(variant="JJ", calibration="f"), "--calibration is for --variant newBC only"),
                       (TfmCase(variant="JJ", drag="Ergun"), "--drag 'Ergun': must be one of Beetstra, Gidaspow"),
                       (TfmCase(variant="JJ", bed_height=0.3), "--bed-height 0.3: must be above 0 and below the box"),
                       (TfmCase(variant="JJ", cells=(15, 0, 3)), "--cells (15, 0, 3): must be three whole counts"),
                       (TfmCase(variant="JJ", theta_slip_production="off"), "needs --lib-dir (its fvOption")):
        refused(check, write, case, os.path.join(work, "refused"), says, CaseWriteError)

    # values in the files the solver reads; a whole number written as the float it stands for
    lib = os.path.join(work, "lib")
    case = TfmCase(variant="LB", lib_dir=lib, cells=(15, 20, 3), width=0.05, velocity=1.5, restitution=0.747,
                   wall_restitution=0.9, wall_friction=0.3, alpha_min_friction=0.59, end_time=20,
                   theta_slip_production="off", drag="Gidaspow", purge_write=3, start_from_latest=True)
    out = write(case, os.path.join(work, "function"))
    control = os.path.join(out, "system", "controlDict")
    check(entries(control, "endTime") == ["20.0"] and entries(control, "purgeWrite") == ["3"]
          and entries(control, "startFrom") == ["latestTime"], f"controls: {entries(control, 'endTime')}")
    kt = os.path.join(out, "constant", "turbulenceProperties.particles")
    check(entries(kt, "e") == ["0.747"] and entries(kt, "alphaMinFriction") == ["0.59"], "kinetic theory's e and onset")
    walls = os.path.join(out, "constant", "frontRearWalls", "U.particles")
    check(entries(walls, "wallFrictionCoefficient") == ["0.3"] and entries(walls, "restitutionCoefficient") == ["0.9"],
          "LB's wall friction and restitution")
    check(entries(os.path.join(out, "0.orig", "U.air"), "inletVelocity") == ["uniform (0 1.5 0)"], "inlet velocity")
    check([entries(os.path.join(out, "system", "meshDensity"), k) for k in ("nx", "ny", "nz")] == [["15"], ["20"], ["3"]],
          "grid")
    check(entries(os.path.join(out, "system", "fvOptions"), "type") == ["ligfoamNoThetaSlipProduction"], "J2 off")
    libs = entries(control, "libs")[0]
    check("libligfoamTfmLiBenyahia.so" in libs and "libligfoamTfmThetaSources.so" in libs, f"libs: {libs}")
    check("GidaspowErgunWenYu" in open(os.path.join(out, "constant", "phaseProperties")).read(), "Gidaspow's drag")

    # the command line writes the very case the function does
    r = subprocess.run([sys.executable, os.path.join(src, "cases", "tfm", "make_case.py"), "--variant", "LB",
                        "--out", os.path.join(work, "cli"), "--lib-dir", lib, "--cells", "15x20x3", "--width", "0.05",
                        "--velocity", "1.5", "--restitution", "0.747", "--wall-restitution", "0.9",
                        "--wall-friction", "0.3", "--alpha-min-friction", "0.59", "--end-time", "20",
                        "--theta-slip-production", "off", "--drag", "Gidaspow", "--purge-write", "3",
                        "--start-from-latest"], capture_output=True, text=True)
    check(r.returncode == 0, f"make_case.py: {r.stderr}")
    a, b = tree(os.path.join(work, "function")), tree(os.path.join(work, "cli"))
    check(a == b, f"make_case.py's case is the function's: {sorted(f for f in set(a) | set(b) if a.get(f) != b.get(f))}")
    r = subprocess.run([sys.executable, os.path.join(src, "cases", "tfm", "make_case.py"), "--variant", "JJ",
                        "--out", os.path.join(work, "bad"), "--cells", "15x20", "--alpha-max", "0.9"],
                       capture_output=True, text=True)
    check(r.returncode != 0 and "make_case.py: --cells '15x20' is not NXxNYxNZ" in r.stderr, f"bad cells: {r.stderr}")
    check.finish("launcher.tfmWriter")


if __name__ == "__main__":
    main()
