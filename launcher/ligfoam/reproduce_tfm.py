"""The TFM reruns of a reproduction, one per wall condition of its plan (walls.py), two at a time,
in parts of the plan's tfmPartLength with their new frames summed for the comparison after each
(compare_parts.py) and their restart kept (tfm_restarts.py). Functions of a Reproduction
(launcher/ligfoam/reproduce.py)."""
import os
import shutil
import time
from typing import NamedTuple

from .compare_parts import bring_up_to, part_edges
from .console import last_time_in_log, set_end_time, start_logged
from .paths import TFM_SOLVER
from .reproduce_files import EPS, Refused, drop_incomplete_newest, hms, newest_time, next_log, say, set_aside
from .reproduce_plan import remaining
from .reproduce_state import tfm_settings
from .tfm import tfm_case, wall_coefficients
from . import tfm_restarts as restarts


SIDE_BY_SIDE = 2   # TFM runs at a time, one core each


class Part(NamedTuple):
    """A running part of a wall condition's run: its solver process to `end`, and its segment."""
    wall: object
    end: float
    out: str
    segment: dict
    t_from: float
    started: float
    log: str
    process: object


def tfm(r):
    """Every wall condition's run to the plan's end in parts, two at a time. A run that ends a
    part has its restart kept and its new frames summed, and its core goes to the run furthest
    behind (a condition added to the plan later catches up without a core left idle)."""
    plan, st = r.state["plan"], r.state["stages"]
    edges = part_edges(plan["tfmDiscard"], plan["tfmEndTime"], plan["tfmPartLength"])[1:]
    todo = [w for w in r.walls() if not done_to(r, w, plan["tfmEndTime"])]
    for w in r.walls():   # a part ended before a stop: its restart and sums
        keep_restart(r, w)
    sum_tfm(r)

    def next_edge(w):
        return next((e for e in edges if e > st[w.stage].get("completedTo", -1.0) + EPS), None)

    running, failed, last = [], {}, 0.0
    while True:
        busy = {run.wall.name for run in running}
        ready = sorted((w for w in todo if w.name not in busy and w.name not in failed and next_edge(w) is not None),
                       key=lambda w: st[w.stage].get("completedTo", 0.0))   # stable: the plan's order in ties
        while ready and len(running) < SIDE_BY_SIDE:
            w = ready.pop(0)
            try:
                running.append(start_run(r, w, next_edge(w)))
            except (Refused, SystemExit) as e:   # its case could not be made or restored: the others go on
                failed[w.name] = str(e)
        if not running:
            break
        time.sleep(2)
        for run in [run for run in running if run.process.poll() is not None]:
            running.remove(run)
            w = run.wall
            problem = close_run(r, run)
            if problem:
                failed[w.name] = problem
                continue
            keep_restart(r, w)
            sum_tfm(r, [w])
        if time.time() - last >= 60 and running:
            last = time.time()
            say("TFM: " + "; ".join(progress(r, run) for run in running)
                + f"; ETA of the reruns {hms(remaining(r.state, r.width, 'calibration'))}")
    r.save()
    if failed:
        raise Refused("twoPhaseEulerFoam failed: " + "; ".join(failed.values()))


def progress(r, run):
    """A running part's simulated time and rate, its segment's record brought up to date."""
    t = last_time_in_log(os.path.join(run.out, run.log)) or run.t_from
    r.advance(run.segment, t, time.time() - run.started)
    rate = (time.time() - run.started) / (t - run.t_from) if t > run.t_from else None
    return f"{run.wall.name} t = {t:.2f} of {run.end:g} s" + (f", {rate:.0f} wall-s per simulated s" if rate else "")


def keep_restart(r, w):
    """`w`'s time directory at the part edge it has reached, as its restart (once per edge)."""
    rec = r.state["stages"].get(w.stage, {})
    done = rec.get("completedTo")
    if done is not None and not rec.get("elsewhere") and rec.get("restart", {}).get("time") != done \
            and os.path.isdir(os.path.join(r.top, w.stage)):
        restarts.keep(r, w, done)


def run_inputs(r, w):
    """What a run is made from: the [tfm] settings, and the calibrated wall's A, B and Z."""
    inputs = {"wallCalibration": wall_coefficients(calibration_file(r))} if w.calibrated else {}
    inputs["tfm"] = tfm_settings(r.bed)
    return inputs


def calibration_file(r):
    return os.path.join(r.top, "calibration", "wallCalibration")


def done_to(r, w, end):
    """Whether `w`'s run has reached `end`; a run made from other inputs is set aside first."""
    st = r.state["stages"]
    out = os.path.join(r.top, w.stage)
    inputs = run_inputs(r, w)
    rec = st.get(w.stage)
    if rec is not None and rec.get("inputs", {}).get("wallCalibrationSha256") == \
            st["calibration"]["wallCalibrationSha256"]:
        # stored before the coefficients were: the same file, so the same calibration
        rec["inputs"] = {**inputs, "tfm": rec["inputs"].get("tfm")}
    if rec is not None and rec.get("inputs") != inputs:
        what = " and ".join(x for x, k in (("the calibration", "wallCalibration"), ("the [tfm] settings", "tfm"))
                            if rec.get("inputs", {}).get(k) != inputs.get(k))
        if os.path.exists(out):
            say(f"{w.stage}: {what} changed; the old run moved to {set_aside(out, 'superseded')}")
        rec = None
    if rec is None:
        rec = st[w.stage] = {"inputs": inputs, "segments": []}
        r.save()
    if rec.get("completedTo", -1.0) >= end - EPS:
        say(f"{w.stage}: done to t = {rec['completedTo']:g} s")
        return True
    return False


def start_run(r, w, end):
    """Start `w`'s run from its newest write (or make its case) to `end`."""
    rec = r.state["stages"][w.stage]
    out = os.path.join(r.top, w.stage)
    if not os.path.isdir(out):
        partial = out + ".partial"
        shutil.rmtree(partial, ignore_errors=True)
        cmd = tfm_case(r.bed, partial, calibration_file(r) if w.calibrated else w.name, end, 1,
                       write_interval=0.1, purge_write=3, resumable=True)
        os.rename(partial, out)
        if "restart" in rec:   # seeded from an export: from its last part edge
            restarts.restore(r, w, out)
    else:
        set_end_time(out, end)
        cmd = [TFM_SOLVER]
        aside = drop_incomplete_newest(out)
        if aside:
            say(f"{w.stage}: its newest write was cut short by the stop; moved to {aside}")
    t_from = newest_time(out)
    log = next_log(out, "log.twoPhaseEulerFoam")
    segment = r.open_segment(rec, t_from, log, out)
    say(f"{w.stage}: t = {t_from:g} -> {end:g} s (one core)")
    return Part(w, end, out, segment, t_from, time.time(), log,
                start_logged(cmd, out, log, pass_fds=(r.lock_file.fileno(),)))


def close_run(r, run):
    """The finished part's record: its segment closed and its end reached; or its failure, said."""
    if run.process.returncode != 0:
        return f"{run.wall.stage} (exit {run.process.returncode}; see {os.path.join(run.out, run.log)})"
    r.close_segment(run.segment, run.end, time.time() - run.started)
    r.state["stages"][run.wall.stage]["completedTo"] = run.end
    r.save()
    return None


def tfm_bubbles_from(r):
    plan = r.state["plan"]
    return max(plan["tfmDiscard"], plan["tfmEndTime"] - plan["tfmBubbleWindow"])


def sum_tfm(r, which=None):
    """Each TFM run's frames after the discard time (of `which` runs, default all: none of them
    may be running), summed in parts of tfmPartLength as far as the run has got."""
    plan, st = r.state["plan"], r.state["stages"]
    sums = r.state.setdefault("compareSums", {})
    for w in which or r.walls():
        label = w.label
        rec = st.get(w.stage, {})
        snapshots = os.path.join(r.top, w.stage, "fieldSnapshots.h5")
        done = rec.get("completedTo", -1.0)
        if rec.get("elsewhere") or not os.path.isfile(snapshots) or done <= plan["tfmDiscard"] + EPS:
            continue
        sums[label] = bring_up_to(r.top, sums.get(label, []), label, snapshots, plan["tfmDiscard"], done,
                                  plan["tfmDiscard"], tfm_bubbles_from(r), r.compare_flags(),
                                  rec["inputs"], plan["tfmPartLength"])
    r.save()
