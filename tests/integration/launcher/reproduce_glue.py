#!/usr/bin/python3
"""The `ligfoam reproduce` glue on a tiny bed (0.01 m wide, 4,641 spheres, a few tenths of a second):

  1. the coupled stage alone (--until coupled): the state file records it;
  2. the whole reproduction, killed (its process group, as the end of a session does) while the
     TFM reruns run, then the same command again: the TFM runs continue from their newest write,
     and their field snapshots have every frame once, in order;
  3. a later coupled end time: the coupled run continues from where it ended, the calibration,
     the new-BC rerun and the comparison are redone (the old ones kept aside), the JJ rerun is not,
     and they use the case file's options as the command read them at its start, though the file
     is edited while the coupled run goes on;
     and `ligfoam run --resume --end-time` extends a finished run (or says why it cannot);
  4. what must be refused: another rank count, an earlier end time, a folder that is not a
     reproduction, a second command while the first still runs;
  5. --export (while the folder is locked: it only reads; refused from a run dir without its
     packed bed), and the committed-results check on
     what it wrote: it passes, and fails once a figure the README states is changed;
  6. --from-export: the TFM reruns of a new folder from an export's calibration, no coupled run;
     with the export's DEM sums the comparison needs none either (its DEM entry is the export's);
     without them the comparison runs the coupled run again first, and recalibrates: the new-BC
     rerun is kept if A, B and Z come out the same, and redone otherwise; the JJ rerun is kept.
     Seeded with other [calibration] options, the calibration is refused (its snapshots are not
     there), and the export's is kept;
  7. the [tfm] settings: a state stored before the TFM reruns' (and the calibration's JJ curve's)
     inputs held them, and the comparison's the runs it compared, keeps its stages; a changed [tfm] redoes both TFM runs, the calibration (its
     JJ curve) and the comparison, not the coupled run; an export made with the old [tfm] seeds a
     folder for the new one, its calibration kept until its coupled run is there to redo it.

usage: reproduce_glue.py <build/bin/ligfoam> <work dir> <check_results.py>
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

errors = []


def check(ok, what):
    if not ok:
        errors.append(what)
        print(f"FAIL: {what}", flush=True)


def main():
    ligfoam, work, checker = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, LIGFOAM_RUN_DIR=work)
    # a user's case file: case 1 with two options of the calibration and the comparison changed
    case_file = os.path.join(work, "glue_case.toml")
    with open(case_file, "w") as f:
        f.write('base = "case1"\n[calibration]\nmin_bin_points = 20\n[compare]\nprofile_height = 0.03\n')
    top = os.path.join(work, "paper", "glue_case")
    base = ["reproduce", case_file, "--width", "0.01", "--np", "2", "--start-up", "0.05", "--tfm-discard", "0.1",
            "--block-frames", "2"]

    def run(*args, expect_ok=True):
        r = subprocess.run([ligfoam, *args], env=env, capture_output=True, text=True)
        if expect_ok and r.returncode != 0:
            sys.exit(f"FAIL: ligfoam {' '.join(args)} exited {r.returncode}:\n{r.stdout[-4000:]}\n{r.stderr[-4000:]}")
        return r

    def state():
        with open(os.path.join(top, "reproduce.json")) as f:
            return json.load(f)

    # 1. the packed bed and the coupled stage alone
    run(*base, "--coupled-end-time", "0.2", "--tfm-end-time", "0.4", "--until", "coupled")
    s = state()
    check(s["stages"]["coupled"]["completedTo"] == 0.2, f"coupled completedTo {s['stages']['coupled']}")
    check("calibration" not in s["stages"], "--until coupled went on to the calibration")
    check(s["identity"]["np"] == 2 and s["identity"]["width"] == 0.01, f"identity {s['identity']}")

    # 2. the rest, killed while the TFM reruns run, then continued by the same command
    proc = subprocess.Popen([ligfoam, *base], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    deadline = time.time() + 600
    killed_at = None
    while time.time() < deadline and proc.poll() is None:
        time.sleep(1)
        times = [newest_time(os.path.join(top, f"tfm-{v}")) for v in ("newBC", "JJ")]
        if all(t is not None and t >= 0.2 for t in times):
            os.killpg(proc.pid, signal.SIGKILL)
            killed_at = times
            break
    proc.wait()
    check(killed_at is not None, "the TFM reruns did not both reach a write at t >= 0.2 s before the run ended")
    time.sleep(1)  # the killed solvers' lock is released as they go
    r = run(*base)
    s = state()
    for v in ("newBC", "JJ"):
        segs = s["stages"][f"tfm-{v}"]["segments"]
        check(len(segs) == 2 and segs[0].get("interrupted") and segs[1]["from"] >= 0.2 - 1e-9,
              f"tfm-{v} segments after the kill: {segs}")
        with h5py.File(os.path.join(top, f"tfm-{v}", "fieldSnapshots.h5"), "r") as f:
            t = f["frames/time"][:]
        expected = np.round(np.arange(1, 41) * 0.01, 10)   # case 1's [tfm] frame_rate, 100 Hz
        check(len(t) == 40 and np.allclose(t, expected, atol=1e-9),
              f"tfm-{v} field snapshot times after the resume: {list(t)}")
    check(os.path.isfile(os.path.join(top, "compare", "report.md")), "no compare/report.md")
    check("ETA" in r.stdout, "no ETA in the output")

    # 3. extended: the coupled run goes on, what depends on it is redone, the JJ rerun is kept
    #    The case file is edited while the coupled run goes on: the later stages keep the options
    #    the command read at its start (checked below: min_bin_points 20, profile height 0.03 m).
    jj_segments = s["stages"]["tfm-JJ"]["segments"]
    coupled_dir = os.path.join(top, "coupled")
    logs_before = set(os.listdir(coupled_dir))
    proc = subprocess.Popen([ligfoam, *base, "--coupled-end-time", "0.3"], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 300
    while time.time() < deadline and proc.poll() is None and \
            not any(n.startswith("log.ligfoamCoupledFoam.") for n in set(os.listdir(coupled_dir)) - logs_before):
        time.sleep(0.2)
    with open(case_file) as f:
        case_text = f.read()
    edited_while_coupled = proc.poll() is None
    with open(case_file, "w") as f:
        f.write(case_text.replace("min_bin_points = 20", "min_bin_points = 25")
                .replace("profile_height = 0.03", "profile_height = 0.04"))
    out, _ = proc.communicate()
    with open(case_file, "w") as f:
        f.write(case_text)
    check(edited_while_coupled, "the extension ended before its coupled run started: the case file was not edited under it")
    if proc.returncode != 0:
        sys.exit(f"FAIL: the extension with the case file edited under it exited {proc.returncode}:\n{out[-4000:]}")
    s = state()
    segs = s["stages"]["coupled"]["segments"]
    check(len(segs) == 2 and abs(segs[1]["from"] - 0.2) < 1e-9 and segs[1]["to"] == 0.3,
          f"coupled segments after the extension: {segs}")
    with h5py.File(os.path.join(top, "coupled", "particles.h5"), "r") as f:
        t = f["frames/time"][:]
    check(len(t) == 16 and np.allclose(t, np.arange(16) * 0.02), f"particle snapshot times {list(t)}")
    for stage in ("calibration", "tfm-newBC", "compare"):
        check(os.path.isdir(os.path.join(top, f"{stage}.superseded-1")), f"{stage} was not redone (no superseded-1)")
    check(not os.path.exists(os.path.join(top, "tfm-JJ.superseded-1")), "the JJ rerun was redone")
    check(s["stages"]["tfm-JJ"]["segments"] == jj_segments, "the JJ rerun's segments changed")
    cal = json.load(open(os.path.join(top, "calibration", "calibration.json")))
    check(cal["frames"] == 13, f"calibration of {cal['frames']} frames, expected the 13 of 0.06 .. 0.3 s")
    o = cal["options"]
    check(o["minPointsPerBin"] == 20 and o["bootstrapBlockFrames"] == 2 and o["slabs"] == 6,
          f"calibration options {o}: expected the case file's min_bin_points 20, the command's block of 2 frames "
          "and case 1's 6 slabs")
    cmp_options = json.load(open(os.path.join(top, "compare", "compare.json")))["options"]
    check(cmp_options["profileHeight_m"] == 0.03, f"compare options {cmp_options}: expected profile height 0.03 m")

    # 3b. `ligfoam run --resume --end-time` on a copy of the finished coupled run: extended, not ignored
    copy = os.path.join(work, "run-extended")
    shutil.copytree(os.path.join(top, "coupled"), copy)
    r = run("run", "case1", "--resume", "--out", copy, "--end-time", "0.34")
    check("end time 0.3 -> 0.34 s" in r.stdout, f"run --resume --end-time 0.34 did not say it extends: {r.stdout[-500:]}")
    with h5py.File(os.path.join(copy, "particles.h5"), "r") as f:
        t = f["frames/time"][:]
    check(len(t) == 18 and abs(t[-1] - 0.34) < 1e-9, f"the extended run's frames end at {t[-1]} s ({len(t)} frames)")
    for args, reason in ((("--end-time", "0.3"), r"last checkpoint is at t = 0\.34 s; give a later end time"),
                         ((), r"has reached its end time, t = 0\.34 s; give --end-time to extend it")):
        r = run("run", "case1", "--resume", "--out", copy, *args, expect_ok=False)
        check(r.returncode != 0 and re.search(reason, r.stderr), f"run --resume {args}: {r.stderr[-300:]!r}")

    # 4. refusals, each with its reason, and the folder left as it was
    before = json.dumps(state(), sort_keys=True)
    for args, reason in (((*base[:4], "--np", "1", *base[6:]), r"another set-up .*np"),
                         (("reproduce", case_file, "--width", "0.02"), r"another set-up .*width"),
                         ((*base, "--coupled-end-time", "0.25"), r"can only be extended"),
                         (("reproduce", "case1", "--width", "0.01", "--out", os.path.join(work, "packedBed-w0.01")),
                          r"is not a reproduction")):
        r = run(*args, expect_ok=False)
        check(r.returncode != 0 and re.search(reason, r.stderr),
              f"ligfoam {' '.join(args)}: exit {r.returncode}, stderr {r.stderr[-500:]!r} (expected /{reason}/)")
    check(not os.path.exists(os.path.join(work, "packedBed-w0.02")),
          "a command for another width packed a bed before it was refused")
    holder = subprocess.Popen([sys.executable, "-c", "import fcntl,sys,time; f=open(sys.argv[1],'a'); "
                               "fcntl.flock(f, fcntl.LOCK_EX); print('locked', flush=True); time.sleep(60)",
                               os.path.join(top, "reproduce.lock")], stdout=subprocess.PIPE, text=True)
    holder.stdout.readline()
    r = run(*base, expect_ok=False)
    holder.kill()
    check(r.returncode != 0 and "still running" in r.stderr, f"a held lock: exit {r.returncode}, {r.stderr[-300:]!r}")
    check(json.dumps(state(), sort_keys=True) == before, "a refused command changed reproduce.json")

    # 5. export and the committed-results check on it, then with a README figure changed; first an
    #    export from a run dir without the reproduction's packed bed: refused, nothing written
    elsewhere = os.path.join(work, "elsewhere", "glue_case")
    r = subprocess.run([ligfoam, "reproduce", case_file, "--out", top, "--export", elsewhere],
                       env=dict(env, LIGFOAM_RUN_DIR=os.path.join(work, "another-run-dir")), capture_output=True, text=True)
    check(r.returncode != 0 and "no packed bed" in r.stderr and not os.path.exists(elsewhere),
          f"an export without its packed bed: exit {r.returncode}, {r.stderr[-300:]!r}, wrote {os.path.exists(elsewhere)}")
    dest = os.path.join(work, "results", "paper", "glue_case")
    holder = subprocess.Popen([sys.executable, "-c", "import fcntl,sys,time; f=open(sys.argv[1],'a'); "
                               "fcntl.flock(f, fcntl.LOCK_EX); print('locked', flush=True); time.sleep(60)",
                               os.path.join(top, "reproduce.lock")], stdout=subprocess.PIPE, text=True)
    holder.stdout.readline()
    run("reproduce", case_file, "--export", dest)  # read-only: works while a reproduction holds the lock
    holder.kill()
    r = subprocess.run([sys.executable, checker, os.path.join(work, "results", "paper")], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"check_results on the export failed:\n{r.stdout}\n{r.stderr}")
    readme = os.path.join(dest, "README.md")
    with open(readme) as f:
        text = f.read()
    with open(readme, "w") as f:
        f.write(re.sub(r"(particle frames in the calibration window \| )(\d+)", lambda m: m.group(1) + "99", text))
    r = subprocess.run([sys.executable, checker, os.path.join(work, "results", "paper")], capture_output=True,
                       text=True)
    check(r.returncode != 0 and "README" in r.stdout + r.stderr,
          f"check_results passed a README whose frame count was changed:\n{r.stdout}\n{r.stderr}")

    # 6. --from-export: an export taken after the calibration (as while the TFM reruns run) seeds a
    #    new folder on "another machine": the TFM reruns run from its calibration with no coupled
    #    run; the comparison then runs the coupled run again here and recalibrates
    early = os.path.join(work, "results-early", "glue_case")
    shutil.copytree(dest, early)
    shutil.rmtree(os.path.join(early, "compare"))
    os.remove(os.path.join(early, "findings.md"))
    with open(os.path.join(early, "reproduce.json")) as f:
        exported = json.load(f)
    for stage in ("compare", "tfm-newBC", "tfm-JJ"):
        exported["stages"].pop(stage)
    with open(os.path.join(early, "reproduce.json"), "w") as f:
        json.dump(exported, f)
    # an export with the DEM's sums for the comparison: a folder seeded from it compares with no
    # coupled run here, from those sums; the others below are seeded from one without them
    early_sums = early + "-with-sums"
    shutil.copytree(early, early_sums)
    shutil.rmtree(os.path.join(early, "compare-sums"))
    exported.pop("compareSums")
    with open(os.path.join(early, "reproduce.json"), "w") as f:
        json.dump(exported, f)
    seeded_sums = os.path.join(work, "seeded-with-sums")
    # its TFM reruns to 1 s: their part ends on a batch edge, where a run's restart is kept
    r = run("reproduce", case_file, "--from-export", early_sums, "--out", seeded_sums, "--tfm-end-time", "1")
    check("is not run again here" in r.stdout and not os.path.exists(os.path.join(seeded_sums, "coupled")),
          f"seeded with the DEM's sums, the coupled run ran again: {r.stdout[-600:]}")
    with open(os.path.join(dest, "compare", "compare.json")) as f:
        dem_there = [{k: v for k, v in x.items() if k not in ("case", "path")} for x in json.load(f)["sources"]
                     if x.get("label") == "DEM"]   # the snapshots' path, made relative by the export
    with open(os.path.join(seeded_sums, "compare", "compare.json")) as f:
        dem_here = [{k: v for k, v in x.items() if k not in ("case", "path")} for x in json.load(f)["sources"]
                    if x.get("label") == "DEM"]
    check(len(dem_here) == 1 and dem_here == dem_there,
          "the comparison from the export's DEM sums differs from the export's in its DEM entry")
    #    an export taken while the TFM reruns run (their part to 1 s summed, not compared): a folder
    #    seeded from it goes on from their restarts at 1 s, and its comparison to 1.2 s is the one of
    #    the folder the export was taken from, continued there; so are the field frames
    mid_run = os.path.join(work, "results-mid-run", "glue_case")
    run("reproduce", case_file, "--out", seeded_sums, "--export", mid_run)
    with open(os.path.join(mid_run, "reproduce.json")) as f:
        exported_mid = json.load(f)
    exported_mid["stages"].pop("compare")
    shutil.rmtree(os.path.join(mid_run, "compare"))
    with open(os.path.join(mid_run, "reproduce.json"), "w") as f:
        json.dump(exported_mid, f)
    restored = os.path.join(work, "seeded-mid-run")
    run("reproduce", case_file, "--from-export", mid_run, "--out", restored, "--tfm-end-time", "1.2")
    run("reproduce", case_file, "--out", seeded_sums, "--tfm-end-time", "1.2")
    for v in ("newBC", "JJ"):
        check(os.path.isfile(os.path.join(restored, f"tfm-{v}", "log.restore")),
              f"tfm-{v} of the folder seeded mid-run was not restored from its restart")
        with h5py.File(os.path.join(restored, f"tfm-{v}", "fieldSnapshots.h5"), "r") as f:
            t_here, a_here = f["frames/time"][:], f["fields/alpha_s"][:]
        with h5py.File(os.path.join(seeded_sums, f"tfm-{v}", "fieldSnapshots.h5"), "r") as f:
            t_there = f["frames/time"][:]
            a_there = f["fields/alpha_s"][:][t_there >= 1.0 - 1e-9]
        check(np.allclose(t_here, np.arange(100, 121) * 0.01, atol=1e-9) and np.array_equal(a_here, a_there),
              f"tfm-{v} restored: frames at {list(t_here)}, alpha_s the continued run's: "
              f"{a_here.shape == a_there.shape and np.array_equal(a_here, a_there)}")
    # all but the snapshot files' paths, which name the folders and the exported parts
    with open(os.path.join(restored, "compare", "compare.json")) as f:
        here = [{k: v for k, v in x.items() if k not in ("case", "path")} for x in json.load(f)["sources"]]
    with open(os.path.join(seeded_sums, "compare", "compare.json")) as f:
        there = [{k: v for k, v in x.items() if k not in ("case", "path")} for x in json.load(f)["sources"]]
    check(here == there, "the comparison of the folder seeded mid-run differs from the continued one's")
    # seeded with other [calibration] options: refused at the calibration (its snapshots are not
    # here), naming the option, and the export's calibration kept as it was
    other_case = os.path.join(work, "glue_case_other", "glue_case.toml")
    os.makedirs(os.path.dirname(other_case))
    with open(case_file) as f:
        other_text = f.read().replace("min_bin_points = 20", "min_bin_points = 25")
    with open(other_case, "w") as f:
        f.write(other_text)
    other = os.path.join(work, "seeded-other")
    r = run("reproduce", other_case, "--from-export", early, "--out", other, "--until", "tfm", expect_ok=False)
    check(r.returncode != 0 and "--min-bin-points 20 -> 25" in r.stderr and "Traceback" not in r.stderr,
          f"seeded with other calibration options: exit {r.returncode}, {r.stderr[-500:]!r}")
    check(os.path.isfile(os.path.join(other, "calibration", "wallCalibration"))
          and not os.path.exists(os.path.join(other, "calibration.superseded-1")),
          f"the refused recalibration moved the export's calibration: {sorted(os.listdir(other))}")
    seeded = os.path.join(work, "seeded")
    r = run("reproduce", case_file, "--from-export", early, "--out", seeded, "--until", "tfm")
    s = state_of(seeded)
    check(not os.path.exists(os.path.join(seeded, "coupled")), "a seeded reproduction ran the coupled stage before the TFM")
    check(all(s["stages"][f"tfm-{v}"].get("completedTo") == 0.4 for v in ("newBC", "JJ")),
          f"seeded TFM reruns: {[s['stages'].get(f'tfm-{v}') for v in ('newBC', 'JJ')]}")
    check(coefficients(os.path.join(seeded, "tfm-newBC", "constant", "wallCalibration"))
          == coefficients(os.path.join(early, "calibration", "wallCalibration")),
          "the seeded new-BC rerun does not use the export's A, B, Z")
    r = run("reproduce", case_file, "--out", seeded)
    s = state_of(seeded)
    with h5py.File(os.path.join(seeded, "coupled", "particles.h5"), "r") as f:
        t = f["frames/time"][:]
    check(len(t) == 16 and s["stages"]["coupled"]["previous"]["completedTo"] == 0.3,
          f"the coupled run again: {len(t)} frames, record {s['stages']['coupled']}")
    check(os.path.isdir(os.path.join(seeded, "calibration.superseded-1")), "the seeded calibration was not redone")
    # the export's run was resumed once (0.2 s) and this one is not: bitwise equal only if a resume is
    same = coefficients(os.path.join(seeded, "calibration", "wallCalibration")) == \
        coefficients(os.path.join(early, "calibration", "wallCalibration"))
    redone = os.path.exists(os.path.join(seeded, "tfm-newBC.superseded-1"))
    print(f"the coupled run again here: A, B, Z {'the same' if same else 'not the same'}; "
          f"new-BC rerun {'redone' if redone else 'kept'}", flush=True)
    check(same != redone, f"A, B, Z the same: {same}, yet the new-BC rerun redone: {redone}")
    check(coefficients(os.path.join(seeded, "tfm-newBC", "constant", "wallCalibration"))
          == coefficients(os.path.join(seeded, "calibration", "wallCalibration")),
          "the compared new-BC rerun is not the one of the calibration here")
    check(not os.path.exists(os.path.join(seeded, "tfm-JJ.superseded-1")), "the JJ rerun was redone")
    check(os.path.isfile(os.path.join(seeded, "compare", "report.md")), "no compare/report.md in the seeded folder")
    r = run("reproduce", case_file, "--from-export", early, "--out", seeded, expect_ok=False)
    check(r.returncode != 0 and "is not empty" in r.stderr, f"seeding a used folder: {r.stderr[-300:]!r}")
    # the seeded reproduction exports as any other: the committed-results check passes on it
    again = os.path.join(work, "results-seeded", "paper", "glue_case")
    run("reproduce", case_file, "--out", seeded, "--export", again)
    r = subprocess.run([sys.executable, checker, os.path.dirname(again)], capture_output=True, text=True)
    check(r.returncode == 0, f"check_results on the seeded reproduction's export failed:\n{r.stdout}\n{r.stderr}")

    # 7. the [tfm] settings are the TFM reruns' inputs, not the reproduction's identity: a state
    #    stored before they were (none in the reruns' or the JJ curve's inputs) keeps its
    #    stages; a changed [tfm] then redoes both TFM runs, the calibration and the comparison
    st = state()
    for v in ("newBC", "JJ"):
        st["stages"][f"tfm-{v}"]["inputs"].pop("tfm")
    st["stages"]["calibration"]["inputs"].pop("jjCurve")
    st["stages"]["compare"]["inputs"].pop("tfmRuns")
    with open(os.path.join(top, "reproduce.json"), "w") as f:
        json.dump(st, f)
    before = {n for n in os.listdir(top) if ".superseded-" in n}
    run(*base)
    check({n for n in os.listdir(top) if ".superseded-" in n} == before,
          f"a state without the [tfm] settings in the TFM inputs redid {sorted(set(os.listdir(top)) - before)}")
    coupled_segments = state()["stages"]["coupled"]["segments"]
    with open(case_file, "a") as f:
        f.write("[tfm]\nalpha_min_friction = 0.58\n")
    r = run(*base)
    for stage, n in (("tfm-JJ", 1), ("tfm-newBC", 2), ("calibration", 2), ("compare", 2)):
        check(os.path.isdir(os.path.join(top, f"{stage}.superseded-{n}")), f"a changed [tfm]: {stage} not redone")
    check(state()["stages"]["coupled"]["segments"] == coupled_segments, "a changed [tfm] redid the coupled run")
    check("the [tfm] settings changed" in r.stdout, f"a changed [tfm] not said: {r.stdout[-800:]}")
    with open(os.path.join(top, "tfm-JJ", "constant", "turbulenceProperties.particles")) as f:
        check(re.search(r"alphaMinFriction\s+0\.58;", f.read()), "the rerun of a changed [tfm] does not use it")
    #    and an export made with the old [tfm] seeds a folder for the new one: its calibration kept
    #    (A and B do not read [tfm]; its snapshots are not there to redo the JJ curve), the TFM run
    seeded_tfm = os.path.join(work, "seeded-tfm")
    r = run("reproduce", case_file, "--from-export", early, "--out", seeded_tfm, "--until", "tfm")
    s = state_of(seeded_tfm)
    check("its Johnson & Jackson curve has the export's [tfm] closures" in r.stdout
          and all(s["stages"][f"tfm-{v}"].get("completedTo") == 0.4 for v in ("newBC", "JJ")),
          f"an export of the old [tfm] seeding the new: {r.stdout[-800:]}")
    with open(case_file, "w") as f:
        f.write(case_text)

    if errors:
        sys.exit(f"FAIL: {len(errors)} check(s) failed")
    print("OK: coupled alone, killed and continued TFM, extension (reproduce and run --resume), refusals, export "
          "and its check, a reproduction seeded from an export")


def state_of(folder):
    with open(os.path.join(folder, "reproduce.json")) as f:
        return json.load(f)


def coefficients(wall_calibration):
    with open(wall_calibration) as f:
        return re.findall(r"^([ABZ])\s+(\S+);", f.read(), re.M)


def newest_time(case):
    if not os.path.isdir(case):
        return None
    times = []
    for name in os.listdir(case):
        try:
            times.append(float(name))
        except ValueError:
            pass
    return max(times, default=None)


if __name__ == "__main__":
    main()
