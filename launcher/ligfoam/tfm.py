"""The TFM reruns (twoPhaseEulerFoam): the case of a bed with one wall condition's front and rear
walls (written by tfm_writer.py), its field snapshots, and runs side by side."""
import os
import re
import subprocess
import time

from . import casefile, cases, grid, walls
from .console import fail, mpi_env, say
from .paths import BUILD, TFM_SOLVER
from .tfm_writer import CaseWriteError, TfmCase, add_field_snapshots, write


def wall_coefficients(path):
    """A wallCalibration file's numeric A, B and Z entries as written (those it has): what the
    new-BC rerun is made from. Its comment lines name the snapshots it came from, which an export
    rewrites, so a rerun's inputs are these, not the file's SHA-256."""
    with open(path, errors="replace") as f:
        text = f.read()
    return {k: m.group(1) for k in ("A", "B", "Z") for m in [re.search(rf"^{k}\s+([-+0-9.eE]+)\s*;", text, re.M)] if m}


def tfm_cells(bed):
    """The TFM grid of the bed: its box in [mesh] cell_size cells (the case file was checked to fit)."""
    return grid.counts(bed["box"], bed["cellSize"])


def closures(bed):
    """The TfmCase values of the bed's contact and [tfm] closures."""
    return {"restitution": bed["tfmRestitution"], "wall_restitution": bed["wallRestitution"],
            "friction_angle": bed["frictionAngleDeg"], "specularity": bed["specularity"],
            "alpha_max": bed["alphaMax"], "alpha_min_friction": bed["alphaMinFriction"],
            "drag": cases.tfm_drag(bed), "theta_slip_production": bed["thetaSlipProduction"],
            "wall_friction": bed["wallFrictionCoefficient"]}


def tfm_case(bed, out, wall_bc, end_time, np_, write_interval=None, purge_write=None, resumable=False):
    """Write the TFM rerun of `bed` (a case narrowed to its width, its U_mf known) to `out`: its
    box and mesh, particles, gas, velocity, contact and closures, and an initial bed at the case's
    alpha_s holding the DEM's solids volume (tfm_writer.py). Returns its solver command.
    `resumable`: it restarts from its newest time directory, and its field snapshots continue
    their file."""
    W, H, Z = bed["box"]
    solids = bed["particleCount"] * casefile.mean_particle_volume(bed)
    a0 = bed["tfmInitialSolidsFraction"]
    wall = walls.of_wall_bc(wall_bc)
    if wall.calibrated:
        if not os.path.isfile(wall_bc):
            fail(f"--wall-bc {wall_bc!r}: no such calibration file (give the wallCalibration include "
                 "file written by ligfoam calibrate, or one of "
                 f"{', '.join(repr(w.name.lower()) for w in walls.all_walls() if not w.calibrated)})")
        missing = [k for k in ("A", "B", "Z") if k not in wall_coefficients(wall_bc)]
        if missing:
            fail(f"--wall-bc {wall_bc}: no numeric {', '.join(missing)} entr{'y' if len(missing) == 1 else 'ies'} "
                 "(a wallCalibration file of ligfoam calibrate holds 'A <number>;', 'B <number>;' and "
                 "'Z <number>;' lines)")
    case = TfmCase(
        variant=wall.name, calibration=wall_bc if wall.calibrated else None, cells=tfm_cells(bed),
        width=W, height=H, thickness=Z, diameter=bed["particleDiameter"], particle_density=bed["particleDensity"],
        gas_density=bed["gasDensity"], gas_viscosity=bed["gasViscosity"], bed_height=solids / (a0 * W * Z),
        initial_solids_fraction=a0, velocity=bed["superficialVelocity"], **closures(bed),
        lib_dir=os.path.join(BUILD, "lib"), np=np_, end_time=end_time or None, write_interval=write_interval,
        purge_write=purge_write, start_from_latest=resumable, prepare=True)
    try:
        write(case, out)
        add_field_snapshots(out, os.path.join(BUILD, "lib"), 1.0 / bed["tfmFrameRate"], case.cells, resume=resumable)
    except CaseWriteError as e:
        fail(f"making the TFM case in {out}: {e}")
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
