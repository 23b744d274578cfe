#!/usr/bin/python3
"""Case files as a user writes them: each bad file is refused by `ligfoam check <file>` with exit
status 1 and a message that names the file, the key, the value and what is allowed (never a
traceback); every problem of a file at once; and a user's file that starts from a shipped case
gives the values it should (launcher/casefile.py, read in-process for those).

usage: case_files.py <build/bin/ligfoam> <source dir> <work dir>
"""
import math
import os
import re
import shutil
import subprocess
import sys

BAD = {
    # name: (file text, patterns the message must hold)
    "misspelt_key": ('base = "case1"\n[contact]\nrestitutoin = 0.8\n',
                     [r"\[contact\] unknown key 'restitutoin' .*did you mean 'restitution'\?"]),
    "unknown_table": ('base = "case1"\n[contacts]\nrestitution = 0.8\n',
                      [r"unknown table \[contacts\] .*did you mean \[contact\]\?"]),
    "restitution_too_high": ('base = "case1"\n[contact]\nrestitution = 1.5\n',
                             [r"\[contact\] restitution = 1.5: must be a number in \(0, 1\]"]),
    "restitution_a_string": ('base = "case1"\n[contact]\nrestitution = "high"\n',
                             [r"\[contact\] restitution = 'high': must be a number in \(0, 1\]"]),
    "restitution_a_bool": ('base = "case1"\n[contact]\nrestitution = true\n',
                           [r"restitution = True: must be a number"]),
    "restitution_nan": ('base = "case1"\n[contact]\nrestitution = nan\n', [r"restitution = nan: must be a number"]),
    "negative_time_step": ('base = "case1"\n[dem]\ntime_step = -4e-6\n',
                           [r"\[dem\] time_step = -4e-06: must be a number in \(0, 0.001\] s"]),
    "friction_angle_95": ('base = "case1"\n[contact]\nfriction_angle = 95\n',
                          [r"friction_angle = 95: must be a number in \(0, 90\] deg"]),
    "zero_velocity": ('base = "case1"\n[fluidization]\nsuperficial_velocity = 0\n',
                      [r"superficial_velocity = 0: must be a number in \(0, 20\] m/s"]),
    "both_velocities": ('base = "case1"\n[fluidization]\nU_over_Umf = 2\nsuperficial_velocity = 1.2\n',
                        [r"gives both U_over_Umf and superficial_velocity; give one"]),
    "missing_keys": ('[fluidization]\nU_over_Umf = 2\n[contact]\nrestitution = 0.9\n',
                     [r"\[fluidization\] U_mf missing", r"\[contact\] friction_angle missing",
                      r"\[dem\] time_step missing"]),
    "base_unknown": ('base = "case9"\n', [r"base = 'case9': unknown case 'case9'.*did you mean"]),
    "base_not_a_string": ('base = 3\n', [r"base = 3: must be a case name or a path"]),
    "base_cycle": ('base = "base_cycle_b.toml"\n', [r"base cases form a cycle"]),
    "not_toml": ('[contact\nrestitution = 0.9\n', [r"not valid TOML"]),
    "key_outside_table": ('base = "case1"\nrestitution = 0.8\n',
                          [r"restitution = 0.8 outside a table .*'restitution' belongs in \[contact\]"]),
    "slabs_not_an_integer": ('base = "case1"\n[calibration]\nslabs = 6.5\n',
                             [r"\[calibration\] slabs = 6.5: must be an integer in \[2, 100\]"]),
    "bins_inverted": ('base = "case1"\n[calibration]\nbin_low = 0.5\nbin_high = 0.4\n',
                      [r"\[calibration\] bin_low = 0.5 must be below bin_high = 0.4"]),
    "misspelt_compare_key": ('base = "case1"\n[compare]\nprofile_hight = 0.05\n',
                             [r"\[compare\] unknown key 'profile_hight' .*did you mean 'profile_height'\?"]),
    "every_problem_at_once": ('base = "case1"\n[contact]\nrestitution = 2\nfriction_angle = -1\n[dem]\ntimestep = 1e-6\n',
                              [r"restitution = 2: must", r"friction_angle = -1: must",
                               r"unknown key 'timestep' .*did you mean 'time_step'"]),
}


def main():
    ligfoam, source, work = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with open(os.path.join(work, "base_cycle_b.toml"), "w") as f:
        f.write('base = "base_cycle.toml"\n')
    errors = []
    for name, (text, patterns) in BAD.items():
        path = os.path.join(work, name + ".toml")
        with open(path, "w") as f:
            f.write(text)
        r = subprocess.run([ligfoam, "check", path], capture_output=True, text=True)
        out = r.stdout + r.stderr
        problems = [] if r.returncode == 1 else [f"exit {r.returncode}"]
        problems += [f"no /{p}/" for p in patterns if not re.search(p, out)]
        if "Traceback" in out:
            problems.append("a traceback")
        if path not in out:
            problems.append("the message does not name the file")
        print(f"{name}: {'ok' if not problems else 'FAILED: ' + ', '.join(problems)}: {out.strip()[:300]}")
        if problems:
            errors.append(name)
    r = subprocess.run([ligfoam, "check", os.path.join(work, "no_such_case.toml")], capture_output=True, text=True)
    if r.returncode != 1 or "does not exist" not in r.stderr:
        errors.append("a missing case file")

    # a valid user file starting from a shipped case: the velocity form replaces the base's
    sys.path.insert(0, os.path.join(source, "launcher"))
    import casefile
    user = os.path.join(work, "my_bed.toml")
    with open(user, "w") as f:
        f.write('base = "case1"\n[fluidization]\nsuperficial_velocity = 1.3\n[contact]\nfriction_angle = 20\n')
    c = casefile.load(user)
    want = {"superficialVelocity": 1.3, "U_over_Umf": 1.3 / 0.62, "restitution": 0.9, "frictionAngleDeg": 20.0,
            "frictionCoefficient": math.tan(math.radians(20.0)), "timeStep": 4e-6}
    if c != want or casefile.label(user) != "my_bed":
        errors.append(f"my_bed.toml read as {c} (label {casefile.label(user)}), expected {want}")
    flags = casefile.tool_options(user, "calibration")
    if flags[flags.index("--slabs") + 1] != "6" or flags[flags.index("--block-frames") + 1] != "25":
        errors.append(f"my_bed.toml's calibration flags (from case 1) {flags}")
    listed = subprocess.run([ligfoam, "cases"], capture_output=True, text=True).stdout
    if [line.split()[0] for line in listed.splitlines()[1:]] != ["case1", "case2", "case3", "case4", "case5"]:
        errors.append(f"ligfoam cases lists:\n{listed}")
    if errors:
        sys.exit(f"FAIL: {', '.join(errors)}")
    print(f"OK: {len(BAD) + 1} bad case files refused with their messages; a user file read as it should; "
          "the five shipped cases listed")


if __name__ == "__main__":
    main()
