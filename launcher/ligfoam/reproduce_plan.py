"""A reproduction's plan (its windows and end times: the paper's by default) and the ETA of what is
left of it (launcher/ligfoam/reproduce.py)."""
import re

from .paths import FULL_BED_WIDTH
from .reproduce_files import EPS, Refused
from .walls import DEFAULT as DEFAULT_WALLS, wall, walls

STAGES = ("packed bed", "coupled", "calibration", "tfm", "compare")

# Planning figures for the ETA until a stage has measured its own (wall s per simulated s, the
# full bed on this project's 2-core machine: docs/reproduce.md). They scale with the bed width.
PLANNING_COUPLED = 1800.0
PLANNING_TFM = 800.0

# The paper's method: 10 s of DEM data after start-up, 55 s of TFM averages after 5 s, the TFM's
# bubbles over its last 25 s. blockFrames: None keeps the case file's (its [calibration]
# block_frames). tfmPartLength: the TFM runs stop every this many simulated seconds to sum their
# new frames for the comparison (compare_parts.py), so that an export holds them.
PAPER_PLAN = {"startUp": 1.0, "coupledEndTime": 11.0, "tfmDiscard": 5.0, "tfmEndTime": 60.0,
              "blockFrames": None, "tfmBubbleWindow": 25.0, "tfmPartLength": 10.0, "walls": list(DEFAULT_WALLS)}


def plan_of(stored, args):
    """The stored plan, with the end times the command gives (later only) and the windows."""
    plan = {**PAPER_PLAN, **(stored or {})}  # a key added since the state was written: its default
    given = {"startUp": args.start_up, "coupledEndTime": args.coupled_end_time,
             "tfmDiscard": args.tfm_discard, "tfmEndTime": args.tfm_end_time,
             "blockFrames": args.block_frames}
    for key, value in given.items():
        if value is None:
            continue
        if stored and key.endswith("EndTime") and value < stored[key] - EPS:
            flag = "--" + re.sub("([A-Z])", r"-\1", key).lower()
            raise Refused(f"{flag} {value:g}: this reproduction already runs to {stored[key]:g} s; an end "
                          "time can only be extended")
        plan[key] = value
    if getattr(args, "walls", None):
        try:
            plan["walls"] = [wall(n).name for n in args.walls.split(",")]
        except ValueError as e:
            raise Refused(f"--walls {args.walls}: {e}") from None
        if len(set(plan["walls"])) != len(plan["walls"]):
            raise Refused(f"--walls {args.walls}: a wall condition given twice")
    if not plan["coupledEndTime"] > plan["startUp"]:
        raise Refused(f"--coupled-end-time {plan['coupledEndTime']:g} s: must exceed --start-up "
                      f"{plan['startUp']:g} s (the calibration uses the frames in between)")
    if not plan["tfmEndTime"] > plan["tfmDiscard"]:
        raise Refused(f"--tfm-end-time {plan['tfmEndTime']:g} s: must exceed --tfm-discard "
                      f"{plan['tfmDiscard']:g} s")
    return plan


def dem_summed(state):
    """Whether the DEM's sums for the comparison cover its whole window (start-up to the coupled
    run's end): then the comparison needs none of its snapshots."""
    parts = state.get("compareSums", {}).get("DEM", [])
    end = state["stages"].get("coupled", {}).get("completedTo")
    return bool(parts) and end is not None and min(p["from"] for p in parts) <= state["plan"]["startUp"] + EPS \
        and max(p["to"] for p in parts) >= end - EPS


def coupled_again(state):
    """Whether a seeded reproduction runs its coupled run again here before the comparison: its
    snapshots are where the export was made, and the export's DEM sums do not cover its window."""
    st = state["stages"]
    return bool(st.get("coupled", {}).get("elsewhere")) and "compare" not in st and not dem_summed(state)


def rate(state, width, stage, planning):
    """A stage's measured wall seconds per simulated second, else the planning figure for this width."""
    segs = state["stages"].get(stage, {}).get("segments", [])
    sim = sum(s["to"] - s["from"] for s in segs)
    return sum(s["wallSeconds"] for s in segs) / sim if sim > 0 else planning * width / FULL_BED_WIDTH


def remaining(state, width, after):
    """Estimated wall seconds of the stages after `after`."""
    plan, st = state["plan"], state["stages"]
    left = 0.0
    if STAGES.index(after) < STAGES.index("coupled"):
        done = st.get("coupled", {}).get("completedTo", 0.0)
        left += max(plan["coupledEndTime"] - done, 0) * rate(state, width, "coupled", PLANNING_COUPLED)
    if coupled_again(state):
        left += plan["coupledEndTime"] * rate(state, width, "coupled", PLANNING_COUPLED)
    if STAGES.index(after) < STAGES.index("tfm"):
        # the runs go side by side, two at a time (one core each)
        behind = sorted((max(plan["tfmEndTime"] - st.get(w.stage, {}).get("completedTo", 0.0), 0)
                         * rate(state, width, w.stage, PLANNING_TFM) for w in walls(plan.get("walls"))), reverse=True)
        left += sum(behind[::2])
    return left
