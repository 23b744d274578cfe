#!/usr/bin/python3
"""Case files as a user writes them: each bad file is refused by `ligfoam check <file>` with exit
status 1 and a message that names the file, the key, the value and what is allowed (never a
traceback); every problem of a file at once; and a user's file that starts from a shipped case
gives the values it should (launcher/ligfoam/casefile.py, read in-process for those).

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
                     [r"\[contact\] friction_angle missing", r"\[dem\] time_step missing",
                      r"\[bed\] width missing", r"\[gas\] density missing",
                      r"\[particles\] needs count or static_bed_height"]),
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
    "cells_not_whole": ('base = "case1"\n[mesh]\ncell_size = 0.004\n',
                        [r"\[mesh\] cell_size = 0.004 m: the bed width 0.15 m is 37.5 cells; it must be a whole "
                         r"number of cells"]),
    "cell_below_the_diameter": ('base = "case1"\n[mesh]\ncell_size = 0.001\n',
                                [r"cell_size = 0.001 m: smaller than the particle diameter 0.00114 m"]),
    "cfd_step_not_whole_dem_steps": ('base = "case1"\n[cfd]\ntime_step = 1.1e-5\n',
                                     [r"\[cfd\] time_step = 1.1e-05 s: must be a whole number of DEM steps "
                                      r"\(4e-06 s\); it is 2.75"]),
    "count_and_height": ('base = "case1"\n[particles]\ncount = 100\nstatic_bed_height = 0.05\n',
                         [r"\[particles\] gives both count and static_bed_height; give one"]),
    "height_without_fraction": ('base = "case1"\n[particles]\nstatic_bed_height = 0.05\n',
                                [r"static_bed_height needs static_solids_fraction"]),
    "bed_taller_than_the_box": ('base = "case1"\n[particles]\ncount = 300000\n',
                                [r"300000 spheres make a bed 0.2586 m high at alpha_s = 0.6, not below the box "
                                 r"height 0.2 m"]),
    "wall_restitution_zero": ('base = "case1"\n[contact]\nwall_restitution = 0\n',
                              [r"\[contact\] wall_restitution = 0: must be a number in \(0, 1\]"]),
    "misspelt_gas_key": ('base = "case1"\n[gas]\nviscosty = 1.8e-5\n',
                         [r"\[gas\] unknown key 'viscosty' .*did you mean 'viscosity'\?"]),
    "dem_step_too_large": ('base = "case1"\n[dem]\ntime_step = 8e-6\n[cfd]\ntime_step = 8e-5\n',
                           [r"timeStep = 8e-06 s: too large for the collision times 9.788e-05 s \(particle-particle, "
                            r"restitution 0.9\) and 0.0001384 s \(particle-wall, restitution 0.9\); must be <= 4.078e-06 s"]),
    "wall_restitution_needs_a_shorter_step": ('base = "case1"\n[contact]\nwall_restitution = 0.5\n',
                                              [r"timeStep = 4e-06 s: too large .*particle-wall, restitution 0.5.*"
                                               r"must be <= 1.4"]),
    "hertz_without_its_material": ('base = "case1"\n[contact]\nmodel = "hertz"\nyoungs_modulus = 1e7\n',
                                   [r"\[contact\] poisson_ratio missing .*model = \"hertz\" needs it",
                                    r"\[contact\] max_impact_velocity missing"]),
    "hertz_step_too_large": ('base = "case1"\n[contact]\nmodel = "hertz"\nyoungs_modulus = 1e9\npoisson_ratio = 0.3\n'
                             'max_impact_velocity = 1.0\n',
                             [r"timeStep = 4e-06 s: too large for the collision times 1.842e-05 s \(particle-particle, "
                              r"restitution 0.9\) and 2.116e-05 s"]),
    "hertz_restitution_below_liggghts": ('base = "case1"\n[contact]\nmodel = "hertz"\nyoungs_modulus = 5e6\n'
                                         'poisson_ratio = 0.3\nmax_impact_velocity = 1.0\nrestitution = 0.04\n'
                                         # the TFM's e given: case 1's "effective" would be below 0
                                         '[dem]\ntime_step = 1e-7\n[cfd]\ntime_step = 1e-4\n[tfm]\nrestitution = 0.04\n',
                                         [r"restitution = 0.04: must be > 0.05 with contactModel hertz \(LIGGGHTS: "
                                          r"0.05 < coefficientRestitution <= 1\)"]),
    "umf_a_wrong_word": ('base = "case1"\n[fluidization]\nU_mf = "ergun"\n',
                         [r"U_mf = 'ergun': must be a number in \(0, 20\] m/s or 'computed'"]),
    "unknown_drag_law": ('base = "case1"\n[drag]\nlaw = "Gidaspov"\n',
                         [r"\[drag\] law = 'Gidaspov': must be one of 'Beetstra', 'Gidaspow', 'DiFelice', "
                          r"'BeetstraPolydisperse' .*did you mean 'Gidaspow'\?"]),
    "unknown_contact_model": ('base = "case1"\n[contact]\nmodel = "herz"\n',
                              [r"\[contact\] model = 'herz': must be one of 'hooke/stiffness', 'hertz' .*"
                               r"did you mean 'hertz'\?"]),
    "count_not_an_integer": ('base = "case1"\n[particles]\ncount = 1e4\n',
                             [r"\[particles\] count = 10000.0: must be an integer in \[1, 1e\+08\]"]),
    "diameter_and_diameters": ('base = "case1"\n[particles]\ndiameter = 1e-3\ndiameters = [1e-3, 2e-3]\n'
                               'mass_fractions = [0.5, 0.5]\n',
                               [r"\[particles\] gives both diameter and diameters; give one"]),
    "diameters_not_numbers": ('base = "case1"\n[particles]\ndiameters = [1e-3, "large"]\nmass_fractions = [0.5, 0.5]\n',
                              [r"\[particles\] diameters = \[0.001, 'large'\]: must be a list of 2 to 8 numbers, "
                               r"each in \(0, 0.1\] m"]),
    "diameters_without_fractions": ('base = "case1"\n[particles]\ndiameters = [1e-3, 2e-3]\n',
                                    [r"diameters and mass_fractions go together; mass_fractions missing"]),
    "fractions_not_summing_to_one": ('base = "case1"\n[particles]\ndiameters = [1e-3, 2e-3]\n'
                                     'mass_fractions = [0.5, 0.4]\n',
                                     [r"mass_fractions = \[0.5, 0.4\]: sum to 0.9; must sum to 1"]),
    "a_fraction_per_diameter": ('base = "case1"\n[particles]\ndiameters = [1e-3, 2e-3]\n'
                                'mass_fractions = [0.5, 0.25, 0.25]\n',
                                [r"diameters has 2 classes, mass_fractions 3: one fraction per diameter"]),
    # 9.788e-5 s x (0.5 / 1.14)^1.5: the small spheres' contact decides
    "small_class_needs_a_shorter_step": ('base = "case1"\n[particles]\ndiameters = [0.5e-3, 1.14e-3]\n'
                                         'mass_fractions = [0.2, 0.8]\n',
                                         [r"timeStep = 4e-06 s: too large for the collision times 2.843e-05 s "
                                          r"\(particle-particle"]),
    "unknown_estimator": ('base = "case1"\n[calibration]\nestimator = "papr"\n',
                          [r"\[calibration\] estimator = 'papr': must be one of 'noise-corrected', 'paper' .*"
                           r"did you mean 'paper'"]),
    "profile_above_the_box": ('base = "case1"\n[compare]\nprofile_height = 0.25\n',
                              [r"\[compare\] profile_height = 0.25 m: at or above the box height 0.2 m; must be inside "
                               r"the bed \(the static bed is 0.06 m; without the key the profile is at 0.055 m"]),
    "theta_slip_production_misspelt": ('base = "case1"\n[tfm]\ntheta_slip_production = "of"\n',
                                       [r"\[tfm\] theta_slip_production = 'of': must be one of 'on', 'off'"]),
    "tfm_restitution_misspelt": ('base = "case1"\n[tfm]\nrestitution = "efective"\n',
                                 [r"\[tfm\] restitution = 'efective': must be a number in \[0, 1\] or 'effective'"]),
    # e 0.1 with mu = tan(18.43 deg) = 0.333, where 1.5 mu exp(-3 mu) is largest (0.184): -0.0839
    "tfm_effective_restitution_below_zero": ('base = "case1"\n[contact]\nrestitution = 0.1\nfriction_angle = 18.43\n'
                                             '[tfm]\nrestitution = "effective"\n',
                                             [r"\[tfm\] restitution = \"effective\": \[contact\] restitution 0.1 with the "
                                              r"friction coefficient 0.333 gives e - 1.5 mu exp\(-3 mu\) = -0.0839, below 0"]),
    "every_problem_at_once": ('base = "case1"\n[contact]\nrestitution = 2\nfriction_angle = -1\n[dem]\ntimestep = 1e-6\n',
                              [r"restitution = 2: must", r"friction_angle = -1: must",
                               r"unknown key 'timestep' .*did you mean 'time_step'"]),
}


# A bed of sand-like spheres with Hertz contacts, every table given (docs/case-files.md's example)
HERTZ_STANDALONE = """[bed]
width = 0.03
height = 0.1
thickness = 0.005
[particles]
diameter = 0.8e-3
density = 2650.0
static_bed_height = 0.03
static_solids_fraction = 0.6
[gas]
density = 1.2
viscosity = 1.8e-5
[fluidization]
U_over_Umf = 2.0
U_mf = "computed"
[drag]
law = "Gidaspow"
[contact]
model = "hertz"
youngs_modulus = 5e7
poisson_ratio = 0.3
max_impact_velocity = 1.0
restitution = 0.9
friction_angle = 30.0
[dem]
time_step = 1e-6
[cfd]
time_step = 1e-4
[mesh]
cell_size = 0.0025
[snapshots]
rate = 50.0
[tfm]
specularity = 0.005
alpha_max = 0.63
alpha_min_friction = 0.5
initial_solids_fraction = 0.6
"""


def check_remarks(ligfoam, path, also_expected=()):
    """`ligfoam check path`: (its output, its lines other than the packed bed's absence or
    presence and the markers in also_expected)."""
    r = subprocess.run([ligfoam, "check", path], capture_output=True, text=True)
    out = r.stdout + r.stderr
    remarks = [line for line in out.splitlines() if line.strip() and "no packed bed" not in line
               and not line.endswith(": no problems") and not any(m in line for m in also_expected)]
    return f"exit {r.returncode}, {out.strip()[:400]}", out, remarks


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
    from ligfoam import casefile
    user = os.path.join(work, "my_bed.toml")
    with open(user, "w") as f:
        f.write('base = "case1"\n[fluidization]\nsuperficial_velocity = 1.3\n[contact]\nfriction_angle = 20\n')
    c = casefile.load(user)
    want = {"superficialVelocity": 1.3, "U_over_Umf": 1.3 / 0.62, "restitution": 0.9, "frictionAngleDeg": 20.0,
            "frictionCoefficient": math.tan(math.radians(20.0)), "timeStep": 4e-6,
            # particle-wall follows particle-particle unless given; the rest is case 1's bed
            "wallRestitution": 0.9, "wallFrictionAngleDeg": 20.0, "box": [0.15, 0.2, 0.01], "particleCount": 69611,
            "dragLaw": "Beetstra"}
    got = {k: c[k] for k in want}
    if got != want or casefile.label(user) != "my_bed":
        errors.append(f"my_bed.toml read as {got} (label {casefile.label(user)}), expected {want}")
    # a bed of its own: the count from the static bed, U_mf left to the packed bed's alpha_s
    own = os.path.join(work, "own_bed.toml")
    with open(own, "w") as f:
        f.write('base = "case1"\n[bed]\nwidth = 0.06\nheight = 0.12\nthickness = 0.006\n'
                '[particles]\ndiameter = 1.5e-3\nstatic_bed_height = 0.04\nstatic_solids_fraction = 0.6\n'
                '[fluidization]\nU_over_Umf = 1.5\nU_mf = 0.62\n[mesh]\ncell_size = 0.003\n')
    c = casefile.load(own)
    count = round(0.6 * 0.06 * 0.006 * 0.04 / (math.pi / 6 * 1.5e-3 ** 3))
    if c["particleCount"] != count or c["box"] != [0.06, 0.12, 0.006]:
        errors.append(f"own_bed.toml: {c['particleCount']} particles (expected {count}), box {c['box']}")
    text = open(own).read().replace("U_mf = 0.62\n", 'U_mf = "computed"\n')
    with open(own, "w") as f:
        f.write(text)
    c = casefile.load(own)
    c2, how = casefile.with_packed_bed(c, {"bulkSolidsFraction": 0.6})
    # that it ran and set U = 1.5 U_mf; its value against the validation's own reference below
    if c["U_mf"] is not None or not ("computed" in how and abs(c2["superficialVelocity"] - 1.5 * c2["U_mf"]) < 1e-12):
        errors.append(f"own_bed.toml without U_mf: {c['U_mf']}, then {how}")
    flags = casefile.tool_options(user)["calibration"]
    if flags[flags.index("--slabs") + 1] != "6" or flags[flags.index("--block-frames") + 1] != "25":
        errors.append(f"my_bed.toml's calibration flags (from case 1) {flags}")
    # a standalone Hertz file (no base) needs no linear springs: check accepts it (its only remark,
    # the packed bed not made yet), and the DEM is not given stiffnesses that its law does not read
    hertz = os.path.join(work, "hertz_sand.toml")
    with open(hertz, "w") as f:
        f.write(HERTZ_STANDALONE)
    said, out, remarks = check_remarks(ligfoam, hertz)
    if "stiffness" in out or remarks:
        errors.append(f"a standalone Hertz file: {said}")
    # every standalone form of the tables (no base): each contact law, each drag law, each way of
    # giving the velocity and the count, a size distribution: check accepts each (its one remark,
    # the packed bed not made yet)
    linear = HERTZ_STANDALONE.replace('model = "hertz"\nyoungs_modulus = 5e7\npoisson_ratio = 0.3\n'
                                      'max_impact_velocity = 1.0\n',
                                      'model = "hooke/stiffness"\nnormal_stiffness = 800.0\ntangential_stiffness = 400.0\n')
    variants = {"linear": linear, "linear_without_model": linear.replace('model = "hooke/stiffness"\n', "")}
    for law in ("Beetstra", "Gidaspow", "DiFelice", "BeetstraPolydisperse"):
        variants[f"drag_{law}"] = HERTZ_STANDALONE.replace('law = "Gidaspow"', f'law = "{law}"')
    fluidization = HERTZ_STANDALONE[HERTZ_STANDALONE.index("[fluidization]"):HERTZ_STANDALONE.index("[drag]")]
    for name, table in (("ratio_and_umf", "U_over_Umf = 2.0\nU_mf = 0.45\n"),
                        ("velocity_and_umf", "superficial_velocity = 0.9\nU_mf = 0.45\n"),
                        ("velocity_umf_computed", 'superficial_velocity = 0.9\nU_mf = "computed"\n')):
        variants[name] = HERTZ_STANDALONE.replace(fluidization, "[fluidization]\n" + table)
    variants["count"] = HERTZ_STANDALONE.replace("static_bed_height = 0.03\nstatic_solids_fraction = 0.6\n", "count = 10000\n")
    variants["distribution"] = HERTZ_STANDALONE.replace(
        "diameter = 0.8e-3\n", "diameters = [0.7e-3, 0.9e-3]\nmass_fractions = [0.4, 0.6]\n")
    for name, text in variants.items():
        assert text != HERTZ_STANDALONE or name == "drag_Gidaspow", name   # each replacement took
        path = os.path.join(work, f"standalone_{name}.toml")
        with open(path, "w") as f:
            f.write(text)
        said, out, remarks = check_remarks(ligfoam, path)
        if remarks or "Traceback" in out:
            errors.append(f"standalone {name}: {said}")
    # a material outside LIGGGHTS' sanity range [5e6, 1e9] Pa, soft (a larger step) or real glass
    # (its step): accepted, with the LIGGGHTS override the DEM will run with said by check
    for modulus, step, override in ((2e6, "2e-6", "soft_particles yes"), (6.3e10, "5e-8", "hard_particles yes")):
        path = os.path.join(work, f"hertz_sand_{override.split('_')[0]}.toml")
        with open(path, "w") as f:
            f.write(HERTZ_STANDALONE.replace("youngs_modulus = 5e7", f"youngs_modulus = {modulus:g}")
                    .replace("[dem]\ntime_step = 1e-6", f"[dem]\ntime_step = {step}"))
        said, out, remarks = check_remarks(ligfoam, path, ("note:",))
        notes = [line for line in out.splitlines() if "note:" in line]
        if remarks or len(notes) != 1 or f"'{override}'" not in notes[0] or f"{modulus:g} Pa" not in notes[0]:
            errors.append(f"a Hertz file with youngs_modulus {modulus:g}: {said}")
    # the paper's profile height (5.5 cm of its 6 cm static bed) follows this 3 cm bed: 2.75 cm
    # (of the whole spheres' bed: the count is rounded)
    from ligfoam.calibration import tool_flags
    bed = casefile.load(hertz)
    static = bed["particleCount"] * math.pi / 6 * 0.8e-3 ** 3 / (0.6 * 0.03 * 0.005)
    flags = tool_flags(bed, "compare")
    if abs(float(flags[flags.index("--profile-height") + 1]) - 0.055 / 0.06 * static) > 1e-6 or abs(static - 0.03) > 1e-4:
        errors.append(f"the Hertz bed's compare flags {flags}: the profile not at 0.0275 m")
    flags = tool_flags(casefile.load(hertz), "compare", ["--profile-height", "0.02"])
    if flags[flags.index("--profile-height") + 1] != "0.02":
        errors.append(f"the file's own profile height does not win: {flags}")
    # a profile above the static bed is allowed and said
    above = os.path.join(work, "hertz_profile_above.toml")
    with open(above, "w") as f:
        f.write(HERTZ_STANDALONE + "[compare]\nprofile_height = 0.05\n")
    r = subprocess.run([ligfoam, "check", above], capture_output=True, text=True)
    if "note: [compare] profile_height = 0.05 m is above the static bed (0.03 m)" not in r.stdout:
        errors.append(f"a profile above the static bed: {(r.stdout + r.stderr).strip()[:400]}")
    # exclusions that cover the static bed: said, not refused (the fluidized bed is taller)
    covered = os.path.join(work, "hertz_exclusions_cover.toml")
    with open(covered, "w") as f:
        f.write(HERTZ_STANDALONE + "[calibration]\ndistributor_exclusion = 0.02\nsurface_exclusion = 0.015\n")
    r = subprocess.run([ligfoam, "check", covered], capture_output=True, text=True)
    if "note: [calibration] distributor_exclusion = 0.02 m and surface_exclusion = 0.015 m cover the whole static " \
            "bed (0.03 m high)" not in r.stdout or "Traceback" in r.stderr:
        errors.append(f"exclusions covering the static bed: {(r.stdout + r.stderr).strip()[:400]}")
    from ligfoam import cases
    dem = cases.dem_values(casefile.load(hertz), *cases.DEM_KEYS)
    if any("Stiffness" in x for x in dem) or "--dem" not in dem:
        errors.append(f"a standalone Hertz file's DEM values: {dem}")
    # [tfm] restitution "effective": e - 1.5 mu exp(-3 mu) of the file's own [contact] (0.9 and
    # tan 20 deg here: 0.9 - 1.5 * 0.363970 * 0.335575 = 0.716791), a number as given, and
    # without the key (the standalone file has none) [contact]'s e
    standalone = HERTZ_STANDALONE.replace("friction_angle = 30.0", "friction_angle = 20.0")
    for tail, expected in (('restitution = "effective"\n', 0.716791), ("restitution = 0.8\n", 0.8), ("", 0.9)):
        path = os.path.join(work, "tfm_restitution.toml")
        with open(path, "w") as f:
            f.write(standalone.replace("[tfm]\n", "[tfm]\n" + tail))
        e = casefile.load(path)["tfmRestitution"]
        if abs(e - expected) > 5e-6:
            errors.append(f"[tfm] {tail.strip() or 'without restitution'}: e {e}, expected {expected}")
    # [tfm] frame_rate: without it the TFM's frames follow [snapshots] rate (50 Hz in the standalone
    # file); case 1 ships 100 Hz, its particle frames staying at 50
    case1 = casefile.load("case1")
    rates = casefile.load(path)["tfmFrameRate"], case1["tfmFrameRate"], case1["snapshotRate"]   # path: the keyless file
    if rates != (50.0, 100.0, 50.0):
        errors.append(f"TFM frame rates (standalone, case 1) and case 1's particle rate: {rates}, expected (50, 100, 50)")
    # a word reaches ligfoam-calibrate as the word itself
    with open(user, "a") as f:
        f.write('[calibration]\nestimator = "paper"\n')
    flags = casefile.tool_options(user)["calibration"]
    if flags[flags.index("--estimator") + 1] != "paper":
        errors.append(f"my_bed.toml's estimator flag {flags}")
    # the launcher's U_mf (ligfoam-umf: the coupled run's laws) against the coupled-solver validation's
    # reference (tests/validation, written apart from it) and Di Felice's form written here: the same
    # balances, so to the bisections' 1e-9
    sys.path.insert(0, os.path.join(source, "tests", "validation"))
    import beetstra_reference
    from ligfoam import minimum_fluidization
    for phi, d, rho_s in ((0.6051, 1.14e-3, 2500.0), (0.55, 1.5e-3, 2600.0), (0.62, 0.5e-3, 1500.0)):
        mine = minimum_fluidization.minimum_fluidization_velocity(phi, d, rho_s, 1.2, 1.8e-5)
        ref = beetstra_reference.minimum_fluidization_velocity(phi, d, rho_s)
        gidaspow = minimum_fluidization.minimum_fluidization_velocity(phi, d, rho_s, 1.2, 1.8e-5, "Gidaspow")
        eps = 1.0 - phi
        weight = phi * (rho_s - 1.2) * 9.81   # the reference's exchange at U = U_mf carries the weight
        balance = beetstra_reference.gidaspow_exchange(phi, gidaspow / eps, d) * gidaspow / eps**2 / weight
        # Di Felice's drag, written here from his paper's form (not the code's): n beta_p U / eps^2
        di_felice = minimum_fluidization.minimum_fluidization_velocity(phi, d, rho_s, 1.2, 1.8e-5, "DiFelice")
        reynolds = 1.2 * d * di_felice / 1.8e-5
        chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(reynolds)) ** 2)
        beta = math.pi / 8 * 1.8e-5 * d * eps ** (1 - chi) * (0.63 * math.sqrt(reynolds) + 4.8) ** 2
        di_felice_balance = phi / (math.pi / 6 * d**3) * beta * di_felice / eps**2 / weight
        if abs(mine / ref - 1) > 1e-7 or abs(balance - 1) > 1e-7 or abs(di_felice_balance - 1) > 1e-7:
            errors.append(f"U_mf at alpha_s {phi}, d {d}, rho_s {rho_s}: Beetstra {mine} against the reference's "
                          f"{ref}; Gidaspow {gidaspow} carries {balance} of the weight, Di Felice {di_felice} "
                          f"{di_felice_balance}")
    # a size distribution: the classes, their Sauter mean as the one diameter, the count from the
    # mean sphere volume (number fractions w / d^3)
    dist = os.path.join(work, "bidisperse.toml")
    with open(dist, "w") as f:
        f.write('base = "case1"\n[particles]\ndiameters = [1.14e-3, 2.28e-3]\nmass_fractions = [0.5, 0.5]\n'
                'static_bed_height = 0.06\nstatic_solids_fraction = 0.6\n')
    c = casefile.load(dist)
    v_small = math.pi / 6 * 1.14e-3 ** 3
    count = round(0.6 * 0.15 * 0.01 * 0.06 / (8 / 9 * v_small + 1 / 9 * 8 * v_small))
    if c["sizeClasses"] != [[1.14e-3, 0.5], [2.28e-3, 0.5]] or abs(c["particleDiameter"] / (4 / 3 * 1.14e-3) - 1) > 1e-14 \
            or c["particleCount"] != count:
        errors.append(f"bidisperse.toml: classes {c['sizeClasses']}, d {c['particleDiameter']} (Sauter 1.52e-3), "
                      f"{c['particleCount']} particles (expected {count})")
    from ligfoam import cases
    flags = cases.dem_values(c, "particleDiameter")
    if "sizeClass2Diameter=0.00228" not in flags or "sizeClass2MassFraction=0.5" not in flags:
        errors.append(f"bidisperse.toml's DEM flags {flags}")
    # a law the TFM reruns lack: refused by the stages that run them, before anything runs
    di_felice = os.path.join(work, "di_felice.toml")
    with open(di_felice, "w") as f:
        f.write('base = "case1"\n[drag]\nlaw = "DiFelice"\n')
    r = subprocess.run([ligfoam, "tfm", di_felice, "--wall-bc", "jj", "--out", os.path.join(work, "di_felice-tfm"),
                        "--dry-run"], capture_output=True, text=True)
    if r.returncode != 1 or "[drag] law = 'DiFelice': the TFM reruns (twoPhaseEulerFoam) have no such law" not in r.stderr \
            or os.path.exists(os.path.join(work, "di_felice-tfm")):
        errors.append(f"ligfoam tfm with DiFelice: exit {r.returncode}: {r.stderr.strip()[:300]}")
    if casefile.load(di_felice)["dragLaw"] != "DiFelice":
        errors.append("di_felice.toml's drag law was not read")
    # the polydisperse Beetstra law: the coupled run's; the TFM (one diameter, d_32) takes Beetstra
    poly = os.path.join(work, "polydisperse.toml")
    with open(poly, "w") as f:
        f.write('base = "case1"\n[drag]\nlaw = "BeetstraPolydisperse"\n')
    poly_bed = cases.tfm_drag_or_fail(casefile.load(poly), poly)
    if poly_bed["dragLaw"] != "BeetstraPolydisperse" or cases.tfm_drag(poly_bed) != "Beetstra":
        errors.append(f"polydisperse.toml: law {poly_bed['dragLaw']}, TFM law {cases.tfm_drag(poly_bed)}")
    listed = subprocess.run([ligfoam, "cases"], capture_output=True, text=True).stdout
    if [line.split()[0] for line in listed.splitlines()[1:]] != ["case1", "case2", "case3", "case4", "case5"]:
        errors.append(f"ligfoam cases lists:\n{listed}")
    if errors:
        sys.exit(f"FAIL: {', '.join(errors)}")
    print(f"OK: {len(BAD) + 1} bad case files refused with their messages; a user file read as it should; "
          "the five shipped cases listed")


if __name__ == "__main__":
    main()
