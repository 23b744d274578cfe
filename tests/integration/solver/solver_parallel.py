#!/usr/bin/env python3
"""ligfoamCoupledFoam under mpirun: the distributed particle <-> cell exchange.

    solver_parallel.py <check> --solver EXE --make-case PY --blockmesh EXE --mpiexec EXE
                       --restart FILE --work DIR

The bed: the column packed bed (2320 spheres, 0.01 x 0.01 m) in a 3 x 60 x 3 grid, inlet at
1.24 m/s. With 2 ranks LIGGGHTS splits the box at x = 5 mm (mid-column: many spheres straddle the
split) and OpenFOAM splits the mesh either along x (simple (2 1 1): 1.5 columns each, its split
runs through the middle column in y, so the two decompositions do not coincide) or across it
(simple (1 2 1): deliberately mismatched, every DEM rank talks to both CFD ranks).

Checks:
  equality  the same particles (the packed bed at t = 0) on 1 rank and on 2 ranks with both
            decompositions, dynamic and frozen: the fields of the first step, computed from the
            particles before any gas solve (voidfraction, Ksl = K/rho_g, dragSource = S/rho_g,
            Us), and each particle's beta and drag equal the serial ones to 1e-10 relative (they
            differ only by the summation order of the partial sums over ranks; the later gas
            fields also carry the linear solvers' tolerance, so they are not compared bitwise).
  dynamic   a 20-step fluidizing run on 2 ranks, every pressure solve to 1e-12: every particle
            present once in every snapshot frame, the momentum budget (sum of particle drag + sum
            of gas sources) zero to 1e-12 of the drag magnitudes every step, the mean particle
            velocity of the serial run reproduced to 1e-6, and each particle's position and
            velocity and each cell's U, p_rgh, voidfraction, Ksl and dragSource against the
            serial run's within a bound from round-off growth measured beside it
            (DYNAMIC_STEPS says how).
  pressureSolver  make_case.py writes the serial pressure solver (PCG, preconditioner
            cartesianMG) for 1 rank and GAMG for 2; cartesianMG on a decomposed case stops before
            the first step with an error that names the processor patches and GAMG.
"""
import argparse
import os
import re
import shutil
import struct
import subprocess
import sys

import numpy as np

DT = 1e-4
FIRST_STEP = "0.0001"
# The dynamic check's tolerance comes from round-off growth, measured in the same test: a second
# serial run whose inlet velocity differs by TWIN_PERTURBATION (relative; the pressure solves'
# tolerance, PRESSURE_TOLERANCE, so the two runs' solves may differ by as much every step)
# diverges from the first as round-off does once two runs differ at all (the packed bed's
# contacts amplify it). The 2-rank run differs from the serial one from its first exchange on
# (sums over ranks in another order) and again every step; with each step's difference no larger
# than the twin's and grown no faster, after n steps it is at most n times the twin's divergence.
# Measured at 20 steps: the 2-rank run sits at 0.4-1.7 times the twin's, and an inlet 1e-9 off
# (a real error 1000 times the twin's) exceeds the bound in the particles, Ksl and dragSource.
# The bound is also never above the fixed limits this check had before (3e-5 for the gas
# fields, 1e-4 for the particles, set from the solvers' 1e-3 first-corrector tolerance, which
# the tighter solves here only make safer).
EARLIER_LIMITS = {"particle": 1e-4, "gas": 3e-5}
DYNAMIC_STEPS = 20
PRESSURE_TOLERANCE = "1e-12"
TWIN_PERTURBATION = 1e-12
BED_VELOCITY = 1.24   # m/s: the bed preset's inlet (cases/coupled/make_case.py)


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited with {r.returncode}:\n" + open(os.path.join(cwd, log)).read()[-3000:])


def coupled_run(a, name, np_, axis="x", frozen=False, steps=1, snapshot_rate=0.0, reconstruct=FIRST_STEP,
                extra=()):
    case = os.path.join(a.work, name)
    shutil.rmtree(case, ignore_errors=True)
    cmd = [sys.executable, a.make_case, "bed", case, "--restart", a.restart, "--width", "0.01",
           "--end-time", f"{steps * DT:.6g}", "--write-interval", f"{DT:g}", "--binary",
           "--snapshot-rate", f"{snapshot_rate:g}", "--particle-forces", "forces.txt",
           "--np", str(np_), "--decompose", axis, *extra]
    if frozen:
        cmd.append("--frozen")
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    bin_dir = os.path.dirname(a.blockmesh)
    run([a.blockmesh], case, "log.blockMesh")
    if np_ == 1:
        run([a.solver], case, "log.run")
    else:
        run([os.path.join(bin_dir, "decomposePar")], case, "log.decomposePar")
        run([a.mpiexec, "--allow-run-as-root", "-np", str(np_), a.solver, "-parallel"], case, "log.run")
        run([os.path.join(bin_dir, "reconstructPar"), "-time", reconstruct], case, "log.reconstructPar")
    log = open(os.path.join(case, "log.run")).read()
    if np_ > 1 and "distributed exchange over" not in log:
        sys.exit(f"FAIL: {name}: the log does not report the distributed exchange")
    return case


def internal_field(case, time, field):
    """internalField of a binary OpenFOAM field as an (n, components) array."""
    data = open(os.path.join(case, time, field), "rb").read()
    m = re.search(rb"internalField\s+nonuniform\s+List<(scalar|vector)>\s+(\d+)\s*\(", data)
    if m is None:
        u = re.search(rb"internalField\s+uniform\s+\(?([^;)]*)\)?;", data)
        if u is None:
            sys.exit(f"FAIL: cannot parse {case}/{time}/{field}")
        return np.array([[float(v) for v in u.group(1).split()]])
    comps = 1 if m.group(1) == b"scalar" else 3
    n = int(m.group(2))
    values = struct.unpack_from(f"<{n * comps}d", data, m.end())
    return np.array(values).reshape(n, comps)


def forces_at_first_step(case, ranks):
    """{id: (beta, drag x, y, z)} of the first coupled step (t = 0; the constructor's update and
    step 1 see the same particles, the later line wins)."""
    out = {}
    for r in range(ranks):
        for line in open(os.path.join(case, f"forces.txt.{r}")):
            if line.startswith("#"):
                continue
            t, pid, *vals = line.split()
            if float(t) == 0.0:
                out[int(pid)] = np.array([float(v) for v in vals])
    return out


def compare_fields(ref_case, case, what):
    ok = True
    for field in ("voidfraction", "Ksl", "dragSource", "Us"):
        a, b = internal_field(ref_case, FIRST_STEP, field), internal_field(case, FIRST_STEP, field)
        if a.shape != b.shape:
            print(f"FAIL {what} {field}: {a.shape} vs {b.shape} values")
            ok = False
            continue
        scale = np.max(np.abs(a))
        worst = np.max(np.abs(a - b)) / scale if scale > 0 else np.max(np.abs(b))
        good = worst <= 1e-10
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} {what} {field}: max |difference| / max |serial| = {worst:.3e}"
              f" (limit 1e-10; max |serial| {scale:.6g})")
    return ok


def compare_forces(ref, got, what):
    if sorted(ref) != sorted(got):
        print(f"FAIL {what}: {len(got)} particles with forces, the serial run has {len(ref)}"
              f" ({len(set(ref) ^ set(got))} ids differ)")
        return False
    beta = max(abs(got[i][0] - ref[i][0]) / abs(ref[i][0]) for i in ref)
    drag_scale = {i: np.linalg.norm(ref[i][1:]) for i in ref}
    drag = max((np.linalg.norm(got[i][1:] - ref[i][1:]) / drag_scale[i] if drag_scale[i] > 0
                else np.linalg.norm(got[i][1:])) for i in ref)
    good = beta <= 1e-10 and drag <= 1e-10
    print(f"{'PASS' if good else 'FAIL'} {what}: per-particle beta relative difference max {beta:.3e},"
          f" drag {drag:.3e} (limit 1e-10; {len(ref)} particles)")
    return good


def check_equality(a):
    ok = True
    for frozen in (False, True):
        kind = "frozen" if frozen else "dynamic"
        serial = coupled_run(a, f"{kind}.np1", 1, frozen=frozen)
        ref_forces = forces_at_first_step(serial, 1)
        for axis in ("x", "y"):
            case = coupled_run(a, f"{kind}.np2.{axis}", 2, axis=axis, frozen=frozen)
            what = f"{kind}, 2 ranks, OpenFOAM split along {axis}"
            ok &= compare_fields(serial, case, what)
            ok &= compare_forces(ref_forces, forces_at_first_step(case, 2), what)
    return ok


def log_values(case, prefix, pattern):
    pat = re.compile(pattern)
    return [[float(g) for g in pat.search(l).groups()]
            for l in open(os.path.join(case, "log.run")) if l.startswith(prefix)]


def last_frame(case):
    """{id: (x, y, z, vx, vy, vz)} of the last particle snapshot frame."""
    import h5py
    with h5py.File(os.path.join(case, "particles.h5"), "r") as f:
        o, n = int(f["frames/offset"][-1]), int(f["frames/count"][-1])
        ids = f["particles/id"][o:o + n]
        x, v = f["particles/position"][o:o + n], f["particles/velocity"][o:o + n]
    return {int(i): np.concatenate([xi, vi]) for i, xi, vi in zip(ids, x, v)}


def particle_differences(ref, other):
    """Per particle after the last step, matched by id: max |dx| / d_p and max |dv| / max |v|."""
    p1, p2 = last_frame(ref), last_frame(other)
    if sorted(p1) != sorted(p2):
        return np.inf, np.inf
    dx = max(np.linalg.norm(p2[i][:3] - p1[i][:3]) for i in p1) / 1.14e-3
    vmax = max(np.linalg.norm(p1[i][3:]) for i in p1)
    return dx, max(np.linalg.norm(p2[i][3:] - p1[i][3:]) for i in p1) / vmax


def field_difference(ref, other, time, field):
    """Cell by cell, each cell against its own magnitude (floored at 1e-3 of the field's largest,
    where a component passes through zero)."""
    f1, f2 = internal_field(ref, time, field), internal_field(other, time, field)
    if f1.shape != f2.shape:
        return np.inf
    mag1 = np.linalg.norm(f1, axis=1)
    floor = 1e-3 * mag1.max() if mag1.max() > 0 else 1.0
    return np.max(np.linalg.norm(f2 - f1, axis=1) / np.maximum(mag1, floor))


def check_dynamic(a):
    import h5py
    steps = DYNAMIC_STEPS
    last = f"{steps * DT:.6g}"
    tight = ["--pressure-tolerance", PRESSURE_TOLERANCE]
    serial = coupled_run(a, "dynamic.np1", 1, steps=steps, snapshot_rate=1 / DT, extra=tight)
    twin = coupled_run(a, "dynamic.np1.twin", 1, steps=steps, snapshot_rate=1 / DT,
                       extra=tight + ["--velocity", repr(BED_VELOCITY * (1 + TWIN_PERTURBATION))])
    case = coupled_run(a, "dynamic.np2", 2, steps=steps, snapshot_rate=1 / DT, reconstruct=last, extra=tight)
    ok = True

    with h5py.File(os.path.join(case, "particles.h5"), "r") as f:
        counts, offsets = f["frames/count"][:], f["frames/offset"][:]
        ids = f["particles/id"][:]
        expected = int(counts[0])
        bad = [k for k in range(len(counts))
               if len(np.unique(ids[offsets[k]:offsets[k] + counts[k]])) != expected or counts[k] != expected]
    good = len(counts) == steps + 1 and not bad
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} particle count: {len(counts)} frames (expected {steps + 1}), each with "
          f"{expected} distinct ids; frames with a missing or repeated id: {bad}")

    num = r"(\S+)"
    budget = log_values(case, "momentumBudget", rf"sumOfMagnitudes {num} relativeResidual {num}")
    worst = max(r for _, r in budget)
    good = len(budget) == steps and worst <= 1e-12
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} momentum budget on 2 ranks: {len(budget)} steps, worst relative residual "
          f"{worst:.3e} (limit 1e-12)")

    vel = rf"meanVelocity \({num} {num} {num}\)"
    v1 = np.array(log_values(serial, "particles t =", vel))
    v2 = np.array(log_values(case, "particles t =", vel))
    scale = np.max(np.linalg.norm(v1, axis=1))
    diff = np.max(np.linalg.norm(v1 - v2, axis=1)) / scale if v1.shape == v2.shape else np.inf
    good = diff <= 1e-6
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} 2 ranks reproduce the serial mean particle velocity: max difference "
          f"{diff:.3e} of its largest magnitude {scale:.4g} m/s (limit 1e-6)")

    # Against n times the twin's divergence (DYNAMIC_STEPS says why); a twin that did not
    # diverge at all would make the bound meaningless, so it must have.
    pairs = list(zip(("particle |dx| / d_p", "particle |dv| / max |v|"),
                     particle_differences(serial, twin), particle_differences(serial, case)))
    pairs += [(f"{field} per cell", field_difference(serial, twin, last, field),
               field_difference(serial, case, last, field))
              for field in ("U", "p_rgh", "voidfraction", "Ksl", "dragSource")]
    for what, envelope, got in pairs:
        limit = min(steps * envelope, EARLIER_LIMITS["particle" if what.startswith("particle") else "gas"])
        good = 0 < envelope < np.inf and got <= limit
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} {what} at t = {last} s: 2 ranks {got:.3e} against the serial run; "
              f"the twin (inlet x (1 + {TWIN_PERTURBATION:g})) {envelope:.3e}; limit min({steps} x twin, earlier) = {limit:.3e} "
              f"(ratio {got / envelope if envelope > 0 else np.inf:.2f})")
    return ok


def check_pressure_solver(a):
    ok = True
    serial = os.path.join(a.work, "serial")
    decomposed = os.path.join(a.work, "decomposed")
    for case, np_ in ((serial, 1), (decomposed, 2)):
        shutil.rmtree(case, ignore_errors=True)
        subprocess.run([sys.executable, a.make_case, "bed", case, "--restart", a.restart, "--width", "0.01",
                        "--end-time", f"{DT:.6g}", "--np", str(np_)], check=True, stdout=subprocess.DEVNULL)
    solvers = {}
    for case in (serial, decomposed):
        m = re.search(r"^\s*p_rgh\s*\{([^}]*)\}", open(os.path.join(case, "system", "fvSolution")).read(), re.M)
        solvers[case] = m.group(1) if m else ""
    for case, want in ((serial, "preconditioner cartesianMG"), (decomposed, "solver GAMG")):
        good = want in solvers[case]
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} {os.path.basename(case)} case: p_rgh {{{solvers[case].strip()}}} has '{want}'")
    # the decomposed case with the serial solver's p_rgh entry
    path = os.path.join(decomposed, "system", "fvSolution")
    text = open(path).read().replace(solvers[decomposed], solvers[serial])
    open(path, "w").write(text)
    bin_dir = os.path.dirname(a.blockmesh)
    run([a.blockmesh], decomposed, "log.blockMesh")
    run([os.path.join(bin_dir, "decomposePar")], decomposed, "log.decomposePar")
    with open(os.path.join(decomposed, "log.run"), "w") as f:
        r = subprocess.run([a.mpiexec, "--allow-run-as-root", "-np", "2", a.solver, "-parallel"], cwd=decomposed,
                           stdout=f, stderr=subprocess.STDOUT)
    log = open(os.path.join(decomposed, "log.run")).read()
    expected = ("preconditioner cartesianMG (field p_rgh, system/fvSolution): the mesh has coupled patches "
                "(processor or cyclic;")
    good = r.returncode != 0 and expected in log and "use solver GAMG for this case" in log
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} cartesianMG on 2 ranks: exit {r.returncode}, "
          f"{'the error names the coupled patches and GAMG' if good else 'log tail:' + log[-1500:]}")
    steps = log.count("\nTime = ")
    good = steps <= 1 and "momentumBudget" not in log
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} it stopped in the first step's pressure solve (no step finished)")
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("check", choices=["equality", "dynamic", "pressureSolver"])
    for opt in ("--solver", "--make-case", "--blockmesh", "--mpiexec", "--restart", "--work"):
        ap.add_argument(opt, required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    if not os.path.exists(a.restart):
        sys.exit(f"FAIL: {a.restart} missing (the validation.coupled.pack fixture makes it)")
    ok = {"equality": check_equality, "dynamic": check_dynamic, "pressureSolver": check_pressure_solver}[a.check](a)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
