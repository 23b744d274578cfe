#!/usr/bin/env python3
"""Crash safety of ligfoamCoupledFoam: kill -9 at a random moment, -resume, and the
run ends exactly where an uninterrupted one does.

    solver_resume.py <check> --solver EXE --make-case PY --blockmesh EXE --mpiexec EXE
                     --restart FILE --work DIR [--seed N]

The bed: the column packed bed (2320 spheres, 0.01 x 0.01 m, 3 x 60 x 3 cells), fluidizing at
1.24 m/s for 0.01 s (100 CFD steps), fields (binary) and a checkpoint every 0.002 s, particle
snapshots every 0.001 s (11 frames).

Checks:
  kill1, kill2  on 1 / 2 ranks, a checkpoint at every field write: run A uninterrupted; run B killed with SIGKILL (the whole process
                group, mpirun included) at a random moment after its first checkpoint, then
                resumed with -resume. Required: B's snapshot file opens, holds the frame times of
                A each exactly once, and every frame is bitwise A's (ids, positions, velocities);
                the final fields (U, p_rgh, voidfraction, phi) are bitwise A's. Bitwise, because
                both runs do the same operations in the same order: the fields are binary and
                exact, and the uninterrupted run redoes the LIGGGHTS set-up at each checkpoint
                as the resumed one must (foam-side/.../coupledCheckpoint.H).
  killSparse    kill1 with a checkpoint every second field write (checkpointInterval 0.004 s):
                A's checkpoints are exactly at 0.004, 0.008 and the end 0.01, B's last one before
                the kill at one of these, and B resumed is bitwise A as above (the field writes
                between checkpoints do not touch LIGGGHTS).
  noCheckpoint  -resume in a case that never wrote a checkpoint: a clear error, nothing written.
  wrongRanks    a checkpoint of 1 rank resumed on 2: a clear error naming both counts.
  nanGas        a NaN planted in the checkpoint's gas velocity (binary U): the resumed run stops
                with an error naming the file and the place, with and without OpenFOAM's
                floating-point trap, before LIGGGHTS starts and before anything is written; the
                checkpoint manifest stays as it was.
"""
import argparse
import os
import random
import shutil
import signal
import struct
import subprocess
import sys
import time

import numpy as np

END, WRITE, SNAP = 0.01, 0.002, 1000.0
SPARSE = 0.004  # killSparse's checkpointInterval: every second write
FIELDS = ("U", "p_rgh", "voidfraction", "phi")


def make(a, name, np_, checkpoint_interval=0.0):
    case = os.path.join(a.work, name)
    shutil.rmtree(case, ignore_errors=True)
    subprocess.run([sys.executable, a.make_case, "bed", case, "--restart", a.restart, "--width", "0.01",
                    "--end-time", str(END), "--write-interval", str(WRITE), "--snapshot-rate", str(SNAP),
                    "--checkpoint-interval", str(checkpoint_interval), "--binary", "--np", str(np_)],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([a.blockmesh], cwd=case, check=True, stdout=subprocess.DEVNULL)
    if np_ > 1:
        subprocess.run([os.path.join(os.path.dirname(a.blockmesh), "decomposePar")], cwd=case, check=True,
                       stdout=subprocess.DEVNULL)
    return case


def command(a, np_, *extra):
    if np_ == 1:
        return [a.solver, *extra]
    return [a.mpiexec, "--allow-run-as-root", "-np", str(np_), a.solver, "-parallel", *extra]


def run(cmd, case, log, env=None):
    with open(os.path.join(case, log), "w") as f:
        return subprocess.run(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT,
                              env=dict(os.environ, **(env or {}))).returncode


def frames(case):
    import h5py
    with h5py.File(os.path.join(case, "particles.h5"), "r") as f:
        times = f["frames/time"][:]
        offsets, counts = f["frames/offset"][:], f["frames/count"][:]
        ids, x, v = f["particles/id"][:], f["particles/position"][:], f["particles/velocity"][:]
    out = []
    for o, c in zip(offsets, counts):
        order = np.argsort(ids[o:o + c], kind="stable")
        out.append((ids[o:o + c][order], x[o:o + c][order], v[o:o + c][order]))
    return times, out


def field_files(case, np_):
    t = f"{END:g}"
    dirs = [case] if np_ == 1 else [os.path.join(case, f"processor{r}") for r in range(np_)]
    return {os.path.relpath(os.path.join(d, t, f), case): os.path.join(d, t, f) for d in dirs for f in FIELDS}


def run_watched(cmd, case, log, kill_after=None):
    """Run `cmd`; return (seconds from its first checkpoint to its end, whether it was killed).
    With kill_after, SIGKILL its whole process group (mpirun included) that many seconds after
    its first checkpoint, unless it has ended by then."""
    manifest = os.path.join(case, "checkpoint", "latest.json")
    with open(os.path.join(case, log), "w") as f:
        proc = subprocess.Popen(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT, start_new_session=True)
        while not os.path.exists(manifest) and proc.poll() is None:
            time.sleep(0.005)
        first = time.time()
        killed = False
        if kill_after is not None:
            while proc.poll() is None and time.time() - first < kill_after:
                time.sleep(0.005)
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                    killed = True
                except ProcessLookupError:  # ended in between
                    pass
        rc = proc.wait()
    if not killed and rc != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} failed ({rc}); see {os.path.join(case, log)}")
    return time.time() - first, killed


def checkpoint_times(case, log):
    return [float(line.split()[5]) for line in open(os.path.join(case, log))
            if line.startswith("Coupling: checkpoint at t = ")]


def check_kill(a, np_, checkpoint_interval=0.0):
    rng = random.Random(a.seed)
    ref = make(a, f"uninterrupted.np{np_}", np_, checkpoint_interval)
    span, _ = run_watched(command(a, np_), ref, "log.run")
    ok = True
    if checkpoint_interval > 0:
        expected = [0.004, 0.008, END]
        got = checkpoint_times(ref, "log.run")
        good = np.allclose(got, expected, rtol=0, atol=1e-9) if len(got) == len(expected) else False
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} checkpoints of the uninterrupted run at {got}, expected {expected} "
              f"(checkpointInterval {checkpoint_interval}, writes every {WRITE})")

    # A random moment between the first checkpoint and the end (the last 10 % left out, so the
    # kill lands before the run ends); a new attempt if the run still ended first.
    for attempt in range(3):
        case = make(a, f"killed.np{np_}", np_, checkpoint_interval)
        delay = rng.uniform(0.0, 0.9 * span)
        _, killed = run_watched(command(a, np_), case, "log.run1", kill_after=delay)
        if killed:
            break
        print(f"attempt {attempt + 1}: the run ended before the kill {delay:.3f} s after its first checkpoint")
    else:
        sys.exit("FAIL: test set-up: three runs ended before their kill")
    manifest = os.path.join(case, "checkpoint", "latest.json")
    wall = span
    at = open(manifest).read().split('"timeName": "')[1].split('"')[0]
    print(f"killed {delay:.3f} s after the first checkpoint (seed {a.seed}); last checkpoint t = {at} s "
          f"(uninterrupted run: {wall:.2f} s from its first checkpoint to its end)")
    if checkpoint_interval > 0:
        good = any(abs(float(at) - t) < 1e-9 for t in (0.004, 0.008, END))
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} the killed run's last checkpoint t = {at} is one of the schedule's")
    if run(command(a, np_, "-resume"), case, "log.run2") != 0:
        print(open(os.path.join(case, "log.run2")).read()[-3000:])
        sys.exit("FAIL: the resumed run failed")

    t_ref, f_ref = frames(ref)
    t_got, f_got = frames(case)
    good = np.array_equal(t_ref, t_got) and len(np.unique(t_got)) == len(t_got)
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} snapshot frames: {len(t_got)} at {list(np.round(t_got, 6))}, uninterrupted "
          f"run {len(t_ref)}; each once")
    if good:
        same = [k for k, (r, g) in enumerate(zip(f_ref, f_got)) if all(np.array_equal(p, q) for p, q in zip(r, g))]
        good = len(same) == len(f_ref)
        ok &= good
        worst = max(np.max(np.abs(r[1] - g[1])) for r, g in zip(f_ref, f_got))
        print(f"{'PASS' if good else 'FAIL'} frames bitwise equal to the uninterrupted run: {len(same)} of "
              f"{len(f_ref)} (largest position difference {worst:.3e} m)")
    for rel, path in field_files(case, np_).items():
        good = open(path, "rb").read() == open(os.path.join(ref, rel), "rb").read()
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} {rel} bitwise equal to the uninterrupted run's")
    return ok


def expect_error(a, np_, case, phrases, what, env=None):
    rc = run(command(a, np_, "-resume"), case, "log.resume", env)
    text = " ".join(open(os.path.join(case, "log.resume")).read().split())
    missing = [p for p in phrases if p not in text]
    good = rc != 0 and not missing
    print(f"{'PASS' if good else 'FAIL'} {what}: exit {rc}; message contains {phrases}"
          + (f"; missing {missing}" if missing else ""))
    return good


def check_no_checkpoint(a):
    case = make(a, "noCheckpoint", 1)
    ok = expect_error(a, 1, case, ["-resume: no checkpoint", "checkpoint/latest.json", "without -resume"],
                      "resume without a checkpoint")
    ok &= not os.path.exists(os.path.join(case, "particles.h5"))
    return ok


def check_wrong_ranks(a):
    case = make(a, "wrongRanks", 2)  # decomposed for 2, checkpoint of 1 rank
    if run(command(a, 1), case, "log.run") != 0:
        sys.exit("FAIL: test set-up: the serial run failed")
    frames_before = len(frames(case)[0])
    ok = expect_error(a, 2, case, ["written by 1 ranks, this run has 2", "resume with mpirun -np 1"],
                      "checkpoint of 1 rank resumed on 2")
    ok &= len(frames(case)[0]) == frames_before
    return ok


def check_nan(a):
    case = make(a, "nanGas", 1)
    if run(command(a, 1), case, "log.run") != 0:
        sys.exit("FAIL: test set-up: the run failed")
    t = f"{END:g}"
    manifest = os.path.join(case, "checkpoint", "latest.json")
    before = open(manifest).read()
    # continue past the checkpoint at END
    control = os.path.join(case, "system", "controlDict")
    text = open(control).read()
    open(control, "w").write(text.replace(f"endTime         {END:.9g};", f"endTime         {END + 0.002:.9g};"))
    u = os.path.join(case, t, "U")
    data = bytearray(open(u, "rb").read())
    marker = b"internalField   nonuniform List<vector> "
    at = data.find(marker)
    if at < 0:
        sys.exit(f"FAIL: test set-up: {u} has no nonuniform internal field")
    start = data.find(b"(", at) + 1
    data[start + 8 * 7:start + 8 * 8] = struct.pack("<d", float("nan"))  # cell 2, y
    open(u, "wb").write(bytes(data))
    # The solver checks the fields it starts from before anything is computed from them and
    # before LIGGGHTS starts: the same clear error with OpenFOAM's floating-point trap
    # (FOAM_SIGFPE, the default) and without it (the NaN would otherwise end the run in a trap
    # of the first drag evaluation, or spread into the gas solve).
    phrases = [f"{t}/U", "not finite (NaN or Inf)", "nothing was run or written"]
    ok = True
    for what, env in (("floating-point exceptions trapped", None), ("FOAM_SIGFPE=false", {"FOAM_SIGFPE": "false"})):
        ok &= expect_error(a, 1, case, phrases, f"NaN in the gas, {what}", env)
        log = open(os.path.join(case, "log.resume")).read()
        early = "Starting LIGGGHTS" not in log and f"Time = {END + 1e-4:g}" not in log
        ok &= early
        print(f"{'PASS' if early else 'FAIL'} stopped before LIGGGHTS started and before the first step ({what})")
    later = [d for d in os.listdir(case) if d[0].isdigit() and float(d) > END]
    good = open(manifest).read() == before and not later
    print(f"{'PASS' if good else 'FAIL'} the checkpoint manifest is unchanged and no later time was written {later}")
    return ok and good


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("check", choices=["kill1", "kill2", "killSparse", "noCheckpoint", "wrongRanks", "nanGas"])
    for opt in ("--solver", "--make-case", "--blockmesh", "--mpiexec", "--restart", "--work"):
        ap.add_argument(opt, required=True)
    # fixed, so a failure replays from the log alone; another seed moves the kill moment
    ap.add_argument("--seed", type=int, default=20130501, help="seed of the kill moment (default 20130501)")
    a = ap.parse_args()
    print(f"{a.check}: seed {a.seed} (replay with --seed {a.seed})", flush=True)
    os.makedirs(a.work, exist_ok=True)
    if not os.path.exists(a.restart):
        sys.exit(f"FAIL: {a.restart} missing (the validation.coupled.pack fixture makes it)")
    ok = {"kill1": lambda: check_kill(a, 1), "kill2": lambda: check_kill(a, 2),
          "killSparse": lambda: check_kill(a, 1, SPARSE),
          "noCheckpoint": lambda: check_no_checkpoint(a), "wrongRanks": lambda: check_wrong_ranks(a),
          "nanGas": lambda: check_nan(a)}[a.check]()
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
