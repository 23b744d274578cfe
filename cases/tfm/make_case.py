#!/usr/bin/env python3
"""Make a runnable TFM rerun case from cases/tfm/template and one wall variant.

A variant is a folder of cases/tfm/variants: the front and rear walls' {U,Theta}.particles, and
variant.json, which says which of this script's options fill which of their entries
("settings"), which files it copies into constant/ ("files", e.g. newBC's wallCalibration from
--calibration), and which libraries it loads. The variants differ only in those walls; everything
else is the template. The tracked files are never edited: the case is written to --out.

usage: make_case.py --variant newBC|JJ|LB --out DIR [--calibration FILE] [--cells 45x60x3]
                    [--end-time T] [--delta-t DT] [--fixed-step] [--write-interval W]
                    [--purge-write N] [--start-from-latest] [--lib-dir DIR]
                    [--velocity U] [--restitution E] [--friction-angle DEG] [--np N] [--prepare]
                    [--width W] [--height H] [--thickness Z] [--diameter D] [--particle-density RHO]
                    [--gas-density RHO] [--gas-viscosity MU] [--bed-height H0]
                    [--initial-solids-fraction A0] [--wall-restitution E] [--specularity S]
                    [--alpha-max A] [--alpha-min-friction A] [--drag Beetstra|Gidaspow]
                    [--wall-friction MU]

Every option left out keeps the template's value: the paper's bed and case 1.

--prepare runs blockMesh, copies 0.orig to 0, runs setFields and (with --np > 1) decomposePar.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
VARIANTS = os.path.join(HERE, "variants")


def variants():
    """The wall variants: name -> variant.json's entry (in its "order")."""
    found = {}
    for name in os.listdir(VARIANTS):
        path = os.path.join(VARIANTS, name, "variant.json")
        if os.path.isfile(path):
            with open(path) as f:
                found[name] = json.load(f)
    return dict(sorted(found.items(), key=lambda item: item[1]["order"]))


def set_entry(path, key, value):
    """Replace the value of a top-level `key value;` line (the key must be there once)."""
    with open(path) as f:
        text = f.read()
    pattern = re.compile(rf"^({re.escape(key)}\s+)[^;]*;", re.M)
    text, n = pattern.subn(lambda m: m.group(1) + value + ";", text)
    if n != 1:
        sys.exit(f"make_case.py: expected one '{key}' entry in {path}, found {n}")
    with open(path, "w") as f:
        f.write(text)


def set_keyword(path, key, value, count, old=r"[^;\s]+"):
    """Replace the value of every `key <old>;` line at any depth, `old` a pattern of the value
    replaced (default: one word or number); `count` of them must be there."""
    with open(path) as f:
        text = f.read()
    text, n = re.subn(rf"^(\s*{re.escape(key)}\s+){old};", lambda m: m.group(1) + value + ";", text, flags=re.M)
    if n != count:
        sys.exit(f"make_case.py: expected {count} '{key}' entries in {path}, found {n}")
    with open(path, "w") as f:
        f.write(text)


def set_braced(path, outer, inner, value):
    """Replace the value of `inner` in the one-line `outer { inner <value>; ... }` (once)."""
    with open(path) as f:
        text = f.read()
    text, n = re.subn(rf"^(\s*{re.escape(outer)}\s*\{{\s*{re.escape(inner)}\s+)[^;\s]+;",
                      lambda m: m.group(1) + value + ";", text, flags=re.M)
    if n != 1:
        sys.exit(f"make_case.py: expected one '{outer} {{ {inner} ... }}' entry in {path}, found {n}")
    with open(path, "w") as f:
        f.write(text)


def has_entry(path, key):
    with open(path) as f:
        return re.search(rf"^\s*{re.escape(key)}\s", f.read(), re.M) is not None


def run(cmd, cwd):
    log = os.path.join(cwd, "log." + os.path.basename(cmd[0]))
    with open(log, "w") as out:
        if subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT) != 0:
            sys.exit(f"make_case.py: {' '.join(cmd)} failed; see {log}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    walls = variants()
    ap.add_argument("--variant", required=True, choices=list(walls))
    ap.add_argument("--out", required=True)
    ap.add_argument("--calibration", help="wallCalibration file (A, B, Z) for newBC; "
                    "default: the provisional cases/tfm/variants/newBC/wallCalibration")
    ap.add_argument("--wall-friction", type=float, help="particle-wall friction coefficient mu_w of the walls "
                    "that take one (LB; template tan 30 deg)")
    ap.add_argument("--cells", help="nx x ny x nz (default 45x60x3, or W / 3.333 mm x 60 x 3 with --width)")
    ap.add_argument("--width", type=float, help="bed width W [m] (default 0.15; the demo's reduced bed is narrower)")
    ap.add_argument("--end-time", type=float)
    ap.add_argument("--delta-t", type=float)
    ap.add_argument("--fixed-step", action="store_true", help="adjustTimeStep no")
    ap.add_argument("--write-interval", type=float)
    ap.add_argument("--purge-write", type=int, help="keep only the N newest time directories (0: all)")
    ap.add_argument("--start-from-latest", action="store_true",
                    help="startFrom latestTime: running the solver again continues from the newest write")
    ap.add_argument("--lib-dir", help="directory of libligfoamTfm*.so (absolute paths in libs)")
    ap.add_argument("--np", type=int, default=1)
    # The Table 2 columns (the template is case 1: 1.24 m/s, 0.9, 30 degrees)
    ap.add_argument("--velocity", type=float, help="superficial gas velocity at the inlet [m/s]")
    ap.add_argument("--restitution", type=float, help="restitution e, particle-particle and particle-wall (JJ walls)")
    ap.add_argument("--friction-angle", type=float, help="angle of internal friction [deg] (JohnsonJackson "
                    "frictional stress)")
    # The bed, the particles, the gas and the closures (the template: the paper's)
    ap.add_argument("--height", type=float, help="bed (box) height H [m] (template 0.2)")
    ap.add_argument("--thickness", type=float, help="bed thickness Z [m] (template 0.01)")
    ap.add_argument("--diameter", type=float, help="particle diameter [m] (template 1.14e-3)")
    ap.add_argument("--particle-density", type=float, help="solids density [kg/m^3] (template 2500)")
    ap.add_argument("--gas-density", type=float, help="gas density [kg/m^3] (template 1.2; constant)")
    ap.add_argument("--gas-viscosity", type=float, help="gas dynamic viscosity [Pa s] (template 1.8e-5)")
    ap.add_argument("--bed-height", type=float, help="height of the initial bed [m] (template 0.06)")
    ap.add_argument("--initial-solids-fraction", type=float, help="alpha_s of the initial bed (template 0.6)")
    ap.add_argument("--wall-restitution", type=float, help="restitution particle-wall of the JJ walls "
                    "(default: --restitution)")
    ap.add_argument("--specularity", type=float, help="Johnson & Jackson specularity of the JJ walls "
                    "(template 0.005)")
    ap.add_argument("--alpha-max", type=float, help="kinetic theory's alphaMax (template 0.63)")
    ap.add_argument("--alpha-min-friction", type=float, help="alphaMinFriction (template 0.5)")
    ap.add_argument("--drag", choices=["Beetstra", "Gidaspow"], help="drag law: ligfoam's Beetstra (the "
                    "template's) or OpenFOAM's GidaspowErgunWenYu")
    ap.add_argument("--theta-slip-production", choices=["on", "off"], default="on",
                    help="v1912's production of Theta by the mean slip (Koch's J2): on (v1912's), or off "
                         "(MFIX's model; the fvOption ligfoamNoThetaSlipProduction takes it out; needs --lib-dir)")
    ap.add_argument("--prepare", action="store_true")
    a = ap.parse_args()

    if a.width is not None and not 0 < a.width <= 1:
        sys.exit(f"make_case.py: --width {a.width} m: must be in (0, 1] m")
    if a.cells is None:
        a.cells = f"{round((a.width or 0.15) / (0.2 / 60))}x60x3"
    m = re.fullmatch(r"(\d+)x(\d+)x(\d+)", a.cells)
    if not m:
        sys.exit(f"make_case.py: --cells '{a.cells}' is not NXxNYxNZ, e.g. 45x60x3")
    wall = walls[a.variant]
    if a.calibration and "calibration" not in wall["files"].values():
        takers = [n for n, w in walls.items() if "calibration" in w["files"].values()]
        sys.exit(f"make_case.py: --calibration is for --variant {' or '.join(takers)} only")
    if a.wall_friction is not None and not 0 < a.wall_friction <= 10:
        sys.exit(f"make_case.py: --wall-friction {a.wall_friction}: must be in (0, 10]")

    for name, value, lo, hi in (("--velocity", a.velocity, 0.0, 20.0), ("--restitution", a.restitution, 0.0, 1.0),
                                ("--friction-angle", a.friction_angle, 0.0, 90.0),
                                ("--height", a.height, 0.0, 10.0), ("--thickness", a.thickness, 0.0, 1.0),
                                ("--diameter", a.diameter, 0.0, 0.1), ("--particle-density", a.particle_density, 0.0, 25000.0),
                                ("--gas-density", a.gas_density, 0.0, 2000.0), ("--gas-viscosity", a.gas_viscosity, 0.0, 1.0),
                                ("--bed-height", a.bed_height, 0.0, 10.0),
                                ("--initial-solids-fraction", a.initial_solids_fraction, 0.0, 0.74),
                                ("--wall-restitution", a.wall_restitution, 0.0, 1.0),
                                ("--alpha-max", a.alpha_max, 0.3, 0.74),
                                ("--alpha-min-friction", a.alpha_min_friction, 0.0, 0.74)):
        if value is not None and not lo < value <= hi:
            sys.exit(f"make_case.py: {name} {value}: must be in ({lo:g}, {hi:g}]")
    if a.specularity is not None and not 0 <= a.specularity <= 1:   # 0 is a free-slip wall
        sys.exit(f"make_case.py: --specularity {a.specularity}: must be in [0, 1]")
    if a.bed_height is not None and a.bed_height >= (a.height or 0.2):
        sys.exit(f"make_case.py: --bed-height {a.bed_height}: must be below the box height {a.height or 0.2} m")

    out = os.path.abspath(a.out)
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "template"), out)
    walls = os.path.join(out, "constant", "frontRearWalls")
    os.makedirs(walls)
    variant = os.path.join(VARIANTS, a.variant)
    wall_files = [os.path.join(walls, n) for n in ("U.particles", "Theta.particles")]
    for path in wall_files:
        shutil.copy(os.path.join(variant, os.path.basename(path)), walls)
    for name, option in wall["files"].items():
        shutil.copy(getattr(a, option) or os.path.join(variant, name), os.path.join(out, "constant", name))

    if a.width is not None or a.height is not None or a.thickness is not None:
        W, H, Z = a.width or 0.15, a.height or 0.2, a.thickness or 0.01
        mesh = os.path.join(out, "system", "blockMeshDict")
        with open(mesh) as f:
            text = f.read()
        vertices = (f"vertices\n(\n    (0 0 0) ({W!r} 0 0) ({W!r} {H!r} 0) (0 {H!r} 0)\n"
                    f"    (0 0 {Z!r}) ({W!r} 0 {Z!r}) ({W!r} {H!r} {Z!r}) (0 {H!r} {Z!r})\n);")
        text, n = re.subn(r"^vertices\s*\(.*?^\);", lambda _: vertices, text, flags=re.M | re.S)
        if n != 1:
            sys.exit(f"make_case.py: expected one vertices list in {mesh}, found {n}")
        with open(mesh, "w") as f:
            f.write(text)
    if a.velocity is not None:
        u_air = os.path.join(out, "0.orig", "U.air")
        vector = r"uniform \([^)]*\)"
        set_keyword(u_air, "inletVelocity", f"uniform (0 {a.velocity!r} 0)", 1, vector)
        # the first guess of the patch value: interstitial under the initial alpha_s = 0.6
        set_keyword(u_air, "value", f"uniform (0 {a.velocity / (1 - (a.initial_solids_fraction or 0.6))!r} 0)",
                    1, vector)
    if a.restitution is not None:
        set_keyword(os.path.join(out, "constant", "turbulenceProperties.particles"), "e", repr(a.restitution), 1)
    wall_e = a.wall_restitution if a.wall_restitution is not None else a.restitution
    if wall_e is not None:   # the side walls' granular temperature
        set_keyword(os.path.join(out, "0.orig", "Theta.particles"), "restitutionCoefficient", repr(wall_e), 1)
    if a.friction_angle is not None:
        set_keyword(os.path.join(out, "constant", "turbulenceProperties.particles"), "phi", repr(a.friction_angle), 1)
    constant = os.path.join(out, "constant")
    if a.specularity is not None:   # the side walls
        for path in [os.path.join(out, "0.orig", n) for n in ("U.particles", "Theta.particles")]:
            set_keyword(path, "specularityCoefficient", repr(a.specularity), 1)
    # the front and rear walls: each entry the variant takes, in whichever of its files has it
    values = {"specularity": a.specularity, "wall_restitution": wall_e, "wall_friction": a.wall_friction}
    for key, option in wall["settings"].items():
        if values[option] is None:
            continue
        holders = [p for p in wall_files if has_entry(p, key)]
        if not holders:
            sys.exit(f"make_case.py: variants/{a.variant}/variant.json sets '{key}', which neither wall file has")
        for path in holders:
            set_keyword(path, key, repr(values[option]), 1)
    if a.alpha_max is not None:
        set_keyword(os.path.join(constant, "phaseProperties"), "alphaMax", repr(a.alpha_max), 1)
        set_keyword(os.path.join(constant, "turbulenceProperties.particles"), "alphaMax", repr(a.alpha_max), 1)
    if a.alpha_min_friction is not None:
        set_keyword(os.path.join(constant, "turbulenceProperties.particles"), "alphaMinFriction",
                    repr(a.alpha_min_friction), 1)
    if a.diameter is not None:
        with open(os.path.join(constant, "phaseProperties")) as f:   # the particles' d comes first
            text = f.read().replace("constantCoeffs  { d 1.14e-3; }", f"constantCoeffs  {{ d {a.diameter!r}; }}", 1)
        with open(os.path.join(constant, "phaseProperties"), "w") as f:
            f.write(text)
    if a.particle_density is not None:
        set_braced(os.path.join(constant, "thermophysicalProperties.particles"), "equationOfState", "rho",
                   repr(a.particle_density))
    if a.drag == "Gidaspow":
        phases = os.path.join(constant, "phaseProperties")
        with open(phases) as f:
            text = f.read()
        line = "        type            Beetstra;   // foam-side/tfm: Beetstra, van der Hoef & Kuipers (2007)\n"
        if text.count(line) != 1:
            sys.exit(f"make_case.py: expected the one Beetstra drag entry in {phases}")
        with open(phases, "w") as f:
            f.write(text.replace(line, "        type            GidaspowErgunWenYu;   // OpenFOAM's: Ergun / Wen & Yu\n"))
    air = os.path.join(constant, "thermophysicalProperties.air")
    if a.gas_density is not None:
        set_braced(air, "equationOfState", "rho", repr(a.gas_density))
    if a.gas_viscosity is not None:
        set_braced(air, "transport", "mu", repr(a.gas_viscosity))
    if a.bed_height is not None or a.initial_solids_fraction is not None:
        fields = os.path.join(out, "system", "setFieldsDict")
        a0 = a.initial_solids_fraction or 0.6
        set_keyword(fields, "box", f"(-1 -1 -1) (1 {a.bed_height or 0.06!r} 1)", 1, r"\([^)]*\)\s*\([^)]*\)")
        with open(fields) as f:
            text = f.read()
        for phase, template, value in (("air", "0.4", 1 - a0), ("particles", "0.6", a0)):
            line = f"volScalarFieldValue alpha.{phase} {template}\n"
            if text.count(line) != 1:
                sys.exit(f"make_case.py: expected one '{line.strip()}' in {fields}")
            text = text.replace(line, f"volScalarFieldValue alpha.{phase} {value!r}\n")
        with open(fields, "w") as f:
            f.write(text)
    density = os.path.join(out, "system", "meshDensity")
    for key, n in zip(("nx", "ny", "nz"), m.groups()):
        set_entry(density, key, n)
    control = os.path.join(out, "system", "controlDict")
    if a.end_time is not None:
        set_entry(control, "endTime", repr(a.end_time))
    if a.delta_t is not None:
        set_entry(control, "deltaT", repr(a.delta_t))
    if a.fixed_step:
        set_entry(control, "adjustTimeStep", "no")
    if a.write_interval is not None:
        set_entry(control, "writeInterval", repr(a.write_interval))
    if a.start_from_latest:
        set_entry(control, "startFrom", "latestTime")
    if a.purge_write is not None:
        if a.purge_write < 0:
            sys.exit(f"make_case.py: --purge-write {a.purge_write}: must be >= 0 (0 keeps every write)")
        set_entry(control, "purgeWrite", str(a.purge_write))
    if wall["libraries"] and not a.lib_dir:
        sys.exit(f"make_case.py: --variant {a.variant} needs --lib-dir (its wall patches are ligfoam's: "
                 f"{', '.join(wall['libraries'])})")
    if a.theta_slip_production == "off" and not a.lib_dir:
        sys.exit("make_case.py: --theta-slip-production off needs --lib-dir (its fvOption is ligfoam's)")
    if a.lib_dir:
        names = ["libligfoamTfmWallSlip.so", "libligfoamTfmBeetstraDrag.so", "libligfoamTfmJohnsonJackson.so",
                 *wall["libraries"]]
        if a.theta_slip_production == "off":
            names.append("libligfoamTfmThetaSources.so")
        libs = " ".join(f'"{os.path.join(os.path.abspath(a.lib_dir), n)}"' for n in names)
        set_entry(control, "libs", f"({libs})")
    if a.theta_slip_production == "off":
        turbulence = open(os.path.join(out, "constant", "turbulenceProperties.particles")).read()
        residual = re.search(r"^\s*residualAlpha\s+([^;\s]+);", turbulence, re.M).group(1)
        with open(os.path.join(out, "system", "fvOptions"), "w") as f:
            f.write(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object fvOptions; }}

// v1912's mean-slip production of Theta (Koch's J2) taken out of the kinetic theory's Theta
// equation: MFIX's Syamlal-O'Brien model, the paper's TFM, has none (docs/tfm.md)
noThetaSlipProduction
{{
    type            ligfoamNoThetaSlipProduction;
    phase           particles;
    residualAlpha   {residual};     // the kinetic theory's (turbulenceProperties.particles)
}}
""")
    if a.np > 1:
        set_entry(os.path.join(out, "system", "decomposeParDict"), "numberOfSubdomains", str(a.np))
        with open(os.path.join(out, "system", "decomposeParDict")) as f:
            text = f.read()
        with open(os.path.join(out, "system", "decomposeParDict"), "w") as f:
            f.write(re.sub(r"n \(\d+ 1 1\)", f"n ({a.np} 1 1)", text))

    if a.prepare:
        os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
        run(["blockMesh"], out)
        shutil.copytree(os.path.join(out, "0.orig"), os.path.join(out, "0"))
        run(["setFields"], out)
        if a.np > 1:
            # decomposePar with our libraries loaded crashes when its processor Time objects
            # unload them (seen with all three loaded); without them it copies the patch entries
            # of our types verbatim (generic patch fields), which is all it needs to do.
            with open(control) as f:
                kept = f.read()
            set_entry(control, "libs", "()")
            try:
                run(["decomposePar", "-force"], out)
            finally:
                with open(control, "w") as f:
                    f.write(kept)
    print(f"made {a.variant} case in {out} ({a.cells} cells)")


if __name__ == "__main__":
    main()
