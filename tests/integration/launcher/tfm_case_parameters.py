#!/usr/bin/python3
"""`ligfoam tfm <case>` makes the TFM rerun of that case, not case 1's: for cases 2, 3 and 4 of
Table 2 the generated case (--dry-run: meshed and initialised, not run) holds the case's friction
angle, restitution (kinetic theory and the JJ walls' theta condition) and inlet velocity, read
back from the files twoPhaseEulerFoam reads.

usage: tfm_case_parameters.py <build/bin/ligfoam> <work dir>
"""
import os
import re
import shutil
import subprocess
import sys


def value(path, key):
    """The values of every `key value;` line of an OpenFOAM dictionary file."""
    return re.findall(rf"^\s*{re.escape(key)}\s+([^;]+);", open(path).read(), re.M)


def main():
    ligfoam, work = sys.argv[1], os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # Table 2: U = U/U_mf x 0.62 m/s; e; friction angle
    expected = {"case2": (1.24, 0.9, 5.71), "case3": (1.24, 0.5, 30.0), "case4": (1.085, 0.9, 30.0)}
    errors = []
    for name, (u, e, angle) in expected.items():
        # the JJ variant: the calibrated one has the same template and no theta restitution
        out = os.path.join(work, f"{name}-JJ")
        r = subprocess.run([ligfoam, "tfm", name, "--wall-bc", "jj", "--out", out, "--dry-run"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"FAIL: ligfoam tfm {name} exited {r.returncode}: {r.stdout[-2000:]}{r.stderr[-2000:]}")
        kt = os.path.join(out, "constant", "turbulenceProperties.particles")
        got = {
            "e (kinetic theory)": [float(x) for x in value(kt, "e")],
            "phi (JohnsonJackson friction)": [float(x) for x in value(kt, "phi")],
            "restitutionCoefficient (side walls)": [float(x) for x in value(os.path.join(out, "0", "Theta.particles"),
                                                                             "restitutionCoefficient")],
            "restitutionCoefficient (front/rear JJ)": [float(x) for x in value(
                os.path.join(out, "constant", "frontRearWalls", "Theta.particles"), "restitutionCoefficient")],
            "inletVelocity y": [float(x.split()[2]) for x in value(os.path.join(out, "0", "U.air"), "inletVelocity")],
        }
        want = {"e (kinetic theory)": e, "phi (JohnsonJackson friction)": angle,
                "restitutionCoefficient (side walls)": e, "restitutionCoefficient (front/rear JJ)": e,
                "inletVelocity y": u}
        for key, w in want.items():
            if got[key] != [w] and not (len(got[key]) == 1 and abs(got[key][0] - w) < 1e-12):
                errors.append(f"{name}: {key} = {got[key]}, expected {w}")
        print(f"{name}: " + ", ".join(f"{k} {v}" for k, v in got.items()))
    if errors:
        sys.exit("FAIL: " + "; ".join(errors))
    print("OK: cases 2, 3 and 4 carry their friction angle, restitution and inlet velocity")


if __name__ == "__main__":
    main()
