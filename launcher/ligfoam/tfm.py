"""The TFM reruns (twoPhaseEulerFoam): a case of a bed with the calibrated or the Johnson & Jackson
front/rear walls (cases/tfm/make_case.py), its field snapshots, and runs side by side."""
import os
import re
import subprocess
import sys
import time

from . import casefile, cases, walls
from .console import fail, mpi_env, run_checked, say
from .paths import BUILD, ROOT, TFM_SOLVER


def wall_coefficients(path):
    """A wallCalibration file's numeric A, B and Z entries as written (those it has): what the
    new-BC rerun is made from. Its comment lines name the snapshots it came from, which an export
    rewrites, so a rerun's inputs are these, not the file's SHA-256."""
    with open(path, errors="replace") as f:
        text = f.read()
    return {k: m.group(1) for k in ("A", "B", "Z") for m in [re.search(rf"^{k}\s+([-+0-9.eE]+)\s*;", text, re.M)] if m}


def tfm_cells(bed):
    return "x".join(str(round(length / bed["cellSize"])) for length in bed["box"])


def closure_flags(bed):
    """make_case.py's flags of the bed's contact and [tfm] closures."""
    return ["--restitution", repr(bed["tfmRestitution"]), "--wall-restitution", repr(bed["wallRestitution"]),
            "--friction-angle", repr(bed["frictionAngleDeg"]), "--specularity", repr(bed["specularity"]),
            "--alpha-max", repr(bed["alphaMax"]), "--alpha-min-friction", repr(bed["alphaMinFriction"]),
            "--drag", cases.tfm_drag(bed), "--theta-slip-production", bed["thetaSlipProduction"],
            "--wall-friction", repr(bed["wallFrictionCoefficient"])]


def tfm_case(bed, out, wall_bc, end_time, np_, write_interval=None, purge_write=None, resumable=False):
    """Make the TFM rerun of `bed` (a case narrowed to its width, its U_mf known) in `out`: its
    box and mesh, particles, gas, velocity, contact and closures, and an initial bed at the case's
    alpha_s holding the DEM's solids volume. Returns its solver command. `resumable`: it restarts
    from its newest time directory, and its field snapshots continue their file."""
    W, H, Z = bed["box"]
    solids = bed["particleCount"] * casefile.mean_particle_volume(bed)
    a0 = bed["tfmInitialSolidsFraction"]
    make = [sys.executable, os.path.join(ROOT, "cases", "tfm", "make_case.py"), "--out", out,
            "--lib-dir", os.path.join(BUILD, "lib"), "--np", str(np_), "--prepare",
            "--width", repr(W), "--height", repr(H), "--thickness", repr(Z), "--cells", tfm_cells(bed),
            "--diameter", repr(bed["particleDiameter"]), "--particle-density", repr(bed["particleDensity"]),
            "--gas-density", repr(bed["gasDensity"]), "--gas-viscosity", repr(bed["gasViscosity"]),
            "--bed-height", repr(solids / (a0 * W * Z)), "--initial-solids-fraction", repr(a0),
            "--velocity", repr(bed["superficialVelocity"]), *closure_flags(bed)]
    if write_interval is not None:
        make += ["--write-interval", repr(write_interval)]
    if purge_write is not None:
        make += ["--purge-write", str(purge_write)]
    if resumable:
        make += ["--start-from-latest"]
    wall = walls.of_wall_bc(wall_bc)
    if not wall.calibrated:
        make += ["--variant", wall.name]
    else:
        if not os.path.isfile(wall_bc):
            fail(f"--wall-bc {wall_bc!r}: no such calibration file (give the wallCalibration include "
                 "file written by ligfoam calibrate, or one of "
                 f"{', '.join(repr(w.name.lower()) for w in walls.all_walls() if not w.calibrated)})")
        missing = [k for k in ("A", "B", "Z") if k not in wall_coefficients(wall_bc)]
        if missing:
            fail(f"--wall-bc {wall_bc}: no numeric {', '.join(missing)} entr{'y' if len(missing) == 1 else 'ies'} "
                 "(a wallCalibration file of ligfoam calibrate holds 'A <number>;', 'B <number>;' and "
                 "'Z <number>;' lines)")
        make += ["--variant", wall.name, "--calibration", wall_bc]
    if end_time:
        make += ["--end-time", repr(end_time)]
    run_checked(make, "making the TFM case")
    run_checked([sys.executable, os.path.join(ROOT, "cases", "tfm", "add_field_snapshots.py"), "--case", out,
                 "--lib-dir", os.path.join(BUILD, "lib"), "--cells", tfm_cells(bed),
                 "--interval", repr(1.0 / bed["tfmFrameRate"]), *(["--resume"] if resumable else [])],
                "adding the field snapshots")
    return [TFM_SOLVER] if np_ == 1 else ["mpirun", "-np", str(np_), TFM_SOLVER, "-parallel"]


def tfm_runs(bed, runs, end_time):
    """Run TFM cases side by side (one core each): runs = [(out, wall_bc)]."""
    procs = []
    for out, wall_bc in runs:
        solver = tfm_case(bed, out, wall_bc, end_time, 1)
        log = open(os.path.join(out, "log.twoPhaseEulerFoam"), "w")
        procs.append((out, subprocess.Popen(solver, cwd=out, stdout=log, stderr=subprocess.STDOUT, env=mpi_env()), log))
        say(f"TFM {os.path.basename(out)} started")
    start = time.time()
    for out, proc, log in procs:
        rc = proc.wait()
        log.close()
        if rc != 0:
            fail(f"twoPhaseEulerFoam failed in {out} (exit {rc}); see {out}/log.twoPhaseEulerFoam")
    say(f"TFM runs done in {time.time() - start:.0f} s wall")
    return [os.path.join(out, "fieldSnapshots.h5") for out, _ in runs]
