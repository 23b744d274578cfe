"""The `ligfoam` command line: one subcommand per use of the pipeline (USAGE below), each a
function of its parsed arguments."""
import argparse
import os
import sys

from . import casefile, reproduce
from .calibration import calibrate
from .cases import bed_or_fail, case_label, case_or_fail, dem_check, dem_checked_or_fail, tfm_drag_or_fail, \
    with_velocity
from .comparison import compare
from .console import END_TIME, PACKING_SEED_HELP, RANKS, START, WIDTH, end_time_of, fail, fresh_dir, in_range, \
    packing_seed, progress_run, say
from .coupled import coupled_run, resume_run, solver_check
from .packed_bed import default_restart, missing_packed_bed, pack_bed, packed_bed_problems, require_packed_bed
from .paths import RUN
from .pipeline import demo, pipeline
from .tfm import tfm_case
from .walls import of_wall_bc

USAGE = """ligfoam: one command per use of the ligfoam pipeline.

  ligfoam cases                          the Table 2 cases and their derived parameters
  ligfoam check <case>                   validate a case without running; print every problem
  ligfoam pack-bed [--np N] ...          fill and settle the packed bed all cases start from
  ligfoam run <case> [--np N] [--end-time T] [--width W] [--restart FILE] [--resume]
                                         the coupled CFD-DEM run (ligfoamCoupledFoam); --resume
                                         continues it from its last checkpoint
  ligfoam calibrate <particles.h5> [-o DIR] [--from T]   the wall-BC fit (ligfoam-calibrate)
  ligfoam tfm <case> --wall-bc <wallCalibration|jj|lb> [--np N] [--end-time T] [--width W]
                                         a twoPhaseEulerFoam rerun with the calibrated, Johnson &
                                         Jackson's or Li & Benyahia's front/rear-wall BC; field
                                         frames at the case's [tfm] frame_rate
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


def cmd_cases(args):
    print(f"{'case':8} {'U/Umf':>6} {'U [m/s]':>8} {'e':>5} {'angle':>6} {'mu':>6} {'DEM dt [s]':>10}  bed")
    for name in casefile.shipped_names():
        c = case_or_fail(name)
        ratio = f"{c['U_over_Umf']:6.2f}" if c["U_over_Umf"] is not None else f"{'?':>6}"
        speed = f"{c['superficialVelocity']:8.3f}" if c["superficialVelocity"] is not None else f"{'?':>8}"
        print(f"{name:8} {ratio} {speed} {c['restitution']:5.2f} {c['frictionAngleDeg']:6.2f} "
              f"{c['frictionCoefficient']:6.3f} {c['timeStep']:10.1e}  {c['box'][0]:g} x {c['box'][1]:g} x "
              f"{c['box'][2]:g} m, {c['particleCount']} x {c['particleDiameter'] * 1e3:g} mm")


def cmd_check(args):
    bed = bed_or_fail(args.case, args.width)
    problems, derived = dem_check(bed, args.case)
    for note in derived.get("notes", []) + casefile.tool_notes(args.case):
        print(f"ligfoam check {args.case}: note: {note}")
    restart = default_restart(args.case, args.width, args.packing_seed)
    missing = missing_packed_bed(restart, args.case, args.width, args.packing_seed)
    problems += [missing] if missing else packed_bed_problems(restart, bed)
    if not problems:
        problems += solver_check(with_velocity(bed, restart), restart)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        sys.exit(1)
    print(f"ligfoam check {args.case}: no problems")


def cmd_pack_bed(args, extra):
    out = args.output or os.path.dirname(default_restart(args.case, args.width, args.packing_seed))
    bed = dem_checked_or_fail(bed_or_fail(args.case, args.width), args.case)
    pack_bed(fresh_dir(out), args.np, bed, casefile.resolve(args.case), extra, args.packing_seed)


def checked_bed_and_packing(args):
    """The bed of a run of args.case (DEM-checked, with its U_mf) and its packed bed (checked)."""
    bed = dem_checked_or_fail(bed_or_fail(args.case, args.width), args.case)
    restart = require_packed_bed(bed, args.case, args.width, args.restart, packing_seed=args.packing_seed)
    return with_velocity(bed, restart), restart


def cmd_run(args):
    name = case_label(args.case)
    if args.resume:
        out = args.out or os.path.join(RUN, name)
        if not os.path.isdir(out):
            fail(f"--resume: no run directory {out} (--out names it)")
        resume_run(name, out, args.np, args.end_time)
        return
    bed, restart = checked_bed_and_packing(args)
    out = fresh_dir(args.out or os.path.join(RUN, name))
    coupled_run(name, bed, out, args.end_time, restart, args.np or 1)


def cmd_calibrate(args, extra):
    calibrate(args.snapshots, args.output, ["--restitution", repr(args.restitution), *extra], args.first_time)


def cmd_tfm(args):
    name = case_label(args.case)
    bed = tfm_drag_or_fail(bed_or_fail(args.case, args.width), args.case)
    if bed["U_mf"] is None:
        restart = require_packed_bed(bed, args.case, args.width, user="TFM rerun",
                                     why=f"{args.case} gives no U_mf: it is computed at the packed bed's alpha_s")
        bed = with_velocity(bed, restart)
    out = fresh_dir(args.out or os.path.join(RUN, f"{name}-{of_wall_bc(args.wall_bc).stage}"))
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
    bed, restart = checked_bed_and_packing(args)
    pipeline(name, bed, fresh_dir(args.out or os.path.join(RUN, f"{name}-pipeline")),
             args.end_time, restart, args.calibrate_from, args.np or 1, args.case)


def cmd_demo(args):
    demo(args.out)


def parser():
    """The command line of every subcommand; each sets `func` (and `passes_extra` where the options it
    does not know go on to its program)."""
    ap = argparse.ArgumentParser(prog="ligfoam", description=USAGE, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("cases", help="list the Table 2 cases with derived parameters").set_defaults(func=cmd_cases)
    p = sub.add_parser("check", help="validate a case without running (DEM parameters, DEM/CFD/snapshot "
                                     "steps, the packed bed, then the generated case read by the solver "
                                     "with -check-only); print every problem")
    p.add_argument("case")
    p.add_argument("--width", type=WIDTH, help="bed width [m] of the run to check (default: the case's)")
    p.add_argument("--packing-seed", type=packing_seed, help="check against the packing of this seed (ligfoam "
                   "pack-bed --packing-seed)")
    p.set_defaults(func=cmd_check)
    p = sub.add_parser("pack-bed", help="fill and settle the packed bed (further options go to "
                                        "ligfoam-pack-bed, see its --help)")
    p.add_argument("case", nargs="?", default="case1", help="the case whose bed it is (default case1: the "
                   "paper's bed, which every shipped case shares)")
    p.add_argument("--np", type=RANKS, default=2, help="MPI ranks (default 2)")
    p.add_argument("--width", type=WIDTH, help="bed width [m]; the particle count scales with it (default: "
                   "the case's)")
    p.add_argument("--output", help="output directory (new; default run/packedBed for the paper's bed, "
                   "run/packedBed-w<W> at another width, run/packedBed-<case> for another bed, each with "
                   "-seed<N> for --packing-seed N: where run, pipeline and reproduce look for it)")
    p.add_argument("--packing-seed", type=packing_seed, help=PACKING_SEED_HELP)
    p.set_defaults(func=cmd_pack_bed, passes_extra=True)
    for name, text in (("run", "the coupled CFD-DEM run of a case"),
                       ("pipeline", "run, calibrate, both TFM reruns and compare for a case")):
        p = sub.add_parser(name, help=text)
        p.add_argument("case", help="a shipped case (ligfoam cases lists them) or the path of a .toml case file")
        p.add_argument("--end-time", type=END_TIME, help="simulated time [s] (default: the template's)")
        p.add_argument("--width", type=WIDTH, help="bed width [m] (default: the case's); the particle count "
                       "scales with it")
        packing = p.add_mutually_exclusive_group()   # a packed bed is named by its path or by its seed
        packing.add_argument("--restart", help="packed bed (default run/packedBed/packedBed.restart)")
        packing.add_argument("--packing-seed", type=packing_seed, help="start from the packing of this seed "
                             "(ligfoam pack-bed --packing-seed), not the default one")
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
    p = sub.add_parser("tfm", help="twoPhaseEulerFoam rerun with the new, the JJ or the LB front/rear-wall BC")
    p.add_argument("case")
    p.add_argument("--wall-bc", required=True, help="the front and rear walls: a wallCalibration include file "
                   "(the new BC), 'jj' (Johnson & Jackson) or 'lb' (Li & Benyahia)")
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
    reproduce.add_arguments(p)
    p.set_defaults(func=reproduce.main)
    p = sub.add_parser("demo", help="the whole pipeline on a reduced bed (0.03 m wide, 0.5 s of case 1)")
    p.add_argument("--out", help="demo directory (new; default run/demo-<date>-<time>)")
    p.set_defaults(func=cmd_demo)
    return ap


def parse(argv=None):
    """(args, extra): pack-bed, calibrate and compare keep the options they do not know for their
    program; any other subcommand given one is a usage error (exit 2) before anything runs."""
    ap = parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args, extra = ap.parse_known_args(argv)
    if extra and not getattr(args, "passes_extra", False):
        ap.error(f"unrecognized arguments: {' '.join(extra)}")
    # argparse gives a value that follows a program's option to a positional if one is still free
    for dest in ("case", "snapshots"):
        value = getattr(args, dest, None)
        if value is None or value not in argv:
            continue
        i = argv.index(value)
        if i > 0 and argv[i - 1] in extra:
            ap.error(f"{value!r} follows {argv[i - 1]}, an option {args.command} passes on to its program, and "
                     f"would be taken as the {dest}: give the {dest} first (ligfoam {args.command} <{dest}> "
                     f"{argv[i - 1]} {value})")
    return args, extra


def main(argv=None):
    args, extra = parse(argv)
    if getattr(args, "passes_extra", False):
        args.func(args, extra)
    else:
        args.func(args)
