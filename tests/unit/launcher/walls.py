#!/usr/bin/python3
"""The TFM wall conditions as data (cases/tfm/variants/*/variant.json, launcher/ligfoam/walls.py):
every variant consistent with its files and with make_case.py, the names the pipeline derives from
them, a plan's walls and their ETA, and the case each variant's entries make.

usage: walls.py <source dir> <work dir>
"""
import json
import os
import re
import shutil
import subprocess
import sys
from types import SimpleNamespace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "support"))
from checks import Checks  # noqa: E402  (tests/support)

check = Checks()


def main():
    src, work = sys.argv[1], sys.argv[2]
    sys.path.insert(0, os.path.join(src, "launcher"))
    from ligfoam import compare_parts, reproduce_plan, walls
    from ligfoam.reproduce_files import Refused
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    make_case = os.path.join(src, "cases", "tfm", "make_case.py")
    help_text = subprocess.run([sys.executable, make_case, "--help"], capture_output=True, text=True).stdout
    cmake = open(os.path.join(src, "foam-side", "tfm", "CMakeLists.txt")).read()

    every = walls.all_walls()
    check([w.name for w in every][:2] == ["newBC", "JJ"], f"the paper's two first: {[w.name for w in every]}")
    check("LB" in [w.name for w in every], "Li & Benyahia's wall is an entry")
    check(len({w.label for w in every}) == len(every) and len({w.stage for w in every}) == len(every),
          "labels and stages are distinct")
    check([w.name for w in every if w.calibrated] == ["newBC"], "one calibrated wall, the new BC")
    for w in every:
        folder = os.path.join(src, "cases", "tfm", "variants", w.name)
        with open(os.path.join(folder, "variant.json")) as f:
            v = json.load(f)
        texts = [open(os.path.join(folder, n)).read() for n in ("U.particles", "Theta.particles")]
        for key, option in v["settings"].items():
            check(any(re.search(rf"^\s*{key}\s", t, re.M) for t in texts), f"{w.name}: '{key}' in a wall file")
            check(f"--{option.replace('_', '-')}" in help_text, f"{w.name}: --{option} is a make_case.py option")
        for name, option in v["files"].items():
            check(os.path.isfile(os.path.join(folder, name)), f"{w.name}: its default {name}")
            check(f"--{option}" in help_text, f"{w.name}: --{option} is a make_case.py option")
        for lib in v["libraries"]:
            target = lib[len("lib"):-len(".so")]
            check(f"ligfoam_tfm_library({target}" in cmake, f"{w.name}: {lib} is a foam-side/tfm library")

    # what a --wall-bc value names
    check(walls.of_wall_bc("jj").name == "JJ" and walls.of_wall_bc("LB").name == "LB", "names, any case")
    check(walls.of_wall_bc("/some/wallCalibration").name == "newBC", "a file: the calibrated wall")
    # the comparison's arguments and part files of a source
    check(compare_parts.source_args("TFM JJ", "jj.h5") == ["--tfm-jj", "jj.h5"], "JJ's own flag")
    check(compare_parts.source_args("TFM LB", "lb.h5") == ["--tfm", "TFM LB=lb.h5"], "LB by label")
    check(compare_parts.file_stem("TFM LB") == "tfm-LB" and compare_parts.file_stem("DEM") == "dem", "part files")

    # a plan's walls: the paper's two by default, others by name, an unknown or repeated one refused
    def plan(walls_arg, stored=None):
        args = SimpleNamespace(start_up=None, coupled_end_time=None, tfm_discard=None, tfm_end_time=None,
                               block_frames=None, walls=walls_arg)
        return reproduce_plan.plan_of(stored, args)
    check(plan(None)["walls"] == ["newBC", "JJ"], "default walls")
    check(plan(None, {"tfmEndTime": 60.0})["walls"] == ["newBC", "JJ"], "a state from before the key: the two")
    check(plan("newbc,jj,lb")["walls"] == ["newBC", "JJ", "LB"], "three walls by name")
    for bad, says in (("JJ,XX", "no wall condition 'XX'"), ("JJ,jj", "given twice")):
        try:
            plan(bad)
            check(False, f"--walls {bad} accepted")
        except Refused as e:
            check(says in str(e), f"--walls {bad}: {e}")
    # the ETA: runs two at a time, so three equal runs take two runs' time
    state = {"plan": plan("newBC,JJ,LB"), "stages": {"coupled": {"completedTo": 11.0}, **{
        f"tfm-{n}": {"completedTo": 0.0, "segments": [{"from": 0, "to": 1, "wallSeconds": 500}]}
        for n in ("newBC", "JJ", "LB")}}}
    left = reproduce_plan.remaining(state, 0.15, "calibration")
    check(abs(left - 2 * 60 * 500) < 1e-6, f"ETA of three 60 s runs at 500 s/s, two at a time: {left}")

    # each variant's case: its entries set in its wall files (make_case.py, no mesh)
    for name, extra, expect in (
            ("LB", ["--wall-friction", "0.3", "--wall-restitution", "0.8"],
             {"U.particles": ["wallFrictionCoefficient  0.3;", "restitutionCoefficient   0.8;"],
              "Theta.particles": ["wallFrictionCoefficient  0.3;", "restitutionCoefficient   0.8;"]}),
            ("JJ", ["--wall-friction", "0.3", "--specularity", "0.01", "--wall-restitution", "0.8"],
             {"U.particles": ["specularityCoefficient  0.01;"],
              "Theta.particles": ["specularityCoefficient  0.01;", "restitutionCoefficient  0.8;"]})):
        out = os.path.join(work, name)
        r = subprocess.run([sys.executable, make_case, "--variant", name, "--out", out, "--lib-dir", work, *extra],
                           capture_output=True, text=True)
        check(r.returncode == 0, f"make_case.py --variant {name}: {r.stderr}")
        for f, lines in expect.items():
            text = open(os.path.join(out, "constant", "frontRearWalls", f)).read()
            for line in lines:
                check(line in text, f"{name} {f}: '{line}'")
        if name == "JJ":
            check("0.3" not in open(os.path.join(out, "constant", "frontRearWalls", "U.particles")).read(),
                  "JJ takes no wall friction")
    libs = open(os.path.join(work, "LB", "system", "controlDict")).read()
    check("libligfoamTfmLiBenyahia.so" in libs, "LB's case loads its library")
    r = subprocess.run([sys.executable, make_case, "--variant", "LB", "--out", os.path.join(work, "x"),
                        "--calibration", "f"], capture_output=True, text=True)
    check(r.returncode != 0 and "--calibration is for --variant newBC only" in r.stderr, f"refused: {r.stderr}")
    check.finish("launcher.walls")


if __name__ == "__main__":
    main()
