#!/usr/bin/python3
"""ligfoamTwoPhaseEulerFoam against Debian's twoPhaseEulerFoam on the bed case (15 x 20 x 3 cells,
JJ walls, 20 fixed steps of 2e-4 s, fields written at 17 digits):

- the same binary with `solveEnergy no` and `yes`: every flow field identical to the last bit
  (the bed's phases are rhoConst with const transport, so T feeds back into nothing), and T
  left at its initial value;
- ligfoam's build (`yes`) against the stock binary: the same v1912 sources compiled twice, so
  equal to round-off, as far as the linear solvers' tolerances let it be (U's 1e-5: two runs a
  round-off apart may stop one iteration apart): max relative difference below 1e-6 of each
  field's largest value. Measured: 3e-8 at worst (U.air); one outer corrector fewer differs by
  3e-4 (p_rgh) to 0.1 (U.particles), so the band tells a build from a change of the loop;
- `solveEnergy no` with a perfectGas air is refused at start-up, naming the file and what is
  allowed.

usage: solver_identity.py <make_case.py> <lib dir> <work dir> <ligfoamTwoPhaseEulerFoam>
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from foam_fields import internal_field, internal_field_tokens, max_relative_difference  # noqa: E402

FLOW_FIELDS = ("alpha.particles", "U.particles", "U.air", "p_rgh", "p", "Theta.particles", "phi.particles",
               "phi.air", "nut.particles")
STEPS, DT = 20, 2e-4
END = f"{STEPS * DT:g}"
BUILD_ROUND_OFF = 1e-6


def sub(path, pattern, replacement):
    with open(path) as f:
        text = f.read()
    text, n = re.subn(pattern, replacement, text, flags=re.M)
    if n != 1:
        sys.exit(f"FAIL: {path}: expected one match of {pattern!r}, found {n}")
    with open(path, "w") as f:
        f.write(text)


def make(make_case, lib_dir, out, solve_energy):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.check_call([sys.executable, make_case, "--variant", "JJ", "--out", out, "--cells", "15x20x3",
                           "--end-time", END, "--delta-t", repr(DT), "--fixed-step", "--write-interval", END,
                           "--lib-dir", lib_dir, "--prepare"], stdout=subprocess.DEVNULL)
    control = os.path.join(out, "system", "controlDict")
    sub(control, r"^writeFormat\s+\w+;", "writeFormat     ascii;")
    sub(control, r"^writePrecision\s+\d+;", "writePrecision  17;")
    sub(os.path.join(out, "system", "fvSolution"), r"^(\s*solveEnergy\s+)\w+;", rf"\g<1>{solve_energy};")


def run(solver, out):
    env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))
    with open(os.path.join(out, "log.run"), "w") as log:
        rc = subprocess.call([solver], cwd=out, stdout=log, stderr=subprocess.STDOUT, env=env)
    with open(os.path.join(out, "log.run")) as f:
        return rc, f.read()


def main():
    make_case, lib_dir, work, ours = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]), \
        os.path.abspath(sys.argv[4])
    runs = {"stock": ("twoPhaseEulerFoam", "yes"), "yes": (ours, "yes"), "no": (ours, "no")}
    errors = []
    for name, (solver, energy) in runs.items():
        out = os.path.join(work, name)
        make(make_case, lib_dir, out, energy)
        rc, log = run(solver, out)
        if rc != 0 or len(re.findall(r"^Time = ", log, re.M)) != STEPS:
            sys.exit(f"FAIL: {name} ({solver}, solveEnergy {energy}) exit {rc}; see {out}/log.run")
    d = {name: os.path.join(work, name, END) for name in runs}
    for field in FLOW_FIELDS:
        same = internal_field_tokens(os.path.join(d["no"], field)) == \
            internal_field_tokens(os.path.join(d["yes"], field))
        if not same:
            errors.append(f"{field}: solveEnergy no differs from yes (the energy equations fed back)")
        rel = max_relative_difference(d["stock"], d["yes"], field)
        print(f"{field:16s} no == yes: {same}; ligfoam build against stock: max rel. diff {rel:.2e}")
        if not rel < BUILD_ROUND_OFF:
            errors.append(f"{field}: the build differs from stock by {rel:.2e} (round-off is < {BUILD_ROUND_OFF:g})")
    t0 = set(internal_field(os.path.join(work, "no", "0", "T.air")))
    t_end = set(internal_field(os.path.join(d["no"], "T.air")))
    if t_end != t0:
        errors.append(f"solveEnergy no changed T.air ({sorted(t0)} -> {len(t_end)} values)")

    # the refusal: air as a perfect gas, whose density follows T
    out = os.path.join(work, "perfectGas")
    make(make_case, lib_dir, out, "no")
    sub(os.path.join(out, "constant", "thermophysicalProperties.air"), r"^(\s*equationOfState\s+)rhoConst;",
        r"\g<1>perfectGas;")
    rc, log = run(ours, out)
    wanted = ("solveEnergy no needs", "thermophysicalProperties.air", "perfectGas", "Allowed: equationOfState rhoConst")
    if rc == 0 or any(w not in log for w in wanted):
        errors.append(f"a perfectGas air with solveEnergy no: exit {rc}, the log lacks "
                      f"{[w for w in wanted if w not in log]} (see {out}/log.run)")
    if errors:
        sys.exit("FAIL: " + "; ".join(errors))
    print("PASS: solveEnergy no is exact, the build equals stock to round-off, and a perfectGas air is refused")


if __name__ == "__main__":
    main()
