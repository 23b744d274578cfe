#!/usr/bin/python3
"""ligfoam: one command per use of the ligfoam pipeline.

  ligfoam cases                          the Table 2 cases and their derived parameters
  ligfoam check <case>                   validate a case without running; print every problem
  ligfoam pack-bed [--np N] ...          fill and settle the packed bed all cases start from
  ligfoam run <case> [--np N] [--end-time T] [--width W] [--restart FILE] [--resume]
                                         the coupled CFD-DEM run (ligfoamCoupledFoam); --resume
                                         continues it from its last checkpoint
  ligfoam calibrate <particles.h5> [-o DIR] [--from T]   the wall-BC fit (ligfoam-calibrate)
  ligfoam tfm <case> --wall-bc <wallCalibration|jj> [--np N] [--end-time T] [--width W]
                                         a twoPhaseEulerFoam rerun with the calibrated or the
                                         Johnson & Jackson front/rear-wall BC, sampled at 50 Hz
  ligfoam compare --dem F --tfm-new F --tfm-jj F [-o DIR] [...]   figures 4-6 and the report
  ligfoam pipeline <case> [--np N] [--end-time T] [--width W] [--calibrate-from T]
                                         run, calibrate, both TFM reruns, compare
  ligfoam demo                           the pipeline on a reduced bed (0.03 m wide, 13,922
                                         spheres, 0.5 s of case 1; the coupled run on 2 ranks)
  ligfoam reproduce <case> [--coupled-end-time T] [--tfm-end-time T] [--export DIR] ...
                                         the paper's reproduction of a case, resumable and
                                         extendable: the same command continues it

Runs go to run/ (LIGFOAM_RUN_DIR overrides it); nothing tracked is ever edited, and an existing
run directory is never overwritten. Every subcommand has --help.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.environ.get("LIGFOAM_ROOT", "@LIGFOAM_SOURCE_DIR@")
BUILD = os.environ.get("LIGFOAM_BUILD_DIR", "@LIGFOAM_BINARY_DIR@")
RUN = os.environ.get("LIGFOAM_RUN_DIR", os.path.join(ROOT, "run"))
SOLVER = os.path.join(BUILD, "foam-side", "solvers", "ligfoamCoupledFoam")
CALIBRATE = os.path.join(BUILD, "analysis", "ligfoam-calibrate")
COMPARE = os.path.join(BUILD, "analysis", "ligfoam-compare")
PACK_BED = os.path.join(BUILD, "dem-side", "ligfoam-pack-bed")
DEM_CHECK = os.path.join(BUILD, "dem-side", "ligfoam-dem-check")
FULL_BED_WIDTH = 0.15  # the paper's (cases/case1.toml), where the packed bed is run/packedBed
# The demo: case 1 on a bed 1/5 as wide (same thickness, particles and packing), 0.5 s.
DEMO = {"case": "case1", "width": 0.03, "endTime": 0.5, "calibrateFrom": 0.2, "np": 2}
sys.path.insert(0, os.path.join(ROOT, "launcher"))
import casefile  # noqa: E402  (launcher/*.py, beside this file in the source tree)
import reproduce  # noqa: E402


def in_range(lo, hi, unit="", kind=float, closed_low=False, allowed=None):
    """An argparse type: a number in (lo, hi] ([lo, hi] with closed_low), else a usage error that
    says what was given and what is allowed, before anything runs."""
    allowed = allowed or f"in {'[' if closed_low else '('}{lo:g}, {hi:g}]{' ' + unit if unit else ''}"

    def parse(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if kind is int else 'a number'}")
        if not ((lo <= v if closed_low else lo < v) and v <= hi):
            raise argparse.ArgumentTypeError(f"{text}: must be {allowed}")
        return v
    return parse


WIDTH = in_range(0.0, 1.0, "m")             # bed width
END_TIME = in_range(0.0, 1e4, "s")           # simulated end times
START = in_range(0.0, 1e4, "s", closed_low=True)
RANKS = in_range(1, 1 << 20, kind=int, closed_low=True, allowed="at least 1")
FRAMES = in_range(1, 1 << 30, kind=int, closed_low=True, allowed="at least 1")


def fail(msg):
    sys.exit(f"ligfoam: {msg}")


def say(msg):
    print(f"[ligfoam] {msg}", flush=True)


def mpi_env():
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return env


def case_or_fail(arg):
    """The case of a shipped name or a case file's path (launcher/casefile.py), or every problem."""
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


def fresh_dir(path):
    if os.path.exists(path):
        fail(f"{path} exists already; ligfoam never overwrites a run (remove it or choose another)")
    return path


def run_checked(cmd, label, cwd=None):
    r = subprocess.run(cmd, cwd=cwd, env=mpi_env(), capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-3000:] + r.stderr[-3000:])
        fail(f"{label}: {' '.join(cmd)} failed (exit {r.returncode})")
    return r.stdout


def progress_run(cmd, cwd, log_name, end_time, label, pass_fds=(), eta_after=0.0, on_progress=None):
    """Run `cmd` in `cwd` with its output in `log_name`; print the simulated time, the wall
    seconds per simulated second and an ETA from its 'Time = ' lines every 10 s (and, with
    `eta_after`, the wall seconds of what follows it, the ETA of the whole job). `on_progress`
    is called with the simulated time and the wall seconds so far at each print."""
    start = time.time()
    last = 0.0
    sim = 0.0
    sim0 = 0.0  # where the run starts: 0, or its checkpoint when resumed
    with open(os.path.join(cwd, log_name), "w") as log:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env=mpi_env(), pass_fds=pass_fds)
        for line in proc.stdout:
            log.write(line)
            if line.startswith("Resuming from the checkpoint at t = "):
                sim0 = sim = float(line.split()[-1])
            if not line.startswith("Time = "):
                continue
            try:
                sim = float(line.split()[2])
            except (IndexError, ValueError):
                continue
            now = time.time()
            if now - last > 10 and sim > sim0:
                ratio = (now - start) / (sim - sim0)
                eta = ratio * max(end_time - sim, 0.0)
                say(f"{label}: t = {sim:.3f} of {end_time:g} s, {ratio:.0f} wall-s per simulated s, "
                    f"ETA {eta:.0f} s" + (f" (all stages {(eta + eta_after) / 3600:.1f} h)" if eta_after else ""))
                last = now
                if on_progress:
                    on_progress(sim, now - start)
        rc = proc.wait()
    wall = time.time() - start
    if rc != 0:
        fail(f"{label}: {' '.join(cmd)} failed (exit {rc}); see {os.path.join(cwd, log_name)}")
    say(f"{label}: {sim - sim0:g} s simulated (to t = {sim:g} s) in {wall:.0f} s wall")
    return wall


def start_logged(cmd, cwd, log_name, pass_fds=()):
    """Start `cmd` in `cwd` with its output in `log_name`; the caller waits for it."""
    with open(os.path.join(cwd, log_name), "w") as log:
        return subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT, env=mpi_env(), pass_fds=pass_fds)


def last_in_log(path, pattern):
    """The number of the last line of an OpenFOAM log that matches `pattern` (one group), in
    its last 64 kB; None if there is none."""
    try:
        with open(path, "rb") as f:
            f.seek(max(0, os.path.getsize(path) - 65536))
            tail = f.read().decode(errors="replace")
    except OSError:
        return None
    found = re.findall(pattern, tail, re.M)
    try:
        return float(found[-1]) if found else None
    except ValueError:
        return None


def last_time_in_log(path):
    """The simulated time of the last 'Time = ' line (None before the first)."""
    return last_in_log(path, r"^Time = (\S+)")


def cpu_seconds_in_log(path):
    """The master's CPU seconds of the last 'ExecutionTime = ' line: unlike the wall clock, it
    leaves out time the process was stopped or waiting for a core."""
    return last_in_log(path, r"^ExecutionTime = (\S+) s")


def set_end_time(case_dir, end_time):
    path = os.path.join(case_dir, "system", "controlDict")
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"^(endTime\s+)[^;]+;", lambda m: m.group(1) + repr(end_time) + ";", text, flags=re.M)
    if n != 1:
        fail(f"{path}: expected one endTime entry, found {n}")
    with open(path, "w") as f:
        f.write(text)


def end_time_of(case_dir):
    with open(os.path.join(case_dir, "system", "controlDict")) as f:
        m = re.search(r"^endTime\s+([^;]+);", f.read(), re.M)
    return float(m.group(1)) if m else 0.0


# ---- the steps --------------------------------------------------------------------------------

HERTZ_KEYS = ("youngsModulus", "poissonRatio", "maxImpactVelocity")


def dem_values(bed, *keys):
    """`--dem KEY=VALUE` pairs of the case's DEM parameters (the keys of ligfoam-dem-check); with
    the Hertz law also its material and impact speed."""
    names = {"width": bed["box"][0], "height": bed["box"][1], "thickness": bed["box"][2]}
    out = []
    for key in keys + (HERTZ_KEYS if bed["contactModel"] == "hertz" else ()):
        out += ["--dem", f"{key}={names.get(key, bed.get(key))!r}"]
    return out


BED_KEYS = ("width", "height", "thickness", "particleDiameter", "particleDensity", "normalStiffness",
            "tangentialStiffness")


def pack_bed(out, np_, bed, packed_for, extra=()):
    """Pack `bed` (a case, narrowed to its width) into <out>.partial and rename it to <out> once
    complete: a failed or interrupted packing never leaves something that looks like a packed bed
    (its .partial folder, with the logs, is replaced by the next attempt). packedBed.json records
    `packed_for`, the case file it was packed for."""
    partial = out + ".partial"
    if os.path.exists(partial):
        say(f"removing {partial}, left by an earlier packing that did not finish")
        shutil.rmtree(partial)
    cmd = ["mpirun", "-np", str(np_), PACK_BED, "-o", partial, "--particles", str(bed["particleCount"]),
           "--contact-model", bed["contactModel"], *dem_values(bed, *BED_KEYS), *extra]
    W, H, Z = bed["box"]
    say(f"packing {bed['particleCount']} spheres of {bed['particleDiameter'] * 1e3:g} mm into a {W:g} x {H:g} x {Z:g} m "
        f"bed ({np_} ranks)")
    rc = subprocess.call(cmd, env=mpi_env())
    if rc != 0:
        fail(f"packing the bed failed (exit {rc}); logs in {partial}")
    report = os.path.join(partial, "packedBed.json")
    with open(report) as f:
        packed = json.load(f)
    packed["packedFor"] = packed_for
    with open(report, "w") as f:
        json.dump(packed, f, indent=2)
        f.write("\n")
    os.rename(partial, out)
    return os.path.join(out, "packedBed.restart")


def solver_command(np_, *extra):
    if np_ == 1:
        return [SOLVER, *extra]
    return ["mpirun", "-np", str(np_), SOLVER, "-parallel", *extra]


def make_coupled_case(bed, out, end_time, restart, np_=1):
    """The coupled case of `bed` (a case narrowed to its width, its U_mf known) in `out`, meshed
    (and decomposed for np_ > 1)."""
    W, H, Z = bed["box"]
    make = [sys.executable, os.path.join(ROOT, "cases", "coupled", "make_case.py"), "bed", out,
            "--restart", os.path.abspath(restart), "--velocity", repr(bed["superficialVelocity"]), "--binary",
            "--np", str(np_), "--width", repr(W), "--height", repr(H), "--thickness", repr(Z),
            "--cell-size", repr(bed["cellSize"]), "--delta-t", repr(bed["cfdTimeStep"]),
            "--snapshot-rate", repr(bed["snapshotRate"]),
            "--gas-density", repr(bed["gasDensity"]), "--gas-viscosity", repr(bed["gasViscosity"]),
            "--drag-model", bed["dragLaw"], "--contact-model", bed["contactModel"],
            *dem_values(bed, "particleDiameter", "particleDensity", "normalStiffness", "tangentialStiffness",
                        "restitution", "frictionCoefficient", "wallRestitution", "wallFrictionCoefficient",
                        "timeStep")]
    if end_time:
        make += ["--end-time", repr(end_time)]
    run_checked(make, "making the coupled case")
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


def first_frame_at(snapshots, t):
    import h5py  # Debian's python3-h5py; here only, so that the other commands start without it
    with h5py.File(snapshots, "r") as f:
        times = f["frames/time"][:]
    for i, ti in enumerate(times):
        if ti >= t - 1e-9:
            return i
    fail(f"{snapshots}: no frame at or after t = {t} s")


def calibrate(snapshots, out, flags, first_time=None):
    cmd = [CALIBRATE, snapshots, "-o", out, *flags]
    if first_time:
        cmd += ["--first-frame", str(first_frame_at(snapshots, first_time))]
    output = run_checked(cmd, "calibration").strip()
    say("calibration: " + (output.splitlines()[-1] if output else f"written to {out}"))
    return os.path.join(out, "wallCalibration")


def tool_flags(bed, case_arg, tool):
    """ligfoam-calibrate's ("calibration") or ligfoam-compare's ("compare") flags for a case: what
    follows from the bed (cell, diameter, restitution, TFM closures), then its case file's own
    [calibration] or [compare] keys, which win."""
    if tool == "calibration":
        flags = {"--cell-size": bed["cellSize"], "--particle-diameter": bed["particleDiameter"],
                 "--restitution": bed["restitution"], "--specularity": bed["specularity"],
                 "--alpha-max": bed["alphaMax"], "--alpha-min-friction": bed["alphaMinFriction"]}
    else:
        flags = {"--cell-size": bed["cellSize"]}
    own = casefile.tool_options(case_arg, tool) if case_arg else []
    flags.update(zip(own[::2], own[1::2]))
    return [str(x) if isinstance(x, str) else repr(x) for kv in flags.items() for x in kv]


# The TFM reruns' drag for the case's law: twoPhaseEulerFoam v1912 has Gidaspow's, and ligfoam's
# Beetstra (foam-side/tfm); it has no Di Felice.
TFM_DRAG = ("Beetstra", "Gidaspow")


def tfm_drag_or_fail(bed, case_arg):
    if bed["dragLaw"] not in TFM_DRAG:
        fail(f"{case_where(case_arg)}: [drag] law = {bed['dragLaw']!r}: the TFM reruns (twoPhaseEulerFoam) have "
             f"no such law, only {' and '.join(TFM_DRAG)}; `ligfoam run` takes it, the stages with TFM reruns "
             "(tfm, pipeline, reproduce) do not")
    return bed


def tfm_cells(bed):
    return "x".join(str(round(length / bed["cellSize"])) for length in bed["box"])


def tfm_case(bed, out, wall_bc, end_time, np_, write_interval=None, purge_write=None, resumable=False):
    """Make the TFM rerun of `bed` (a case narrowed to its width, its U_mf known) in `out`: its
    box and mesh, particles, gas, velocity, contact and closures, and an initial bed at the case's
    alpha_s holding the DEM's solids volume. Returns its solver command. `resumable`: it restarts
    from its newest time directory, and its field snapshots continue their file."""
    W, H, Z = bed["box"]
    solids = bed["particleCount"] * math.pi / 6.0 * bed["particleDiameter"] ** 3
    a0 = bed["tfmInitialSolidsFraction"]
    make = [sys.executable, os.path.join(ROOT, "cases", "tfm", "make_case.py"), "--out", out,
            "--lib-dir", os.path.join(BUILD, "lib"), "--np", str(np_), "--prepare",
            "--width", repr(W), "--height", repr(H), "--thickness", repr(Z), "--cells", tfm_cells(bed),
            "--diameter", repr(bed["particleDiameter"]), "--particle-density", repr(bed["particleDensity"]),
            "--gas-density", repr(bed["gasDensity"]), "--gas-viscosity", repr(bed["gasViscosity"]),
            "--bed-height", repr(solids / (a0 * W * Z)), "--initial-solids-fraction", repr(a0),
            "--velocity", repr(bed["superficialVelocity"]), "--restitution", repr(bed["restitution"]),
            "--wall-restitution", repr(bed["wallRestitution"]), "--friction-angle", repr(bed["frictionAngleDeg"]),
            "--specularity", repr(bed["specularity"]), "--alpha-max", repr(bed["alphaMax"]),
            "--alpha-min-friction", repr(bed["alphaMinFriction"]), "--drag", bed["dragLaw"]]
    if write_interval is not None:
        make += ["--write-interval", repr(write_interval)]
    if purge_write is not None:
        make += ["--purge-write", str(purge_write)]
    if resumable:
        make += ["--start-from-latest"]
    if wall_bc == "jj":
        make += ["--variant", "JJ"]
    else:
        if not os.path.isfile(wall_bc):
            fail(f"--wall-bc {wall_bc!r}: no such calibration file (give the wallCalibration include "
                 "file written by ligfoam calibrate, or 'jj')")
        with open(wall_bc, errors="replace") as f:
            text = f.read()
        missing = [k for k in ("A", "B", "Z") if not re.search(rf"^{k}\s+[-+0-9.eE]+\s*;", text, re.M)]
        if missing:
            fail(f"--wall-bc {wall_bc}: no numeric {', '.join(missing)} entr{'y' if len(missing) == 1 else 'ies'} "
                 "(a wallCalibration file of ligfoam calibrate holds 'A <number>;', 'B <number>;' and "
                 "'Z <number>;' lines)")
        make += ["--variant", "newBC", "--calibration", wall_bc]
    if end_time:
        make += ["--end-time", repr(end_time)]
    run_checked(make, "making the TFM case")
    run_checked([sys.executable, os.path.join(ROOT, "cases", "tfm", "add_field_snapshots.py"), "--case", out,
                 "--lib-dir", os.path.join(BUILD, "lib"), "--cells", tfm_cells(bed),
                 "--interval", repr(1.0 / bed["snapshotRate"]), *(["--resume"] if resumable else [])],
                "adding the field snapshots")
    solver = ["twoPhaseEulerFoam"] if np_ == 1 else ["mpirun", "-np", str(np_), "twoPhaseEulerFoam", "-parallel"]
    return solver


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


def compare(dem, tfm_new, tfm_jj, out, windows=None, extra=()):
    cmd = [COMPARE, "-o", out]
    for flag, path in (("--dem", dem), ("--tfm-new", tfm_new), ("--tfm-jj", tfm_jj)):
        if path:
            cmd += [flag, path]
    if windows:
        cmd += ["--field-window", *map(repr, windows), "--bubble-window", *map(repr, windows)]
    run_checked([*cmd, *extra], "comparison")
    say(f"comparison: report {os.path.join(out, 'report.md')}")
    return os.path.join(out, "report.md")


def pipeline(name, bed, top, end_time, restart, calibrate_from, np_=1, case_arg=None):
    """The stages in a row for `bed` (a case narrowed to its width, its U_mf known); `case_arg` (a
    name or a case file) gives the calibration's and the comparison's options of its case file."""
    os.makedirs(top, exist_ok=True)
    t0 = time.time()
    snapshots = coupled_run(name, bed, fresh_dir(os.path.join(top, "coupled")), end_time, restart, np_)
    wall_bc = calibrate(snapshots, fresh_dir(os.path.join(top, "calibration")),
                        tool_flags(bed, case_arg or name, "calibration"), calibrate_from)
    fields = tfm_runs(bed, [(fresh_dir(os.path.join(top, "tfm-newBC")), wall_bc),
                            (fresh_dir(os.path.join(top, "tfm-JJ")), "jj")], end_time)
    window = (calibrate_from, end_time) if calibrate_from and end_time else None
    report = compare(snapshots, fields[0], fields[1], fresh_dir(os.path.join(top, "compare")), window,
                     tool_flags(bed, case_arg or name, "compare"))
    say(f"pipeline of {name} done in {time.time() - t0:.0f} s: {report}")
    return report


# ---- the subcommands --------------------------------------------------------------------------

def bed_or_fail(case_arg, width=None):
    """The case of `case_arg` on a bed `width` wide (None: the case's own width)."""
    return casefile.narrowed(case_or_fail(case_arg), width)


def with_velocity(bed, restart):
    """`bed` with its U_mf: the case's, or its drag law's at the packed bed's alpha_s (said so)."""
    report = {}
    if bed["U_mf"] is None:
        with open(os.path.join(os.path.dirname(restart), "packedBed.json")) as f:
            report = json.load(f)
    bed, how = casefile.with_packed_bed(bed, report)
    say(f"{how}: superficial velocity {bed['superficialVelocity']:.4g} m/s")
    return bed


def cmd_cases(args):
    print(f"{'case':8} {'U/Umf':>6} {'U [m/s]':>8} {'e':>5} {'angle':>6} {'mu':>6} {'DEM dt [s]':>10}  bed")
    for name in casefile.shipped_names():
        c = case_or_fail(name)
        ratio = f"{c['U_over_Umf']:6.2f}" if c["U_over_Umf"] is not None else f"{'?':>6}"
        speed = f"{c['superficialVelocity']:8.3f}" if c["superficialVelocity"] is not None else f"{'?':>8}"
        print(f"{name:8} {ratio} {speed} {c['restitution']:5.2f} {c['frictionAngleDeg']:6.2f} "
              f"{c['frictionCoefficient']:6.3f} {c['timeStep']:10.1e}  {c['box'][0]:g} x {c['box'][1]:g} x "
              f"{c['box'][2]:g} m, {c['particleCount']} x {c['particleDiameter'] * 1e3:g} mm")


DEM_KEYS = BED_KEYS + ("particleCount", "restitution", "frictionCoefficient", "wallRestitution",
                       "wallFrictionCoefficient", "timeStep")


def case_where(case_arg):
    """The case file as messages name it: relative to the source tree for a shipped one."""
    path = casefile.resolve(case_arg)
    return os.path.relpath(path, ROOT) if path.startswith(ROOT) else path


def dem_problems(bed, case_arg):
    """The DEM's own rules on the case (ligfoam-dem-check: the step against both collision times,
    the box, the CFD step and the snapshot interval in whole DEM steps), one line per problem."""
    values = [f"contactModel={bed['contactModel']}"] + [v for v in dem_values(bed, *DEM_KEYS) if v != "--dem"]
    r = subprocess.run([DEM_CHECK, "--where", case_where(case_arg), "--cfd-time-step", repr(bed["cfdTimeStep"]),
                        "--snapshot-rate", repr(bed["snapshotRate"]), *values], capture_output=True, text=True)
    problems = [line for line in r.stderr.splitlines() if line.strip()]
    if r.returncode not in (0, 1):
        problems.append(f"{DEM_CHECK} exited {r.returncode}")
    return problems


def dem_checked_or_fail(bed, case_arg):
    problems = dem_problems(bed, case_arg)
    if problems:
        fail("the case has problems:\n" + "\n".join(problems))
    return bed


def cmd_check(args):
    bed = bed_or_fail(args.case, args.width)
    problems = dem_problems(bed, args.case)
    restart = default_restart(args.case, args.width)
    missing = missing_packed_bed(restart, args.case, args.width)
    if missing:
        problems.append(missing)
    else:
        problems += packed_bed_problems(restart, bed)
    if not missing and not problems:
        problems += solver_check(with_velocity(bed, restart), restart)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        sys.exit(1)
    print(f"ligfoam check {args.case}: no problems")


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


def cmd_pack_bed(args, extra):
    out = args.output or os.path.dirname(default_restart(args.case, args.width))
    bed = dem_checked_or_fail(bed_or_fail(args.case, args.width), args.case)
    pack_bed(fresh_dir(out), args.np, bed, casefile.resolve(args.case), extra)


def missing_packed_bed(restart, case_arg, width):
    """The message for a packed bed that is not there (None when it is), with the command that makes it."""
    if os.path.isfile(restart):
        return None
    make = "ligfoam pack-bed" + ("" if case_arg == "case1" else f" {case_arg}") + (f" --width {width:g}" if width else "")
    if os.path.dirname(restart) != os.path.dirname(default_restart(case_arg, width)):
        make += f" --output {os.path.dirname(restart)}"
    return f"no packed bed {restart}: make it with {make}"


def packed_bed_record(bed):
    """What packedBed.json records of a bed (ligfoam-pack-bed's keys)."""
    record = {"particles": bed["particleCount"], "particleDiameter_m": bed["particleDiameter"],
              "particleDensity_kg_per_m3": bed["particleDensity"], "box_m": list(bed["box"]),
              "contactModel": bed["contactModel"]}
    if bed["contactModel"] == "hertz":
        record.update(youngsModulus_Pa=bed["youngsModulus"], poissonRatio=bed["poissonRatio"])
    else:
        record.update(normalStiffness_N_per_m=bed["normalStiffness"], tangentialStiffness_N_per_m=bed["tangentialStiffness"])
    return record


def same_values(have, want):
    if isinstance(want, str) or isinstance(have, str):
        return have == want
    have, want = (x if isinstance(x, list) else [x] for x in (have, want))
    return len(have) == len(want) and all(abs(a - b) <= 1e-9 * max(1.0, abs(b)) for a, b in zip(have, want))


def packed_bed_problems(restart, bed):
    """What differs between the packed bed at `restart` (its packedBed.json) and `bed`: the
    particle count, and, where the packing recorded them, the particle diameter and density, the
    box and the stiffnesses. Each names both values."""
    report = os.path.join(os.path.dirname(restart), "packedBed.json")
    if not os.path.isfile(report):
        return [f"{restart}: no packedBed.json beside it (ligfoam pack-bed writes one): what bed is it?"]
    with open(report) as f:
        packed = json.load(f)
    problems = []
    for key, want in packed_bed_record(bed).items():
        if key not in packed and key != "particles":
            continue  # packed before the bed's provenance was recorded: the count still is
        if not same_values(packed.get(key), want):
            problems.append(f"{report}: {key} = {packed.get(key)}, but this case's bed needs {want}")
    return problems


def default_restart(case_arg, width=None):
    """run/packedBed for the paper's bed (cases/case1.toml; packedBed-w<W> at another width), else
    run/packedBed-<case>[-w<W>]: every case on the paper's bed shares one packing."""
    bed = bed_or_fail(case_arg, width)
    paper = casefile.narrowed(case_or_fail("case1"), bed["box"][0])
    W = bed["box"][0]
    if packed_bed_record(bed) == packed_bed_record(paper):
        name = "packedBed" if W == FULL_BED_WIDTH else f"packedBed-w{W:g}"
    else:
        name = f"packedBed-{case_label(case_arg)}" + (f"-w{width:g}" if width else "")
    return os.path.join(RUN, name, "packedBed.restart")


def packed_bed_or_fail(args):
    """The packed bed a run of args.case starts from, checked against the case's bed."""
    bed = dem_checked_or_fail(bed_or_fail(args.case, args.width), args.case)
    restart = args.restart or default_restart(args.case, args.width)
    missing = missing_packed_bed(restart, args.case, args.width)
    if missing:
        fail(missing)
    problems = packed_bed_problems(restart, bed)
    if problems:
        fail("the packed bed is not this run's:\n" + "\n".join(problems))
    return with_velocity(bed, restart), restart


def cmd_run(args):
    name = case_label(args.case)
    if args.resume:
        out = args.out or os.path.join(RUN, name)
        if not os.path.isdir(out):
            fail(f"--resume: no run directory {out} (--out names it)")
        resume_run(name, out, args.np, args.end_time)
        return
    bed, restart = packed_bed_or_fail(args)
    out = fresh_dir(args.out or os.path.join(RUN, name))
    coupled_run(name, bed, out, args.end_time, restart, args.np or 1)


def cmd_calibrate(args, extra):
    calibrate(args.snapshots, args.output, ["--restitution", repr(args.restitution), *extra], args.first_time)


def cmd_tfm(args):
    name = case_label(args.case)
    bed = tfm_drag_or_fail(bed_or_fail(args.case, args.width), args.case)
    if bed["U_mf"] is None:
        restart = default_restart(args.case, args.width)
        missing = missing_packed_bed(restart, args.case, args.width)
        if missing:
            fail(f"{args.case} gives no U_mf: it is computed at the packed bed's alpha_s, and there is {missing[3:]}")
        bed = with_velocity(bed, restart)
    out = fresh_dir(args.out or os.path.join(RUN, f"{name}-tfm-{'JJ' if args.wall_bc == 'jj' else 'newBC'}"))
    solver = tfm_case(bed, out, args.wall_bc, args.end_time, args.np)
    if args.dry_run:
        say(f"{name} TFM: case made in {out}; run it with: cd {out} && {' '.join(solver)}")
        return
    progress_run(solver, out, "log.twoPhaseEulerFoam", end_time_of(out), f"{name} TFM")


def cmd_compare(args, extra):
    compare(args.dem, args.tfm_new, args.tfm_jj, args.output, None, extra)


def cmd_pipeline(args):
    name = case_label(args.case)
    tfm_drag_or_fail(bed_or_fail(args.case, args.width), args.case)
    bed, restart = packed_bed_or_fail(args)
    pipeline(name, bed, fresh_dir(args.out or os.path.join(RUN, f"{name}-pipeline")),
             args.end_time, restart, args.calibrate_from, args.np or 1, args.case)


def cmd_demo(args):
    top = fresh_dir(args.out or os.path.join(RUN, time.strftime("demo-%Y%m%d-%H%M%S")))
    t0 = time.time()
    os.makedirs(top)
    bed = bed_or_fail(DEMO["case"], DEMO["width"])
    restart = default_restart(DEMO["case"], DEMO["width"])
    if os.path.isfile(restart):
        say(f"reusing the demo's packed bed {restart}")
    else:
        pack_bed(os.path.dirname(restart), 2, bed, casefile.resolve(DEMO["case"]))
    report = pipeline(DEMO["case"], with_velocity(bed, restart), top, DEMO["endTime"], restart,
                      DEMO["calibrateFrom"], DEMO["np"])
    say(f"demo done in {time.time() - t0:.0f} s; open {report} (figures beside it)")


def main():
    ap = argparse.ArgumentParser(prog="ligfoam", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("cases", help="list the Table 2 cases with derived parameters").set_defaults(func=cmd_cases)
    p = sub.add_parser("check", help="validate a case without running (DEM parameters, DEM/CFD/snapshot "
                                     "steps, the packed bed, then the generated case read by the solver "
                                     "with -check-only); print every problem")
    p.add_argument("case")
    p.add_argument("--width", type=WIDTH, help="bed width [m] of the run to check (default: the case's)")
    p.set_defaults(func=cmd_check)
    p = sub.add_parser("pack-bed", help="fill and settle the packed bed (further options go to "
                                        "ligfoam-pack-bed, see its --help)")
    p.add_argument("case", nargs="?", default="case1", help="the case whose bed it is (default case1: the "
                   "paper's bed, which every shipped case shares)")
    p.add_argument("--np", type=RANKS, default=2, help="MPI ranks (default 2)")
    p.add_argument("--width", type=WIDTH, help="bed width [m]; the particle count scales with it (default: "
                   "the case's)")
    p.add_argument("--output", help="output directory (new; default run/packedBed for the paper's bed, "
                   "run/packedBed-w<W> at another width, run/packedBed-<case> for another bed: where run "
                   "and pipeline look for it)")
    p.set_defaults(func=cmd_pack_bed, passes_extra=True)
    for name, text in (("run", "the coupled CFD-DEM run of a case"),
                       ("pipeline", "run, calibrate, both TFM reruns and compare for a case")):
        p = sub.add_parser(name, help=text)
        p.add_argument("case", help="a shipped case (ligfoam cases lists them) or the path of a .toml case file")
        p.add_argument("--end-time", type=END_TIME, help="simulated time [s] (default: the template's)")
        p.add_argument("--width", type=WIDTH, help="bed width [m] (default: the case's); the particle count "
                       "scales with it")
        p.add_argument("--restart", help="packed bed (default run/packedBed/packedBed.restart)")
        p.add_argument("--out", help="run directory (new)")
        p.add_argument("--np", type=RANKS, help="MPI ranks of the coupled run (default 1): decomposePar, then "
                       "mpirun -np N ligfoamCoupledFoam -parallel")
        if name == "pipeline":
            p.add_argument("--calibrate-from", type=START, help="start of the calibration and averaging window [s]")
            p.set_defaults(func=cmd_pipeline)
        else:
            p.set_defaults(func=cmd_run)
            p.add_argument("--resume", action="store_true", help="continue the run in --out (default "
                           "run/<case>) from its last checkpoint (one per 0.1 s in the bed template), e.g. after a crash")
    p = sub.add_parser("calibrate", help="the wall-BC fit of particle snapshots (further options go to "
                                         "ligfoam-calibrate, see its --help)")
    p.add_argument("snapshots")
    p.add_argument("-o", "--output", default=".", help="output directory")
    p.add_argument("--restitution", type=in_range(0.0, 1.0), default=0.9, help="e of the case, for the JJ curve")
    p.add_argument("--from", dest="first_time", type=START, help="first snapshot time used [s]")
    p.set_defaults(func=cmd_calibrate, passes_extra=True)
    p = sub.add_parser("tfm", help="twoPhaseEulerFoam rerun with the new or the JJ front/rear-wall BC")
    p.add_argument("case")
    p.add_argument("--wall-bc", required=True, help="wallCalibration include file (new BC) or 'jj'")
    p.add_argument("--np", type=RANKS, default=1)
    p.add_argument("--end-time", type=END_TIME)
    p.add_argument("--width", type=WIDTH, help="bed width [m] (default: the case's)")
    p.add_argument("--out", help="run directory (default run/<case>-tfm-<bc>)")
    p.add_argument("--dry-run", action="store_true", help="make the case (meshed, initialised) without running it")
    p.set_defaults(func=cmd_tfm)
    p = sub.add_parser("compare", help="DEM vs TFM metrics, figures 4-6 and report (further options go to "
                                       "ligfoam-compare, see its --help)")
    p.add_argument("--dem")
    p.add_argument("--tfm-new")
    p.add_argument("--tfm-jj")
    p.add_argument("-o", "--output", default=".", help="output directory")
    p.set_defaults(func=cmd_compare, passes_extra=True)
    p = sub.add_parser("reproduce", help="the paper's reproduction of a case, from the packed bed to figures "
                                         "4-6; the same command continues it")
    reproduce.add_arguments(p, sys.modules[__name__])
    p.set_defaults(func=lambda a: reproduce.main(sys.modules[__name__], a))
    p = sub.add_parser("demo", help="the whole pipeline on a reduced bed (0.03 m wide, 0.5 s of case 1)")
    p.add_argument("--out", help="demo directory (new; default run/demo-<date>-<time>)")
    p.set_defaults(func=cmd_demo)
    # pack-bed, calibrate and compare pass the options they do not know on to their program
    args, extra = ap.parse_known_args()
    if getattr(args, "passes_extra", False):
        args.func(args, extra)
    elif extra:
        ap.error(f"unrecognized arguments: {' '.join(extra)}")
    else:
        args.func(args)


if __name__ == "__main__":
    main()
