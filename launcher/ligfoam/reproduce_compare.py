"""The comparison stage of a reproduction: the DEM's sums once its coupled run has them, the TFM
runs' (reproduce_tfm.py), and the comparison made from all the parts (compare_parts.py).
Functions of a Reproduction (launcher/ligfoam/reproduce.py)."""
import os
import time

from .compare_parts import bring_up_to
from .comparison import compare
from .paths import ROOT
from .reproduce_files import Refused, code_version, say
from .reproduce_plan import coupled_again
from .reproduce_tfm import sum_tfm, tfm, tfm_bubbles_from


def sum_dem(r):
    """The DEM's frames after start-up, summed for the comparison once the coupled run has them."""
    plan, coupled = r.state["plan"], r.state["stages"]["coupled"]
    snapshots = os.path.join(r.top, "coupled", "particles.h5")
    end = coupled["completedTo"]
    if coupled.get("elsewhere") or not os.path.isfile(snapshots) or end <= plan["startUp"]:
        return
    sums = r.state.setdefault("compareSums", {})
    sums["DEM"] = bring_up_to(r.top, sums.get("DEM", []), "DEM", snapshots, plan["startUp"], end,
                              plan["startUp"], plan["startUp"], r.compare_flags(), coupled.get("run"))
    r.save()


def compare_stage(r):
    """The comparison of the DEM and every TFM run of the plan, from their sums; a seeded folder
    without the DEM's sums runs its coupled run again first."""
    plan, st = r.state["plan"], r.state["stages"]
    if coupled_again(r.state):
        say("compare: it needs the DEM's sums or particle snapshots, which the export does not hold: the "
            "coupled run runs again here, then its calibration (the new-BC rerun is kept if A, B and Z come "
            "out the same)")
        r.redo_coupled()
        r.calibration()
        tfm(r)
    sum_dem(r)
    sum_tfm(r)
    out = os.path.join(r.top, "compare")
    parts = r.state.get("compareSums", {})
    missing = [label for label in ["DEM"] + [w.label for w in r.walls()] if not parts.get(label)]
    if missing and "compare" in st:
        say(f"compare: kept as it was made ({os.path.join(out, 'report.md')}): the snapshots of "
            f"{', '.join(missing)} are not here to sum")
        return
    if missing:
        raise Refused(f"compare: no sums of {', '.join(missing)} (their snapshots are not in {r.top})")
    inputs = {"coupledTo": st["coupled"]["completedTo"], "startUp": plan["startUp"],
              "tfmTo": [st[w.stage]["completedTo"] for w in r.walls()], "tfmDiscard": plan["tfmDiscard"],
              "tfmBubblesFrom": tfm_bubbles_from(r),
              # which runs: their calibration and [tfm] settings (a rerun to the same end time is another run)
              "tfmRuns": [st[w.stage]["inputs"] for w in r.walls()],
              "wallCalibrationSha256": st["calibration"]["wallCalibrationSha256"],
              "options": r.own_flags["compare"],
              "sums": {label: [[p["from"], p["to"]] for p in parts[label]] for label in sorted(parts)}}
    partial = r.short_stage("compare", inputs, "report.md")
    if partial is None:
        return
    t0 = time.time()
    compare(None, None, None, partial, None, r.compare_flags(),
            sums=[os.path.join(r.top, p["file"]) for label in sorted(parts) for p in parts[label]])
    os.rename(partial, out)
    st["compare"] = {"inputs": inputs, "wallSeconds": round(time.time() - t0, 1), "code": code_version(ROOT)}
    r.save()
