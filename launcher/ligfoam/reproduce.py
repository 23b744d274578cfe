"""`ligfoam reproduce <case>`: one Table 2 case the paper's way, from nothing to the comparison.

Stages, each in a folder of the reproduction (default <run dir>/paper/<case>):

  packed bed     the packed bed of the width that `ligfoam run` uses, packed if missing
  coupled/       the coupled CFD-DEM run to --coupled-end-time, particle snapshots at 50 Hz
  calibration/   the wall-BC fit of the frames after --start-up, figures 1 and 2
  tfm-newBC/     twoPhaseEulerFoam with the calibrated front/rear walls, and
  tfm-JJ/        with Johnson & Jackson's, side by side (a core each) to --tfm-end-time
  compare-sums/  each source's frames summed part by part as its run gets them (compare_parts.py)
  compare/       figures 4-6 and report.md from those parts: the DEM after --start-up, the TFM
                 after --tfm-discard

The stages are here; their state and its migrations in reproduce_state.py, the plan and ETA in
reproduce_plan.py, the TFM reruns in reproduce_tfm.py (their restarts in tfm_restarts.py), the
comparison in reproduce_compare.py, --export and --from-export in
reproduce_export.py, the export's README block in reproduce_summary.py.

Running the same command again continues: each stage from its last checkpoint (the coupled run's
checkpoint/latest.json, the TFM runs' newest time directory), after a kill, a reboot or a stop at
any moment. reproduce.json holds what the reproduction is (case, its parameters, width, ranks, the
packed bed's SHA-256) and what each stage was made from; a command that would mix two
reproductions in one folder is refused, and a stage whose inputs changed (a longer coupled run, a
new calibration) is redone, its old folder kept beside it as <stage>.superseded-<n>. Later end
times extend a finished reproduction; earlier ones are refused.

--from-export DIR starts a reproduction from an export (e.g. results/paper/<case> of the repository,
on a machine where the runs behind it are gone): its calibration is taken as done, and so is its
coupled run, whose snapshots are not in an export. The TFM reruns run from that calibration, with
no packing and no coupled run; the comparison needs the DEM's snapshots, so before it the coupled
run is run again here and recalibrated. The new-BC rerun is kept if that gives the same A, B and Z
(bitwise: the same build, ranks and resumes), and redone otherwise.
"""
import fcntl
import json
import os
import shutil
import sys
import time
import uuid

from . import casefile
from .calibration import DEFAULT_ESTIMATOR, calibrate, tool_flags
from .cases import case_label, case_or_fail, dem_checked_or_fail, tfm_drag_or_fail, with_velocity
from .console import (END_TIME, FRAMES, PACKING_SEED_HELP, RANKS, START, WIDTH, cpu_seconds_in_log, fail,
                      packing_seed, progress_run, run_checked, set_end_time)
from .coupled import make_coupled_case, solver_command
from .packed_bed import default_restart, pack_bed, packed_bed_problems
from .paths import ROOT, RUN
from .reproduce_export import export as export_reproduction, seed as seed_from_export
from .reproduce_plan import PAPER_PLAN, STAGES, coupled_again, plan_of, remaining
from .reproduce_files import EPS, Refused, code_version, hms, next_log, pairs, say, set_aside, sha256
from .reproduce_state import (JJ_CURVE, SCHEMA, VERSION, migrate_calibration_inputs, migrate_tfm_inputs,
                              migrated_case, refuse_other_set_up, tfm_settings)
from .reproduce_compare import compare_stage, sum_dem
from .reproduce_tfm import tfm
from .walls import walls


class Reproduction:
    """One reproduction folder: its state file, its lock and its stages."""

    def __init__(self, top, case_name, args):
        self.top = os.path.abspath(top)
        self.case_name = case_label(case_name)   # a shipped name, or a case file's name
        self.case = case_or_fail(case_name)
        self.case_arg = case_name
        self.own_flags = casefile.tool_options(case_name)
        self.args = args
        self.state_path = os.path.join(self.top, "reproduce.json")
        self.lock_file = None

    # ---- the state ---------------------------------------------------------------------------

    def identity(self, restart):
        seed = {"packingSeed": self.packing_seed} if self.packing_seed else {}   # the default packing: none
        return {"case": self.case_name, "caseParameters": self.case, "width": self.width, "np": self.np, **seed,
                "packedBed": {"sha256": sha256(restart) if restart else None}}

    def load(self):
        if not os.path.isfile(self.state_path):
            return None
        with open(self.state_path) as f:
            state = json.load(f)
        if state.get("schema") != SCHEMA:
            raise Refused(f"{self.state_path}: not a reproduction state file (schema {state.get('schema')!r})")
        return state

    def walls(self):
        """The plan's TFM wall conditions (walls.py), the calibrated one first."""
        return walls(self.state["plan"].get("walls"))   # a plan stored before it had walls: the default

    def save(self):
        tmp = self.state_path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.state, f, indent=1)
            f.write("\n")
        os.replace(tmp, self.state_path)

    def lock(self):
        """Held by this command and every solver it starts (they inherit the descriptor), so a
        second command in the same folder is refused while anything of the first still runs."""
        self.lock_file = open(os.path.join(self.top, "reproduce.lock"), "a")
        try:
            fcntl.flock(self.lock_file, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise Refused(f"{self.top}: another `ligfoam reproduce`, or a solver it started, is still running "
                          "there (reproduce.lock is held); wait for it or stop it first") from None

    def start(self):
        os.makedirs(self.top, exist_ok=True)
        stored = self.load()
        if stored is None and any(n not in ("reproduce.lock",) for n in os.listdir(self.top)):
            raise Refused(f"{self.top} exists and is not a reproduction (no reproduce.json); choose another --out")
        self.lock()
        # width and ranks: as given, else as stored (so the bare command continues), else the case's
        # own width and 2 ranks
        given = stored["identity"] if stored else {}
        self.width = self.args.width or given.get("width") or self.case["box"][0]
        self.np = self.args.np or given.get("np") or 2
        self.packing_seed = self.args.packing_seed or given.get("packingSeed")
        self.bed = dem_checked_or_fail(casefile.narrowed(self.case, self.width), self.case_arg)
        tfm_drag_or_fail(self.bed, self.case_arg)
        if stored is not None:
            # before packing: a command for another width must not pack a bed only to be refused
            refuse_other_set_up(self.top, stored["identity"], {k: v for k, v in self.identity(None).items()
                                                          if k != "packedBed"})
        # a coupled run done where an export was made needs no packed bed until it is run again here
        deferred = stored is not None and stored["stages"].get("coupled", {}).get("elsewhere") \
            and self.bed["U_mf"] is not None
        restart = None if deferred else self.packed_bed()
        ident = self.identity(restart) if restart else \
            {**self.identity(None), "packedBed": {"sha256": stored["identity"]["packedBed"]["sha256"]}}
        if stored is not None:
            refuse_other_set_up(self.top, stored["identity"], ident)
            self.state = stored
        else:
            self.state = {"schema": SCHEMA, "version": VERSION, "identity": ident, "plan": None, "stages": {}}
        if stored is not None:
            migrate_tfm_inputs(self.state, migrated_case(stored["identity"]["caseParameters"]))
        self.state["identity"]["caseParameters"] = self.case  # a stored one in its current form
        self.state["plan"] = plan_of(stored["plan"] if stored else None, self.args)
        self.save()
        self.restart = restart
        self.bed = with_velocity(self.bed, restart)

    def redo_coupled(self):
        """Run the coupled stage of a seeded reproduction again here, from the packed bed the
        export's run started from (refused if this machine packs another)."""
        if self.restart is None:
            restart = self.packed_bed()
            want, have = self.state["identity"]["packedBed"]["sha256"], sha256(restart)
            if have != want:
                raise Refused(f"the packed bed {restart} (SHA-256 {have[:12]}...) is not the one the "
                              f"exported coupled run started from ({want[:12]}...): this machine packs another bed, "
                              "so the export's calibration cannot be continued here; start a reproduction of its "
                              "own (a new --out, without --from-export)")
            self.restart = restart
        old = self.state["stages"]["coupled"]
        previous = {k: v for k, v in old.items() if k not in ("elsewhere", "previous")}
        self.state["stages"]["coupled"] = {"segments": [], "previous": previous}
        self.save()
        self.coupled()

    # ---- the stages ------------------------------------------------------------------------------

    def packed_bed(self):
        restart = default_restart(self.case_arg, self.width, self.packing_seed)
        if os.path.isfile(restart):
            problems = packed_bed_problems(restart, self.bed)
            if problems:
                raise Refused("the packed bed is not this reproduction's:\n" + "\n".join(problems))
            say(f"packed bed: {restart} (existing)")
            return restart
        say(f"packed bed: {restart} missing, packing it (about 10-20 min for the full bed on 2 ranks)")
        t0 = time.time()
        pack_bed(os.path.dirname(restart), self.np, self.bed, casefile.resolve(self.case_arg),
                 packing_seed=self.packing_seed)
        say(f"packed bed: done in {hms(time.time() - t0)}")
        return restart

    def coupled(self):
        plan = self.state["plan"]
        rec = self.state["stages"].setdefault("coupled", {"segments": []})
        out, end = os.path.join(self.top, "coupled"), plan["coupledEndTime"]
        if rec.get("elsewhere"):
            if rec["completedTo"] >= end - EPS:
                say(f"coupled: done to t = {rec['completedTo']:g} s where the export was made (its snapshots are "
                    "not here; " + ("it runs again here before the comparison)" if coupled_again(self.state)
                                    else "the export's sums of them are, for the comparison)"))
                return
            say(f"coupled: to extend it to t = {end:g} s it runs again here (its checkpoint is not in the export)")
            self.redo_coupled()
            return
        if rec.get("completedTo", -1.0) >= end - EPS:
            say(f"coupled: done to t = {rec['completedTo']:g} s")
            sum_dem(self)
            return
        manifest = os.path.join(out, "checkpoint", "latest.json")
        if os.path.isdir(out) and not os.path.isfile(manifest):
            aside = set_aside(out, "no-checkpoint")
            say(f"coupled: {out} stopped before its first checkpoint; moved to {aside}, starting again")
        if not os.path.isdir(out):
            partial = out + ".partial"
            shutil.rmtree(partial, ignore_errors=True)
            make_coupled_case(self.bed, partial, end, self.restart, self.np)
            os.rename(partial, out)
            rec["run"] = uuid.uuid4().hex[:12]   # what its calibration was made from
            cmd, log, t_from = solver_command(self.np), "log.ligfoamCoupledFoam", 0.0
        else:
            with open(manifest) as f:
                c = json.load(f)
            t_from = float(c["time"])
            set_end_time(out, end)
            cmd, log = solver_command(c["nProcs"], "-resume"), next_log(out, "log.ligfoamCoupledFoam")
        say(f"coupled: t = {t_from:g} -> {end:g} s on {self.np} rank(s); after it about "
            f"{hms(remaining(self.state, self.width, 'coupled'))} of TFM reruns")
        segment = self.open_segment(rec, t_from, log, out)
        wall = progress_run(cmd, out, log, end, "coupled CFD-DEM", pass_fds=(self.lock_file.fileno(),),
                               eta_after=remaining(self.state, self.width, "coupled"),
                               on_progress=lambda sim, wall: self.advance(segment, sim, wall))
        self.close_segment(segment, end, wall)
        rec["completedTo"] = end
        self.save()
        sum_dem(self)

    def compare_flags(self):
        """ligfoam-compare's flags of the case file's [compare] (the comparison and its parts)."""
        return tool_flags(self.bed, "compare", self.own_flags["compare"])

    # A segment is one solver process. Its record is kept up to date while it runs (every minute),
    # so one ended by a kill or the end of a session still counts in the wall time: the next
    # command marks it interrupted, its end at the checkpoint it was resumed from.
    def open_segment(self, rec, t_from, log, case_dir):
        for s in rec["segments"]:
            if s.pop("open", False):
                s.pop("saved", None)
                s["interrupted"] = True
                s["to"] = min(s["to"], t_from)
                s.setdefault("dir", os.path.relpath(case_dir, self.top))
                self.read_cpu(s)
        segment = {"from": t_from, "to": t_from, "wallSeconds": 0.0, "solverCpuSeconds": 0.0, "log": log,
                   "code": code_version(ROOT), "open": True, "saved": 0.0,
                   "dir": os.path.relpath(case_dir, self.top)}
        rec["segments"].append(segment)
        self.save()
        return segment

    def advance(self, segment, sim, wall):
        segment["to"], segment["wallSeconds"] = sim, round(wall, 1)
        self.read_cpu(segment)
        if wall - segment["saved"] >= 60:
            segment["saved"] = wall
            self.save()

    def close_segment(self, segment, end, wall):
        segment.pop("open", None)
        segment.pop("saved", None)
        segment["to"], segment["wallSeconds"] = end, round(wall, 1)
        self.read_cpu(segment)

    def read_cpu(self, segment):
        cpu = cpu_seconds_in_log(os.path.join(self.top, segment["dir"], segment["log"]))
        if cpu is not None:
            segment["solverCpuSeconds"] = cpu

    def short_stage(self, stage, inputs, product):
        """A stage that runs in minutes (calibration, compare): None when it is done with these
        inputs, else its empty <stage>.partial folder, the old result moved aside if its inputs
        differed."""
        out = os.path.join(self.top, stage)
        if self.state["stages"].get(stage, {}).get("inputs") == inputs and os.path.isfile(os.path.join(out, product)):
            say(f"{stage}: done ({os.path.join(out, product)})")
            return None
        if os.path.exists(out):
            say(f"{stage}: its inputs changed (now {inputs}); the old one moved to {set_aside(out, 'superseded')}")
        partial = out + ".partial"
        shutil.rmtree(partial, ignore_errors=True)
        return partial

    def refuse_recalibration_elsewhere(self, inputs):
        """A seeded folder's calibration made with other options cannot be redone before its
        coupled run is here again: refused, naming the options, with the export's calibration kept."""
        st = self.state["stages"]
        rec = st.get("calibration")
        if not st["coupled"].get("elsewhere") or rec is None or rec.get("inputs") == inputs:
            return
        had, have = dict(pairs(rec["inputs"].get("options", []))), dict(pairs(inputs["options"]))
        changed = [f"{k} {had.get(k, '(default)')} -> {have.get(k, '(default)')}"
                   for k in sorted(set(had) | set(have)) if had.get(k) != have.get(k)]
        raise Refused(f"calibration: the exported calibration was made with other options ({'; '.join(changed) or inputs}), "
                      "and this folder does not hold the particle snapshots to redo it (they stayed where the export "
                      "was made); give the case file the export's options back, or start a reproduction of its own "
                      "(a new --out, without --from-export)")

    def calibration(self):
        plan, st = self.state["plan"], self.state["stages"]
        options = dict(pairs(self.own_flags["calibration"]))
        options.setdefault("--estimator", DEFAULT_ESTIMATOR)   # explicit, so that a default's change is an input's
        if plan["blockFrames"] is not None:
            options["--block-frames"] = str(plan["blockFrames"])
        inputs = {"coupledTo": st["coupled"]["completedTo"], "startUp": plan["startUp"],
                  "options": [x for kv in sorted(options.items()) for x in kv]}
        if st["coupled"].get("run"):  # absent in states written before runs had one
            inputs["coupledRun"] = st["coupled"]["run"]
        inputs["jjCurve"] = tfm_settings(self.bed, JJ_CURVE)
        if migrate_calibration_inputs(self.state, inputs, self.bed):
            self.save()
        rec = st.get("calibration")
        if st["coupled"].get("elsewhere") and rec is not None and rec["inputs"] != inputs \
                and {**rec["inputs"], "jjCurve": inputs["jjCurve"]} == inputs:
            say("calibration: the export's, kept (its A and B do not depend on [tfm]); its Johnson & Jackson curve "
                "has the export's [tfm] closures until the coupled run is here again and it is redone")
            return
        self.refuse_recalibration_elsewhere(inputs)
        flags = dict(pairs(tool_flags(self.bed, "calibration", self.own_flags["calibration"])), **options)
        partial = self.short_stage("calibration", inputs, "calibration.json")
        if partial is not None:
            self.calibrate_into(partial, "calibration", inputs, flags)
        self.other_estimator(inputs, flags)

    def calibrate_into(self, partial, stage, inputs, flags):
        plan, st = self.state["plan"], self.state["stages"]
        t0 = time.time()
        say(f"{stage}: the frames of t = {plan['startUp']:g} .. {inputs['coupledTo']:g} s, "
            f"estimator {flags['--estimator']}")
        calibrate(os.path.join(self.top, "coupled", "particles.h5"), partial,
                  [x for kv in flags.items() for x in kv], plan["startUp"])
        run_checked([sys.executable, os.path.join(ROOT, "analysis", "scripts", "plot_calibration.py"), partial,
                     "-o", os.path.join(partial, "figures"), "--labels", self.case_name], "calibration figures")
        out = os.path.join(self.top, stage)
        os.rename(partial, out)
        st[stage] = {"inputs": inputs, "wallSeconds": round(time.time() - t0, 1), "code": code_version(ROOT),
                     "wallCalibrationSha256": sha256(os.path.join(out, "wallCalibration"))}
        self.save()

    def other_estimator(self, inputs, flags):
        """The same frames with the other estimator, in calibration-<estimator>/ (the paper's beside
        the default): figure 3 and its findings are drawn both ways. The TFM reruns take the
        calibration's A and B."""
        other = "paper" if flags["--estimator"] != "paper" else "noise-corrected"
        if self.state["stages"]["coupled"].get("elsewhere") or \
                not os.path.isfile(os.path.join(self.top, "coupled", "particles.h5")):
            return
        flags = {**flags, "--estimator": other}
        options = {**dict(pairs(inputs["options"])), "--estimator": other}
        inputs = {**inputs, "options": [x for kv in sorted(options.items()) for x in kv]}
        partial = self.short_stage(f"calibration-{other}", inputs, "calibration.json")
        if partial is not None:
            self.calibrate_into(partial, f"calibration-{other}", inputs, flags)

    def run(self, until):
        t0 = time.time()
        say(f"{self.case_name} in {self.top}: plan {json.dumps(self.state['plan'])}; "
            f"estimated {hms(remaining(self.state, self.width, 'packed bed'))} of runs left")
        for stage in STAGES[1:]:
            run_stage = {"tfm": tfm, "compare": compare_stage}.get(stage) or getattr(Reproduction, stage)
            run_stage(self)
            if stage == until:
                say(f"stopped after {stage} (--until)")
                break
        say(f"done in {hms(time.time() - t0)}: {self.top}")


def add_arguments(p):
    """The options of `ligfoam reproduce`, checked by the launcher's argparse types."""
    p.add_argument("case", help="a shipped case (ligfoam cases lists them) or the path of a .toml case file")
    p.add_argument("--out", help="reproduction folder (default <run dir>/paper/<case>); the same folder continues it")
    p.add_argument("--np", type=RANKS, help="MPI ranks of the packing and the coupled run (default 2)")
    p.add_argument("--width", type=WIDTH, help="bed width [m]; the particle count scales with it (default: the "
                   "case's, 0.15 for the paper's cases)")
    p.add_argument("--packing-seed", type=packing_seed, help=PACKING_SEED_HELP + "; the folder is then "
                   "<run dir>/paper/<case>-seed<N> by default")
    p.add_argument("--start-up", type=START, help=f"DEM start-up left out of the calibration and comparison [s] "
                   f"(default {PAPER_PLAN['startUp']:g})")
    p.add_argument("--coupled-end-time", type=END_TIME, help=f"end of the coupled run [s] (default "
                   f"{PAPER_PLAN['coupledEndTime']:g}: the paper's 10 s of data)")
    p.add_argument("--tfm-discard", type=START, help=f"TFM start-up left out of the comparison [s] (default "
                   f"{PAPER_PLAN['tfmDiscard']:g})")
    p.add_argument("--tfm-end-time", type=END_TIME, help=f"end of the TFM reruns [s] (default "
                   f"{PAPER_PLAN['tfmEndTime']:g}: the paper's 55 s of averages)")
    p.add_argument("--block-frames", type=FRAMES, help="bootstrap block of the calibration [frames] (default: "
                   "the case file's [calibration] block_frames)")
    p.add_argument("--walls", metavar="A,B,...", help="the TFM reruns' front and rear wall conditions, "
                   f"folders of cases/tfm/variants (default {','.join(PAPER_PLAN['walls'])}: the paper's; "
                   "also LB, Li & Benyahia's); they run two at a time")
    p.add_argument("--until", choices=STAGES[1:], help="stop after this stage")
    p.add_argument("--from-export", metavar="DIR", help="start a new reproduction folder from an export (e.g. "
                   "results/paper/<case>): its calibration is kept and the TFM reruns run from it; the coupled run "
                   "is run again here only before the comparison")
    p.add_argument("--export", metavar="DIR", help="only copy the small results of the stages done so far "
                   "(calibration, comparison, figures, reproduce.json) into DIR with relative paths, and write "
                   "the figures block of DIR/README.md; runs nothing, so it may be used while a reproduction runs")


def main(args):
    name = case_label(args.case)
    top = args.out or os.path.join(RUN, "paper", name + (f"-seed{args.packing_seed}" if args.packing_seed else ""))
    r = Reproduction(top, args.case, args)
    try:
        if args.export:
            export_reproduction(r, os.path.abspath(args.export))
            return
        if args.from_export:
            seed_from_export(r, os.path.abspath(args.from_export))
        r.start()
        r.run(args.until)
    except Refused as e:
        fail(f"reproduce {args.case}: {e}")
