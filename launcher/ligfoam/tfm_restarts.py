"""The TFM runs' restarts at their part edges (reproduce_tfm.py): the time directory written at the
end of each part, kept in <reproduction>/tfm-restart/<stage>/ and exported with the part's sums,
so that a folder seeded from an export goes on from the last part edge instead of from t = 0.

The fields are written in binary at full precision (cases/tfm/template/system/controlDict), so a
run restored from them continues as the same machine's run restarted at the edge does. The frame
at the edge belongs to the next part (compare_parts.py: parts are half-open); the restored run's
first frame is written from the restored fields by the solver's -postProcess mode before it goes on.
"""
import os
import shutil
import subprocess

from .compare_parts import on_batch_edge
from .console import mpi_env
from .paths import TFM_SOLVER
from .reproduce_files import EPS, Refused, say, set_aside, time_dirs

FOLDER = "tfm-restart"
# fields twoPhaseEulerFoam writes but does not read back (NO_READ: the mixture velocity and the
# slip); a quarter of a time directory
WRITTEN_ONLY = ("U", "Ur")


def keep(r, w, t):
    """Keep `w`'s time directory of t (its part edge) as its restart; the one before is dropped."""
    rec = r.state["stages"][w.stage]
    out = os.path.join(r.top, w.stage)
    names = [name for time, name in time_dirs(out) if abs(time - t) < EPS * max(1.0, t)] \
        if os.path.isdir(out) else []
    if not names:
        say(f"{w.stage}: no time directory of t = {t:g} s to keep as its restart")
        return
    dest = os.path.join(r.top, FOLDER, w.stage)
    partial = dest + ".partial"
    shutil.rmtree(partial, ignore_errors=True)
    os.makedirs(partial)
    shutil.copytree(os.path.join(out, names[0]), os.path.join(partial, names[0]),
                    ignore=lambda _, files: [f for f in files if f in WRITTEN_ONLY])
    shutil.rmtree(dest, ignore_errors=True)
    os.rename(partial, dest)
    rec["restart"] = {"time": t, "dir": os.path.join(FOLDER, w.stage, names[0])}
    r.save()


def restorable(state, top, w):
    """Whether `w`'s exported run can go on from its restart in `top`: the restart is there, at the
    end of the run's summed parts, on a batch edge (a part that ended inside a batch would be
    summed again from frames the export does not hold)."""
    rec = state["stages"].get(w.stage, {})
    restart = rec.get("restart")
    if restart is None or not os.path.isdir(os.path.join(top, restart["dir"])):
        return False
    parts = state.get("compareSums", {}).get(w.label, [])
    summed_to = max((p["to"] for p in parts), default=state["plan"]["tfmDiscard"])
    return abs(summed_to - restart["time"]) < EPS and on_batch_edge(restart["time"]) \
        and all(os.path.isfile(os.path.join(top, p["file"])) for p in parts)


def restore(r, w, case):
    """Put `w`'s restart into its new case `case` (in place: the snapshots record the case's name;
    made to start from its latest time) and write the frame of the restart time into its field
    snapshots. On a failure the case is set aside, so that the next command makes it again."""
    restart = r.state["stages"][w.stage]["restart"]
    name = os.path.basename(restart["dir"])
    shutil.copytree(os.path.join(r.top, restart["dir"]), os.path.join(case, name))
    p = subprocess.run([TFM_SOLVER, "-postProcess", "-time", name], cwd=case, env=mpi_env(),
                       capture_output=True, text=True)
    with open(os.path.join(case, "log.restore"), "w") as f:
        f.write(p.stdout + p.stderr)
    if p.returncode != 0:
        aside = set_aside(case, "restore-failed")
        raise Refused(f"{w.stage}: the frame of its restart at t = {restart['time']:g} s was not written "
                      f"(exit {p.returncode}; see {os.path.join(aside, 'log.restore')})")
    say(f"{w.stage}: restored from its restart at t = {restart['time']:g} s ({restart['dir']})")
