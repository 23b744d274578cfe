"""The coupled CFD-DEM run (ligfoamCoupledFoam): its case (coupled_writer.py), a run, a
resume from its last checkpoint, and the solver's own check of a case (-check-only)."""
import json
import os
import subprocess
import tempfile

from .cases import dem_parameters
from .coupled_writer import CaseWriteError, CoupledCase, write
from .console import end_time_of, fail, mpi_env, progress_run, run_checked, say, set_end_time
from .paths import SOLVER


def solver_command(np_, *extra):
    if np_ == 1:
        return [SOLVER, *extra]
    return ["mpirun", "-np", str(np_), SOLVER, "-parallel", *extra]


def make_coupled_case(bed, out, end_time, restart, np_=1):
    """The coupled case of `bed` (a case narrowed to its width, its U_mf known) in `out`, meshed
    (and decomposed for np_ > 1)."""
    W, H, Z = bed["box"]
    case = CoupledCase(
        "bed", restart=os.path.abspath(restart), velocity=bed["superficialVelocity"], binary=True, np=np_,
        width=W, height=H, thickness=Z, cell_size=bed["cellSize"], delta_t=bed["cfdTimeStep"],
        snapshot_rate=bed["snapshotRate"], gas_density=bed["gasDensity"], gas_viscosity=bed["gasViscosity"],
        drag_model=bed["dragLaw"], contact_model=bed["contactModel"], end_time=end_time or None,
        dem=dem_parameters(bed, "particleDiameter", "particleDensity", "normalStiffness", "tangentialStiffness",
                           "restitution", "frictionCoefficient", "wallRestitution", "wallFrictionCoefficient",
                           "timeStep", "stepsPerDampingRatio"))
    try:
        write(case, out)
    except CaseWriteError as e:
        fail(f"making the coupled case in {out}: {e}")
    run_checked(["blockMesh"], "blockMesh", cwd=out)
    if np_ > 1:
        run_checked(["decomposePar"], "decomposePar", cwd=out)


def coupled_run(name, bed, out, end_time, restart, np_=1):
    make_coupled_case(bed, out, end_time, restart, np_)
    progress_run(solver_command(np_), out, "log.ligfoamCoupledFoam", end_time_of(out), f"{name} CFD-DEM")
    return os.path.join(out, "particles.h5")


def resume_run(name, out, np_, end_time=None):
    """Continue the coupled run in `out` from its last complete checkpoint (ligfoamCoupledFoam
    -resume), with the rank count it was written by, to `end_time` if given (a later end time
    extends a finished run). Each attempt logs to a new file."""
    manifest = os.path.join(out, "checkpoint", "latest.json")
    if not os.path.isfile(manifest):
        fail(f"{out}: no checkpoint ({manifest}); a run takes one at field writes (one per "
             "checkpointInterval of constant/couplingProperties: 0.1 s in the bed template), so this one "
             "stopped before its first; start it again without --resume")
    with open(manifest) as f:
        c = json.load(f)
    if np_ is not None and np_ != c["nProcs"]:
        fail(f"{out}: its checkpoint at t = {c['timeName']} s was written by {c['nProcs']} ranks; "
             f"--np {np_} cannot continue it (leave --np out, or use --np {c['nProcs']})")
    if end_time is not None:
        if end_time <= float(c["time"]) + 1e-9:
            fail(f"--end-time {end_time:g}: the run's last checkpoint is at t = {c['timeName']} s; give a later "
                 "end time to extend it")
        if abs(end_time - end_time_of(out)) > 1e-9:
            say(f"{name}: end time {end_time_of(out):g} -> {end_time:g} s")
            set_end_time(out, end_time)
    elif float(c["time"]) >= end_time_of(out) - 1e-9:
        fail(f"{out}: the run has reached its end time, t = {c['timeName']} s; give --end-time to extend it")
    n = 2
    while os.path.exists(os.path.join(out, f"log.ligfoamCoupledFoam.{n}")):
        n += 1
    say(f"{name}: resuming from t = {c['timeName']} s on {c['nProcs']} rank(s)")
    progress_run(solver_command(c["nProcs"], "-resume"), out, f"log.ligfoamCoupledFoam.{n}", end_time_of(out),
                 f"{name} CFD-DEM")
    return os.path.join(out, "particles.h5")


def solver_check(bed, restart):
    """The case as `ligfoam run` would write it, read and checked by the solver itself
    (ligfoamCoupledFoam -check-only: dictionaries, fields, mesh, steps) in a scratch directory."""
    if not os.path.isfile(SOLVER):
        say(f"{SOLVER} is not built (a build without OpenFOAM or LIGGGHTS): the case's dictionaries "
            "are not checked")
        return []
    with tempfile.TemporaryDirectory(prefix="ligfoam-check-") as tmp:
        out = os.path.join(tmp, "case")
        make_coupled_case(bed, out, None, restart)
        r = subprocess.run([SOLVER, "-check-only"], cwd=out, env=mpi_env(), capture_output=True, text=True)
    if r.returncode == 0:
        return []
    # OpenFOAM's FatalError text: the lines between "FOAM FATAL" and "From" / "FOAM exiting"
    text = r.stdout + r.stderr
    lines, inside = [], False
    for line in text.splitlines():
        if "FOAM FATAL" in line:
            inside = True
            continue
        if inside and (line.strip().startswith("From ") or "FOAM exiting" in line):
            break
        if inside and line.strip():
            lines.append("ligfoamCoupledFoam -check-only: " + line.strip())
    return lines or [f"ligfoamCoupledFoam -check-only failed (exit {r.returncode}):\n{text[-2000:]}"]
