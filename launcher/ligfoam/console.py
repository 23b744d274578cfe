"""What every command shares: messages and failures, the argparse types that check numbers before
anything runs, and running programs (MPI environment, logs, progress, OpenFOAM logs and
controlDict)."""
import argparse
import os
import re
import subprocess
import sys
import time


def fail(msg):
    sys.exit(f"ligfoam: {msg}")


def say(msg):
    print(f"[ligfoam] {msg}", flush=True)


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


PACKING_SEED_HELP = ("another packing of the bed: the seed (a prime > 10000) of its random fill, packed to "
                     "run/packedBed...-seed<N> (default: the one packing every run of the bed shares)")


def is_prime(n):
    return n >= 2 and all(n % f for f in range(2, int(n ** 0.5) + 1))


def packing_seed(text):
    """An argparse type: the seed of another packing, a prime in (10000, 2^32) as LIGGGHTS needs
    (checked here: LIGGGHTS would end the run on it); the error names the next prime."""
    v = in_range(10000, (1 << 32) - 1, kind=int, allowed="a prime in (10000, 4294967295]")(text)
    if not is_prime(v):
        nxt = next(n for n in range(v + 1, 1 << 33) if is_prime(n))
        raise argparse.ArgumentTypeError(f"{text}: must be a prime > 10000 (LIGGGHTS); the next is {nxt}")
    return v


def mpi_env():
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return env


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
