"""An export of a reproduction (--export: the small results, for git) and a reproduction started
from one (--from-export). Functions of a Reproduction (launcher/ligfoam/reproduce.py)."""
import glob
import json
import os
import shutil
import time

from .packed_bed import default_restart
from .paths import BUILD, ROOT, RUN
from .reproduce_files import Refused, say, sha256
from .reproduce_plan import dem_summed
from . import tfm_restarts as restarts
from .walls import walls
from .reproduce_state import SCHEMA, refuse_other_set_up
from .reproduce_summary import analysis_script, paper_findings, write_summary


# Files of each stage that --export copies (the bulky ones, snapshots and fields, stay out).
CALIBRATION_FILES = ("calibration.json", "bins.csv", "johnsonJackson.csv", "wallCalibration",
                     "figures/figure1_scatter.png", "figures/figure2_hwZ.png")
EXPORT = {
    "calibration": CALIBRATION_FILES,
    # the same frames with the other estimator (reproduce.py other_estimator)
    "calibration-paper": CALIBRATION_FILES,
    "calibration-noise-corrected": CALIBRATION_FILES,
    "compare": ("compare.json", "report.md", "*.csv", "fig*.png"),
}
# and compare-sums/: the parts of the comparison that the state lists (compare_parts.py)


def export(r, dest):
    """Copy the small results of the stages done so far into `dest`, with paths relative to
    the reproduction folder. Reads only finished stages (each renamed into place when
    complete) and the state file (replaced whole), so it needs no lock: it may run while the
    reproduction goes on."""
    r.state = r.load()
    if r.state is None:
        raise Refused(f"--export: {r.top} is not a reproduction (no reproduce.json)")
    if "calibration" not in r.state["stages"]:
        raise Refused(f"--export: {r.top} has no calibration yet; an export holds at least the calibration")
    report, why = packed_bed_report(r)
    report = report or r.state["identity"]["packedBed"].get("report")   # a seeded one's, if not packed here
    if not report:
        raise Refused(f"--export: {why}, so the export cannot give the bed's particles and height; export "
                      "with the run dir the reproduction used (LIGFOAM_RUN_DIR)")
    replacements = [(r.top + os.sep, ""), (r.top, "."), (BUILD + os.sep, "<build>/"),
                    (ROOT + os.sep, "<source>/"), (RUN + os.sep, "<run dir>/")]
    os.makedirs(dest, exist_ok=True)
    for stage, patterns in EXPORT.items():
        for pattern in patterns:
            for src in sorted(glob.glob(os.path.join(r.top, stage, pattern))):
                rel = os.path.relpath(src, r.top)
                target = os.path.join(dest, rel)
                os.makedirs(os.path.dirname(target), exist_ok=True)
                if src.endswith((".png",)):
                    shutil.copyfile(src, target)
                    continue
                with open(src, encoding="utf-8") as f:
                    text = f.read()
                for old, new in replacements:
                    text = text.replace(old, new)
                with open(target, "w", encoding="utf-8") as f:
                    f.write(text)
    for label, parts in r.state.get("compareSums", {}).items():
        for p in parts:
            target = os.path.join(dest, p["file"])
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(os.path.join(r.top, p["file"]), encoding="utf-8") as f:
                text = f.read()
            for old, new in replacements:
                text = text.replace(old, new)
            with open(target, "w", encoding="utf-8") as f:
                f.write(text)
    for w in r.walls():   # the TFM runs' restarts at their last part edge (binary fields)
        restart = r.state["stages"].get(w.stage, {}).get("restart")
        if restart and os.path.isdir(os.path.join(r.top, restart["dir"])):
            shutil.rmtree(os.path.join(dest, restarts.FOLDER, w.stage), ignore_errors=True)
            shutil.copytree(os.path.join(r.top, restart["dir"]), os.path.join(dest, restart["dir"]))
    state = json.loads(json.dumps(r.state))
    state["identity"]["packedBed"]["report"] = report
    text = json.dumps(state, indent=1) + "\n"
    for old, new in replacements:   # e.g. the export a seeded one started from
        text = text.replace(old, new)
    with open(os.path.join(dest, "reproduce.json"), "w") as f:
        f.write(text)
    if "compare" in r.state["stages"]:   # before the README, whose block links it
        findings = paper_findings(ROOT)
        with open(os.path.join(dest, "findings.md"), "w", encoding="utf-8") as f:
            f.write(findings.markdown(findings.findings(dest)))
    write_summary(dest, r.case_name)
    say(f"exported to {dest} (README.md: its figures block rewritten, the rest kept"
        + ("; findings.md: the paper's findings next to ours" if "compare" in r.state["stages"] else "") + ")")
    figure3 = analysis_script(ROOT, "figure3")
    parent = os.path.dirname(dest)
    # once a second case is beside case 1 with one estimator (an export of case 1 alone has no figure 3)
    sets = figure3.estimator_sets(parent) if os.path.basename(dest) in figure3.CASES else {}
    if any(len(cases) > 1 for cases in sets.values()):
        written = figure3.draw(parent, os.path.join(parent, "figure3"))
        say(f"figure 3 of the cases beside it redrawn: {', '.join(os.path.relpath(w, parent) for w in written)}")


def packed_bed_report(r):
    """The particles and height of the packed bed this reproduction ran from, and None with
    the reason when the run dir holds no such bed (another run dir, or another bed there)."""
    ident = r.state["identity"]
    restart = default_restart(r.case_arg, ident["width"], ident.get("packingSeed"))
    path = os.path.join(os.path.dirname(restart), "packedBed.json")
    if not (os.path.isfile(path) and os.path.isfile(restart)):
        return None, f"no packed bed {restart} with its {os.path.basename(path)}"
    if sha256(restart) != r.state["identity"]["packedBed"].get("sha256"):
        return None, f"the packed bed {restart} is not the one this reproduction ran from (SHA-256)"
    with open(path) as f:
        report = json.load(f)
    return {k: report[k] for k in ("particles", "bedHeight") if k in report}, None


def seed(r, export_dir):
    """--from-export: this new folder gets the export's state and its calibration (and
    comparison, if it has one). Refused, with nothing written, unless the export is a
    reproduction's and of this command's set-up."""
    src = os.path.join(export_dir, "reproduce.json")
    if not os.path.isfile(src):
        raise Refused(f"--from-export {export_dir}: no reproduce.json there (`ligfoam reproduce --export DIR` "
                      "writes one)")
    if os.path.isdir(r.top) and os.listdir(r.top):
        raise Refused(f"--from-export: {r.top} is not empty; give a new folder with --out")
    with open(src) as f:
        state = json.load(f)
    if state.get("schema") != SCHEMA:
        raise Refused(f"--from-export: {src} is not a reproduction state file (schema {state.get('schema')!r})")
    st = state["stages"]
    wall = os.path.join(export_dir, "calibration", "wallCalibration")
    if "calibration" not in st or "completedTo" not in st.get("coupled", {}) or not os.path.isfile(wall):
        raise Refused(f"--from-export {export_dir}: it holds no finished coupled run and calibration "
                      "(calibration/wallCalibration and their records in reproduce.json)")
    stored = state["identity"]
    refuse_other_set_up(r.top, stored, {"case": r.case_name, "caseParameters": r.case,
                                      "width": r.args.width or stored.get("width"),
                                      "np": r.args.np or stored.get("np"),
                                      **({"packingSeed": r.args.packing_seed} if r.args.packing_seed else {})})
    os.makedirs(r.top, exist_ok=True)
    for stage in ("calibration", "calibration-paper", "calibration-noise-corrected", "compare"):
        if os.path.isdir(os.path.join(export_dir, stage)):
            shutil.copytree(os.path.join(export_dir, stage), os.path.join(r.top, stage))
    coupled = st["coupled"]
    coupled["elsewhere"] = True   # its snapshots and checkpoints stayed where it ran
    coupled.setdefault("run", "exported-" + sha256(src)[:12])
    st["calibration"]["inputs"]["coupledRun"] = coupled["run"]
    # the export rewrote the file's paths: the TFM rerun takes its A, B, Z, not its SHA-256
    st["calibration"]["wallCalibrationSha256"] = sha256(os.path.join(r.top, "calibration", "wallCalibration"))
    # The DEM's sums are kept: the comparison then needs no coupled run here. A TFM run not compared
    # yet goes on from its restart at its last part edge, with its sums up to it; one without a
    # restart there is dropped with its sums (its fields are not exported) and runs again from t = 0.
    exported_sums, sums = state.get("compareSums", {}), {}
    dem = [p for p in exported_sums.get("DEM", []) if os.path.isfile(os.path.join(export_dir, p["file"]))]
    if dem:
        sums["DEM"] = dem
    for w in walls(state["plan"].get("walls")):
        rec = st.get(w.stage)
        if "compare" in st:
            st[w.stage]["elsewhere"] = True
        elif rec is not None and restarts.restorable(state, export_dir, w):
            shutil.copytree(os.path.join(export_dir, rec["restart"]["dir"]), os.path.join(r.top, rec["restart"]["dir"]))
            rec["completedTo"] = rec["restart"]["time"]
            sums[w.label] = exported_sums.get(w.label, [])
        else:
            st.pop(w.stage, None)
    for p in (p for parts in sums.values() for p in parts):
        os.makedirs(os.path.dirname(os.path.join(r.top, p["file"])), exist_ok=True)
        shutil.copyfile(os.path.join(export_dir, p["file"]), os.path.join(r.top, p["file"]))
    state["compareSums"] = sums
    # relative to this folder: an export of this reproduction holds no absolute path
    state["seededFrom"] = {"export": os.path.relpath(export_dir, r.top),
                           "at": time.strftime("%Y-%m-%d %H:%M:%S")}
    r.state = state
    r.save()
    again = "is not run again here: its sums for the comparison are in the export" if dem_summed(state) else \
        "is run again here only when the comparison needs it"
    say(f"seeded {r.top} from {export_dir}: calibration A, B of {state['identity']['case']} kept; the coupled "
        f"run (t = 0 .. {coupled['completedTo']:g} s) {again}")
