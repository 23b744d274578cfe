#!/usr/bin/env python3
"""ligfoamCoupledFoam's user errors (each must name where, what was given and what is allowed)
and a 3D mesh-map run.

    solver_inputs.py <solver> <make_case.py> <blockMesh> <work dir> <check>

Each check writes a small case (the hydrostatic preset: one sphere, no packed bed needed), spoils
one input, runs the solver and requires a non-zero exit and every expected phrase in its output.
"""
import os
import re
import shutil
import subprocess
import sys

solver, make_case, blockmesh, work, check = sys.argv[1:6]


def edit(path, old, new):
    s = open(path).read()
    if old not in s:
        sys.exit(f"FAIL: test set-up: '{old}' not in {path}")
    open(path, "w").write(s.replace(old, new, 1))


def case(name, preset="hydrostatic", extra=()):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    subprocess.run([sys.executable, make_case, preset, d, *extra], check=True, stdout=subprocess.DEVNULL)
    return d


def run(d, mesh=True):
    if mesh:
        subprocess.run([blockmesh], cwd=d, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r = subprocess.run([solver], cwd=d, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode, r.stdout


def expect_error(d, phrases):
    rc, out = run(d)
    text = " ".join(out.split())
    missing = [p for p in phrases if p not in text]
    if rc == 0 or missing:
        print(out[-3000:])
        sys.exit(f"FAIL {check}: exit {rc}, missing {missing}")
    print(f"PASS {check}: exit {rc}; message contains {phrases}")


cp = lambda d: os.path.join(d, "constant", "couplingProperties")  # noqa: E731
where = "constant/couplingProperties"

if check == "unknownKey":
    d = case(check)
    edit(cp(d), "snapshotRate", "snapshotRat")
    expect_error(d, ["unknown key 'snapshotRat'", "did you mean 'snapshotRate'?", where])
elif check == "unknownDemKey":
    d = case(check)
    edit(cp(d), "particleDensity", "particleDensty")
    expect_error(d, ["unknown DEM key 'particleDensty'", "did you mean 'particleDensity'?", "dem"])
elif check == "range":
    d = case(check)
    edit(cp(d), "gasDensity           1.2;", "gasDensity 1.2; minVoidFraction 1.5;")
    expect_error(d, ["minVoidFraction = 1.5: must be in [0.05, 1)", where])
elif check == "demRange":
    d = case(check)
    edit(cp(d), "particleDensity", "restitution 1.5; particleDensity")
    expect_error(d, ["DEM parameters rejected", "restitution = 1.5", where])
elif check == "enum":
    d = case(check)
    edit(cp(d), "particleSource       list;", "particleSource file;")
    expect_error(d, ["particleSource = file: must be one of: restart list", where])
elif check == "dragModel":
    d = case(check)
    edit(cp(d), "dragModel            Beetstra;", "dragModel Beetstr;")
    expect_error(d, ["dragModel = Beetstr: must be one of: Beetstra Gidaspow", "did you mean 'Beetstra'?"])
elif check == "missingRestart":
    d = case(check, "fixedBed", ["--restart", os.path.join(work, "no", "such.restart")])
    # a particle count that fits the column (without packedBed.json beside it, it is the default)
    edit(cp(d), "    box\n", "    particleCount 100;\n    box\n")
    expect_error(d, ["restart file", "such.restart", "does not exist"])
elif check == "schedule":
    d = case(check)
    edit(os.path.join(d, "system", "controlDict"), "deltaT          0.0001;", "deltaT 1.1e-5;")
    expect_error(d, ["deltaT", "dem.timeStep", "whole number"])
elif check == "snapshotRate":
    d = case(check)
    edit(cp(d), "snapshotRate         0;", "snapshotRate 30;")
    expect_error(d, ["snapshotRate", "30 Hz", "whole number"])
elif check == "adjustTimeStep":
    d = case(check)
    edit(os.path.join(d, "system", "controlDict"), "adjustTimeStep  no;", "adjustTimeStep yes;")
    expect_error(d, ["adjustTimeStep yes", "fixed deltaT"])
elif check == "graded":
    d = case(check)
    edit(os.path.join(d, "system", "blockMeshDict"), "simpleGrading (1 1 1)", "simpleGrading (1 2 1)")
    expect_error(d, ["is not a uniform Cartesian grid", "simpleGrading (1 1 1)"])
elif check == "boxMismatch":
    d = case(check)
    edit(cp(d), "width                0.02;", "width 0.03;")
    expect_error(d, ["the DEM box", "(0.03 0.2 0.02)", "must coincide"])
elif check == "outside":
    d = case(check)
    edit(cp(d), "(0.01 0.1 0.01)", "(0.01 0.3 0.01)")
    expect_error(d, ["particlePositions[0] = (0.01 0.3 0.01)", "inside the DEM box"])
elif check == "everyProblem":
    # Three mistakes in one file: one run reports all three.
    d = case(check)
    edit(cp(d), "snapshotRate", "snapshotRat")
    edit(cp(d), "gasDensity           1.2;", "gasDensity 1.2; minVoidFraction 1.5;")
    edit(cp(d), "particleDensity", "restitution 1.5; particleDensity")
    expect_error(d, ["3 problems", "unknown key 'snapshotRat'", "minVoidFraction = 1.5: must be in [0.05, 1)",
                     "restitution = 1.5"])
elif check == "checkOnly":
    # -check-only reads and checks everything LIGGGHTS does not need, starts nothing, writes nothing.
    d = case(check)
    subprocess.run([blockmesh], cwd=d, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r = subprocess.run([solver, "-check-only"], cwd=d, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    started = [f for f in os.listdir(d) if f.startswith("log.liggghts") or f.endswith(".h5")]
    if r.returncode != 0 or "-check-only: no problems" not in r.stdout or started:
        print(r.stdout[-3000:])
        sys.exit(f"FAIL {check}: valid case: exit {r.returncode}, wrote {started}")
    edit(os.path.join(d, "system", "controlDict"), "deltaT          0.0001;", "deltaT 1.1e-5;")
    r = subprocess.run([solver, "-check-only"], cwd=d, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    text = " ".join(r.stdout.split())
    if r.returncode == 0 or "whole number" not in text:
        print(r.stdout[-3000:])
        sys.exit(f"FAIL {check}: broken deltaT: exit {r.returncode}")
    print(f"PASS {check}: a valid case passes without starting LIGGGHTS; a deltaT of 1.1e-5 s is rejected")
elif check == "courant":
    # The terminal preset's gas at 6 m/s gives Courant 0.03 in its 20 mm cells: above 0.01.
    d = case(check, "terminal")
    edit(cp(d), "gasDensity           1.2;", "gasDensity 1.2; maxCourant 0.01;")
    expect_error(d, ["step 1 (t = 0.0001 s)", "the gas Courant number exceeds maxCourant", "> maxCourant 0.01",
                     "Nothing of this step was written"])
    written = sorted(t for t in os.listdir(d) if t[0].isdigit() and t != "0")
    if written:
        sys.exit(f"FAIL {check}: time directories {written} written after the guard stopped the run")
elif check == "courantRange":
    d = case(check)
    edit(cp(d), "gasDensity           1.2;", "gasDensity 1.2; maxCourant 0;")
    expect_error(d, ["maxCourant = 0: must be in (0, 1000]", where])
elif check == "checkpointRange":
    d = case(check)
    edit(cp(d), "gasDensity           1.2;", "gasDensity 1.2; checkpointInterval -0.1;")
    expect_error(d, ["checkpointInterval = -0.1: must be in [0, inf)", where])
elif check == "mesh3d":
    # 3 x 10 x 3 cells; the sphere sits on a vertical cell edge, shared by four cells: the
    # grid -> cell map and the weights must still give it exactly the hydrostatic force.
    d = case(check)
    edit(os.path.join(d, "system", "blockMeshDict"), "(1 10 1)", "(3 10 3)")
    edge = 0.02 / 3
    edit(cp(d), "(0.01 0.1 0.01)", f"({edge:.17g} 0.1 {edge:.17g})")
    rc, out = run(d)
    m = re.search(r"Coupling: 1 particles, 3 x 10 x 3 grid cells", out)
    v = [abs(float(x)) for l in out.splitlines() if l.startswith("particles t =")
         for x in re.search(r"meanVelocity \((\S+) (\S+) (\S+)\)", l).groups()]
    if rc != 0 or not m or max(v) > 1e-9:
        print(out[-3000:])
        sys.exit(f"FAIL {check}: exit {rc}, grid line {'found' if m else 'missing'}, max |v| {max(v, default=-1)}")
    # 1e-9 m/s: as the hydrostatic validation (the balance is exact to round-off)
    print(f"PASS {check}: 3 x 10 x 3 grid, sphere on a cell edge, max |v| {max(v):.2e} m/s < 1e-9")
else:
    sys.exit(f"unknown check {check}")
