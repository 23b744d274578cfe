#!/usr/bin/env python3
"""The fvOption ligfoamNoThetaSlipProduction takes v1912's J2 (Koch's production of Θ by the mean
slip) out of the kinetic theory's Θ equation, and nothing else.

A homogeneous suspension in one cell (periodic in y, empty in x and z: no gradient of anything),
α_s = 0.45 of case 1's spheres, no gravity, the gas pushed up by a body force of about the bed's
weight, so that a steady slip (3.6 m/s) sets in within a millisecond (the gas follows the drag at
K / (α_g ρ_g) ≈ 5000 /s). Θ then obeys an ODE with
no transport, shear or pressure work:

    1.5 α_s ρ_s dΘ/dt = −γ(Θ) Θ − 3 K Θ (+ J2),   J2 = K² d |slip|² / (4 α_s ρ_s √π (√Θ + 1e-3))

with γ = 12 (1 − e²) α_s² ρ_s g0 √Θ / (d √π), g0 Carnahan–Starling's as v1912 writes it and K
Beetstra's at the run's slip (tests/validation/beetstra_reference.py, written apart from the
solver's). Run twice from Θ = 1e-3 m²/s² for 20 ms (three decay times), with the option and
without it, each is checked against that ODE stepped as v1912 steps it (implicit Euler, the
coefficients at the old Θ), without and with J2: within 0.2 % (the ODE takes K at the end's slip;
its settling in the first millisecond moves Θ at the end by 0.01 %, while J2 left in, or taken out
twice, moves it by a factor of 8). And the two runs must differ by more than 30 %, so that the check
would see the option doing nothing.

usage: theta_source.py <make_case.py> <lib dir> <work dir> <solver>
"""
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "validation"))
import beetstra_reference  # noqa: E402

ALPHA_S, RHO_S, D, E = 0.45, 2500.0, 1.14e-3, 0.747
RHO_G, MU_G = 1.2, 1.8e-5
THETA0, DT, END = 1e-3, 1e-5, 0.02
PUSH = 11000.0   # N/m^3 on the gas: about alpha_s rho_s g, the weight a bed's gas carries
CELL = 0.01 / 3

BLOCK_MESH = f"""FoamFile {{ version 2.0; format ascii; class dictionary; object blockMeshDict; }}
vertices ( (0 0 0) ({CELL} 0 0) ({CELL} {CELL} 0) (0 {CELL} 0)
           (0 0 {CELL}) ({CELL} 0 {CELL}) ({CELL} {CELL} {CELL}) (0 {CELL} {CELL}) );
blocks ( hex (0 1 2 3 4 5 6 7) (1 1 1) simpleGrading (1 1 1) );
boundary
(
    bottom    {{ type cyclic; neighbourPatch top; faces ((0 1 5 4)); }}
    top       {{ type cyclic; neighbourPatch bottom; faces ((3 7 6 2)); }}
    sides     {{ type empty; faces ((0 4 7 3) (1 2 6 5)); }}
    frontBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
"""
UNIFORM = {"alpha.particles": f"{ALPHA_S}", "alpha.air": f"{1 - ALPHA_S}", "U.air": "(0 2.3 0)",
           "U.particles": "(0 0 0)", "Theta.particles": f"{THETA0}", "p": "1e5", "p_rgh": "1e5",
           "T.air": "300", "T.particles": "300", "alphat.particles": "0", "nut.particles": "0"}
PUSH_OPTION = f"""
gasPush
{{
    type            vectorSemiImplicitSource;
    selectionMode   all;
    volumeMode      specific;
    injectionRateSuSp {{ U.air ((0 {PUSH} 0) 0); }}
}}
"""


def sub(path, pattern, replacement, count=1):
    with open(path) as f:
        text = f.read()
    new, n = re.subn(pattern, replacement, text, count=count, flags=re.M | re.S)
    if n == 0:
        sys.exit(f"FAIL: {path}: no /{pattern}/ to change")
    with open(path, "w") as f:
        f.write(new)


def homogeneous_case(make_case, lib_dir, out, production, solver):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.check_call([sys.executable, make_case, "--variant", "JJ", "--out", out, "--lib-dir", lib_dir,
                           "--cells", "3x6x1", "--width", "0.01", "--height", "0.02", "--bed-height", "0.01",
                           "--restitution", repr(E), "--theta-slip-production", production,
                           "--end-time", repr(END), "--delta-t", repr(DT), "--fixed-step",
                           "--write-interval", repr(END)], stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "system", "blockMeshDict"), "w") as f:
        f.write(BLOCK_MESH)
    sub(os.path.join(out, "constant", "g"), r"^value\s+\([^)]*\);", "value (0 0 0);")
    sub(os.path.join(out, "system", "controlDict"), r"^writeFormat\s+\w+;", "writeFormat ascii;")
    sub(os.path.join(out, "system", "fvSolution"), r"(PIMPLE\s*\{)", r"\1\n    pRefCell 0;\n    pRefValue 1e5;")
    # one cell: no multigrid levels to make
    sub(os.path.join(out, "system", "fvSolution"), r"solver\s+GAMG;", "solver PCG; preconditioner DIC;", 0)
    options = os.path.join(out, "system", "fvOptions")
    if not os.path.exists(options):
        with open(options, "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }\n")
    with open(options, "a") as f:
        f.write(PUSH_OPTION)
    os.makedirs(os.path.join(out, "0"), exist_ok=True)
    for name in os.listdir(os.path.join(out, "0.orig")):
        if name not in UNIFORM:
            sys.exit(f"FAIL: {out}/0.orig/{name}: a field this test does not set")
        with open(os.path.join(out, "0.orig", name)) as f:
            text = f.read()
        text = re.sub(r"^internalField\s+[^;]+;", f"internalField   uniform {UNIFORM[name]};", text, flags=re.M)
        # a field's referenceLevel is added to what it reads (the template's Theta has 1e-4)
        text = re.sub(r"^referenceLevel\s+[^;]+;\n", "", text, flags=re.M)
        head = text[:text.index("boundaryField")]
        with open(os.path.join(out, "0", name), "w") as f:
            f.write(head + "boundaryField\n{\n    \"(bottom|top)\" { type cyclic; }\n"
                    "    \"(sides|frontBack)\" { type empty; }\n}\n")
    env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))
    for cmd in (["blockMesh"], [solver]):
        log_path = os.path.join(out, "log." + os.path.basename(cmd[0]))
        with open(log_path, "w") as log:
            if subprocess.call(cmd, cwd=out, stdout=log, stderr=subprocess.STDOUT, env=env) != 0:
                sys.exit(f"FAIL: {cmd[0]} in {out}; see {log_path}")


def uniform(out, name):
    with open(os.path.join(out, f"{END:g}", name)) as f:
        text = f.read()
    m = re.search(r"^internalField\s+(?:uniform\s+(\S[^;]*)|nonuniform\s+List<\w+>\s*1\s*\(\s*(\S[^;]*?)\s*\))\s*;",
                  text, re.M)
    if not m:
        sys.exit(f"FAIL: {out}/{END:g}/{name}: no one-cell internalField")
    return [float(x) for x in (m.group(1) or m.group(2)).strip("()").split()]


def g0(alpha):
    """Carnahan & Starling's radial distribution, in v1912's form."""
    return 1 / (1 - alpha) + 3 * alpha / (2 * (1 - alpha) ** 2) + alpha ** 2 / (2 * (1 - alpha) ** 3)


def reference_theta(slip, with_j2):
    """Θ at END from THETA0, stepped as v1912 does: 1.5 ρα (Θ' − Θ)/dt = (−γc − 3K + J2/(Θ + 1e-6)) Θ',
    the coefficients at the old Θ."""
    K = ALPHA_S / (math.pi / 6 * D ** 3) * beetstra_reference.beta(ALPHA_S, slip, D, RHO_G, MU_G)
    theta = THETA0
    for _ in range(round(END / DT)):
        gamma = 12 * (1 - E ** 2) * ALPHA_S ** 2 * RHO_S * g0(ALPHA_S) * math.sqrt(theta) / (D * math.sqrt(math.pi))
        j2 = 0.25 * K ** 2 * D * slip ** 2 / (ALPHA_S * RHO_S * math.sqrt(math.pi) * (math.sqrt(theta) + 1e-3))
        c = 1.5 * ALPHA_S * RHO_S / DT
        theta = c * theta / (c + gamma + 3 * K - (j2 / (theta + 1e-6) if with_j2 else 0.0))
    return theta


def main():
    make_case, lib_dir, work = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    solver = os.path.abspath(sys.argv[4])
    got = {}
    errors = []
    for production in ("off", "on"):
        out = os.path.join(work, f"production-{production}")
        homogeneous_case(make_case, lib_dir, out, production, solver)
        slip = uniform(out, "U.air")[1] - uniform(out, "U.particles")[1]
        theta = uniform(out, "Theta.particles")[0]
        want = reference_theta(slip, production == "on")
        got[production] = theta
        print(f"J2 {production}: slip {slip:.4f} m/s, Theta {theta:.5g} m^2/s^2 at t = {END:g} s; the ODE "
              f"{'with' if production == 'on' else 'without'} J2: {want:.5g} ({theta / want - 1:+.2%})")
        if abs(theta / want - 1) > 0.002:
            errors.append(f"J2 {production}: Theta {theta:.5g}, the ODE's {want:.5g}")
    if not abs(got["on"] / got["off"] - 1) > 0.3:
        errors.append(f"with and without the option Theta is {got['on']:.5g} and {got['off']:.5g}: the test cannot "
                      "tell them apart")
    if errors:
        sys.exit("FAIL: " + "; ".join(errors))
    print("OK: with the fvOption the Theta equation is v1912's without J2, and without it v1912's")


if __name__ == "__main__":
    main()
