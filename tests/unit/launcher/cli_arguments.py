#!/usr/bin/python3
"""The launcher's argument handling, in-process (launcher/ligfoam/cli.py, packed_bed.py): what each
subcommand accepts and refuses before anything runs, and the one packed-bed check the commands
share. Runs nothing.

usage: cli_arguments.py <source dir> <work dir>
"""
import contextlib
import io
import json
import os
import shutil
import sys

errors = []


def check(ok, what):
    if not ok:
        errors.append(what)
        print(f"FAIL: {what}", flush=True)


def refused(argv):
    """(exit code, stderr) of parsing argv, which must end in a usage error."""
    from ligfoam import cli
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        try:
            cli.parse(argv)
        except SystemExit as e:
            return e.code, err.getvalue()
    return None, err.getvalue()


def failure(fn, *args, **kw):
    """The message of a ligfoam failure (console.fail: SystemExit with the text), else None."""
    try:
        fn(*args, **kw)
    except SystemExit as e:
        return str(e.code)
    return None


def main():
    source, work = sys.argv[1], os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.environ["LIGFOAM_RUN_DIR"] = work
    sys.path.insert(0, os.path.join(source, "launcher"))
    from ligfoam import cli, packed_bed
    from ligfoam.cases import bed_or_fail

    # numbers are checked by their argparse type, the message names the option, the value and the range
    for argv, want in ((["run", "case1", "--np", "0"], "argument --np: 0: must be at least 1"),
                       (["run", "case1", "--end-time", "-1"], "argument --end-time: -1: must be in (0, 10000] s"),
                       (["pack-bed", "--width", "2"], "argument --width: 2: must be in (0, 1] m"),
                       (["reproduce", "case1", "--block-frames", "x"], "argument --block-frames: 'x' is not an integer"),
                       (["calibrate", "p.h5", "--restitution", "1.5"], "argument --restitution: 1.5: must be in (0, 1]"),
                       (["pipeline", "case1", "--calibrate-from", "-0.1"],
                        "argument --calibrate-from: -0.1: must be in [0, 10000] s"),
                       (["tfm", "case1"], "the following arguments are required: --wall-bc"),
                       (["cases", "--bogus"], "unrecognized arguments: --bogus"),
                       (["run", "case1", "--slabs", "6"], "unrecognized arguments: --slabs 6"),
                       # LIGGGHTS ends the process on a seed that is not a prime > 10000: refused first
                       (["pack-bed", "--packing-seed", "20000"],
                        "argument --packing-seed: 20000: must be a prime > 10000 (LIGGGHTS); the next is 20011"),
                       (["reproduce", "case1", "--packing-seed", "9973"],
                        "argument --packing-seed: 9973: must be a prime in (10000, 4294967295]"),
                       (["run", "case1", "--packing-seed", "4294967311"],
                        "argument --packing-seed: 4294967311: must be a prime in (10000, 4294967295]"),
                       (["check", "case1", "--packing-seed", "1e5"], "argument --packing-seed: '1e5' is not an integer"),
                       (["run", "case1", "--restart", "b.restart", "--packing-seed", "49979687"],
                        "argument --packing-seed: not allowed with argument --restart")):
        code, err = refused(argv)
        check(code == 2 and want in err, f"ligfoam {' '.join(argv)}: exit {code}, {err.strip().splitlines()[-1:]} "
                                         f"(expected exit 2 and {want!r})")

    # the programs' own options pass through pack-bed, calibrate and compare, and only those
    for argv, extra in ((["pack-bed", "case1", "--settle-time", "0.3"], ["--settle-time", "0.3"]),
                        (["calibrate", "p.h5", "--slabs", "4", "--from", "1"], ["--slabs", "4"]),
                        (["compare", "--dem", "d.h5", "--profile-height", "0.03"], ["--profile-height", "0.03"])):
        args, got = cli.parse(argv)
        check(got == extra and args.passes_extra, f"ligfoam {' '.join(argv)}: passed on {got}, expected {extra}")
    # a program option's value is not taken for the case or the snapshots (argparse would): refused
    for argv, want in ((["pack-bed", "--settle-time", "0.3"], "'0.3' follows --settle-time"),
                       (["calibrate", "--slabs", "4", "p.h5"], "'4' follows --slabs")):
        code, err = refused(argv)
        check(code == 2 and want in err and "first" in err, f"ligfoam {' '.join(argv)}: exit {code}, {err[-300:]!r}")
    args, _ = cli.parse(["calibrate", "p.h5", "--slabs", "4", "--from", "1"])
    check(args.first_time == 1.0 and args.restitution == 0.9, f"calibrate --from 1: {vars(args)}")

    # defaults a user relies on
    args, _ = cli.parse(["pack-bed"])
    check(args.case == "case1" and args.np == 2, f"pack-bed defaults: case {args.case}, np {args.np}")
    args, _ = cli.parse(["reproduce", "case1"])
    check(args.np is None and args.width is None and args.from_export is None and args.export is None,
          f"reproduce defaults {vars(args)}: np and width come from the stored reproduction, else 2 and 0.15")
    args, _ = cli.parse(["reproduce", "case1", "--from-export", "results/paper/case1", "--until", "tfm"])
    check(args.from_export == "results/paper/case1" and args.until == "tfm", f"reproduce --from-export {vars(args)}")
    code, err = refused(["reproduce", "case1", "--until", "packed bed"])
    check(code == 2 and "invalid choice" in err, f"reproduce --until 'packed bed' (not a stage one stops after): {code}")

    # another packing: its own folder beside the default one, and the command that makes it
    for argv in (["pack-bed"], ["run", "case1"], ["pipeline", "case1"], ["reproduce", "case1"], ["check", "case1"]):
        args, _ = cli.parse([*argv, "--packing-seed", "49979687"])
        check(args.packing_seed == 49979687, f"ligfoam {' '.join(argv)} --packing-seed 49979687: {vars(args)}")
    check(packed_bed.default_restart("case1", None, 49979687) == os.path.join(work, "packedBed-seed49979687",
                                                                               "packedBed.restart")
          and packed_bed.default_restart("case1", 0.05, 49979687).endswith("/packedBed-w0.05-seed49979687/packedBed.restart")
          and packed_bed.default_restart("case1", 0.05, None).endswith("/packedBed-w0.05/packedBed.restart"),
          "the seeded packings' folders")
    msg = failure(packed_bed.require_packed_bed, bed_or_fail("case1", 0.05), "case1", 0.05, packing_seed=49979687)
    check(msg and "make it with ligfoam pack-bed --width 0.05 --packing-seed 49979687" in msg
          and "packedBed-w0.05-seed49979687" in msg, f"a missing seeded packing: {msg!r}")

    # the one packed-bed check: missing (with the command that makes it), then not this bed's
    bed = bed_or_fail("case1", 0.05)
    msg = failure(packed_bed.require_packed_bed, bed, "case1", 0.05)
    check(msg and "no packed bed" in msg and "make it with ligfoam pack-bed --width 0.05" in msg,
          f"a missing packed bed: {msg!r}")
    msg = failure(packed_bed.require_packed_bed, bed, "case1", 0.05, why="its U_mf is computed from it")
    check(msg and msg.endswith("(its U_mf is computed from it)"), f"a missing packed bed, with why: {msg!r}")
    restart = packed_bed.default_restart("case1", 0.05)
    os.makedirs(os.path.dirname(restart))
    open(restart, "w").close()
    record = packed_bed.packed_bed_record(bed)
    with open(os.path.join(os.path.dirname(restart), "packedBed.json"), "w") as f:
        json.dump({**record, "particles": record["particles"] + 1}, f)
    msg = failure(packed_bed.require_packed_bed, bed, "case1", 0.05, user="demo")
    check(msg and msg.startswith("ligfoam: the packed bed is not this demo's:")
          and f"particles = {record['particles'] + 1}, but this case's bed needs {record['particles']}" in msg,
          f"another bed's packing: {msg!r}")
    with open(os.path.join(os.path.dirname(restart), "packedBed.json"), "w") as f:
        json.dump(record, f)
    check(packed_bed.require_packed_bed(bed, "case1", 0.05) == restart, "this bed's packing was not accepted")

    if errors:
        sys.exit(f"FAIL: {len(errors)} check(s) failed")
    print("OK: argument types, pass-through options, defaults, the packed-bed check")


if __name__ == "__main__":
    main()
