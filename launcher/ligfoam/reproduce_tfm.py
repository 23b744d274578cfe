"""The TFM reruns of a reproduction, one per wall condition of its plan (walls.py), two at a time,
in parts of the plan's tfmPartLength with their new frames summed for the comparison after each
(compare_parts.py). Functions of a Reproduction (launcher/ligfoam/reproduce.py)."""
import os
import shutil
import time

from .compare_parts import bring_up_to, part_edges
from .console import last_time_in_log, set_end_time, start_logged
from .paths import TFM_SOLVER
from .reproduce_files import EPS, Refused, drop_incomplete_newest, hms, newest_time, next_log, say, set_aside
from .reproduce_state import tfm_settings
from .tfm import tfm_case, wall_coefficients
from . import tfm_restarts as restarts


def tfm(r):
    """Every wall condition's run to the plan's end, stopping at each part edge to sum their new frames."""
    plan = r.state["plan"]
    for edge in part_edges(plan["tfmDiscard"], plan["tfmEndTime"], plan["tfmPartLength"])[1:]:
        tfm_to(r, edge)
        for w in r.walls():
            rec = r.state["stages"][w.stage]
            if abs(rec.get("completedTo", -1.0) - edge) < EPS and rec.get("restart", {}).get("time") != edge:
                restarts.keep(r, w, edge)
        sum_tfm(r)


SIDE_BY_SIDE = 2   # TFM runs at a time, one core each


def tfm_to(r, end):
    """Every wall condition's run to `end`, two at a time."""
    waiting = [w for w in r.walls() if not done_to(r, w, end)]
    running, finished, failed = [], {}, []
    last = 0.0
    while waiting or len(finished) < len(running):
        while waiting and len(running) - len(finished) < SIDE_BY_SIDE:
            running.append(start_run(r, waiting.pop(0), end))
        time.sleep(2)
        for w, *_, p in running:
            if w.name not in finished and p.poll() is not None:
                finished[w.name] = time.time()
                failed += close_run(r, running, w, end)
        if time.time() - last < 60:
            continue
        last = time.time()
        parts = []
        slowest = 0.0
        for w, out, segment, t_from, started, log, p in running:
            if w.name in finished:
                continue
            t = last_time_in_log(os.path.join(out, log)) or t_from
            r.advance(segment, t, time.time() - started)
            rate = (time.time() - started) / (t - t_from) if t > t_from else None
            eta = rate * (end - t) if rate else None
            slowest = max(slowest, eta or 0.0)
            parts.append(f"{w.name} t = {t:.2f} of {end:g} s"
                         + (f", {rate:.0f} wall-s per simulated s" if rate else ""))
        if parts:
            say("TFM: " + "; ".join(parts) + (f"; ETA {hms(slowest)}" if slowest else ""))
    r.save()
    if failed:
        raise Refused("twoPhaseEulerFoam failed: " + "; ".join(failed))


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
    return (w, out, segment, t_from, time.time(), log,
            start_logged(cmd, out, log, pass_fds=(r.lock_file.fileno(),)))


def close_run(r, running, w, end):
    """The finished run's record: its segment closed and its end reached, or its failure."""
    _, out, segment, _, started, log, p = next(x for x in running if x[0] is w)
    if p.returncode != 0:
        return [f"{w.stage} (exit {p.returncode}; see {os.path.join(out, log)})"]
    r.close_segment(segment, end, time.time() - started)
    r.state["stages"][w.stage]["completedTo"] = end
    r.save()
    return []


def tfm_bubbles_from(r):
    plan = r.state["plan"]
    return max(plan["tfmDiscard"], plan["tfmEndTime"] - plan["tfmBubbleWindow"])


def sum_tfm(r):
    """Each TFM run's frames after the discard time, summed in parts of tfmPartLength as far as
    the run has got."""
    plan, st = r.state["plan"], r.state["stages"]
    sums = r.state.setdefault("compareSums", {})
    for w in r.walls():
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
