"""A case as the commands use it: loaded from a shipped name or a case file (casefile.py), narrowed
to a width, given its U_mf, and checked against the DEM's rules (ligfoam-dem-check) and the TFM's
drag laws before anything runs."""
import json
import os
import subprocess

from . import casefile
from .console import fail, say
from .paths import DEM_CHECK, ROOT


def case_or_fail(arg):
    """The case of a shipped name or a case file's path (launcher/ligfoam/casefile.py), or every problem."""
    try:
        return casefile.load(arg)
    except casefile.CaseError as e:
        fail(str(e) if "\n" not in str(e) else "the case has problems:\n" + str(e))


def case_label(arg):
    """The name a case's runs are filed under (run/<label>, paper/<label>): the file's name."""
    try:
        return casefile.label(arg)
    except casefile.CaseError as e:
        fail(str(e))


def bed_or_fail(case_arg, width=None):
    """The case of `case_arg` on a bed `width` wide (None: the case's own width)."""
    return casefile.narrowed(case_or_fail(case_arg), width)


def case_where(case_arg):
    """The case file as messages name it: relative to the source tree for a shipped one."""
    path = casefile.resolve(case_arg)
    return os.path.relpath(path, ROOT) if path.startswith(ROOT) else path


def with_velocity(bed, restart):
    """`bed` with its U_mf: the case's, or its drag law's at the packed bed's alpha_s (said so)."""
    report = {}
    if bed["U_mf"] is None:
        with open(os.path.join(os.path.dirname(restart), "packedBed.json")) as f:
            report = json.load(f)
    try:
        bed, how = casefile.with_packed_bed(bed, report)
    except RuntimeError as e:   # ligfoam-umf could not compute it
        fail(f"U_mf of the case: {e}")
    say(f"{how}: superficial velocity {bed['superficialVelocity']:.4g} m/s")
    return bed


HERTZ_KEYS = ("youngsModulus", "poissonRatio", "maxImpactVelocity")


def dem_parameters(bed, *keys):
    """The case's DEM parameters `keys` by their DEM names (the keys of ligfoam-dem-check); with
    the Hertz law also its material and impact speed, with a size distribution its classes."""
    names = {"width": bed["box"][0], "height": bed["box"][1], "thickness": bed["box"][2]}
    out = {}
    hertz = bed["contactModel"] == "hertz"
    for key in keys + (HERTZ_KEYS if hertz else ()):
        if hertz and key in LINEAR_ONLY and bed.get(key) is None:
            continue   # a Hertz file need not give the linear springs; LIGGGHTS' Hertz law does not read them
        out[key] = names.get(key, bed.get(key))
    for k, (d, w) in enumerate(bed.get("sizeClasses") or (), start=1):   # a size distribution
        out[f"sizeClass{k}Diameter"], out[f"sizeClass{k}MassFraction"] = d, w
    return out


def dem_values(bed, *keys):
    """dem_parameters as the programs' `--dem KEY=VALUE` flags."""
    return [flag for key, value in dem_parameters(bed, *keys).items() for flag in ("--dem", f"{key}={value!r}")]


LINEAR_ONLY = ("normalStiffness", "tangentialStiffness")
BED_KEYS = ("width", "height", "thickness", "particleDiameter", "particleDensity", "normalStiffness",
            "tangentialStiffness")
DEM_KEYS = BED_KEYS + ("particleCount", "restitution", "frictionCoefficient", "wallRestitution",
                       "wallFrictionCoefficient", "timeStep", "stepsPerDampingRatio")


def dem_check(bed, case_arg):
    """The DEM's own rules on the case (ligfoam-dem-check: the step against both collision times,
    the box, the CFD step and the snapshot interval in whole DEM steps): (one line per problem,
    the derived contact numbers as a dict, empty if there are problems)."""
    values = [f"contactModel={bed['contactModel']}"] + [v for v in dem_values(bed, *DEM_KEYS) if v != "--dem"]
    r = subprocess.run([DEM_CHECK, "--where", case_where(case_arg), "--cfd-time-step", repr(bed["cfdTimeStep"]),
                        "--snapshot-rate", repr(bed["snapshotRate"]), *values], capture_output=True, text=True)
    problems = [line for line in r.stderr.splitlines() if line.strip()]
    if r.returncode not in (0, 1):
        problems.append(f"{DEM_CHECK} exited {r.returncode}")
    return problems, (json.loads(r.stdout) if r.returncode == 0 else {})


def dem_checked_or_fail(bed, case_arg):
    """The bed, DEM-checked; what the DEM will do beyond the file (a LIGGGHTS override) is said."""
    problems, derived = dem_check(bed, case_arg)
    if problems:
        fail("the case has problems:\n" + "\n".join(problems))
    for note in derived.get("notes", []):
        say(note)
    return bed


# The TFM reruns' drag for the case's law: twoPhaseEulerFoam v1912 has Gidaspow's, and ligfoam's
# Beetstra (foam-side/tfm); it has no Di Felice. The TFM has one solids diameter (d_32), so the
# polydisperse Beetstra law is Beetstra's there (its size correction is 1 at d_i = d_32).
TFM_DRAG = {"Beetstra": "Beetstra", "Gidaspow": "Gidaspow", "BeetstraPolydisperse": "Beetstra"}


def tfm_drag_or_fail(bed, case_arg):
    if bed["dragLaw"] not in TFM_DRAG:
        fail(f"{case_where(case_arg)}: [drag] law = {bed['dragLaw']!r}: the TFM reruns (twoPhaseEulerFoam) have "
             f"no such law, only {', '.join(TFM_DRAG)}; `ligfoam run` takes it, the stages with TFM reruns "
             "(tfm, pipeline, reproduce) do not")
    return bed


def tfm_drag(bed):
    """The TFM's law for the case's coupled-run law (tfm_drag_or_fail has checked there is one)."""
    return TFM_DRAG[bed["dragLaw"]]
