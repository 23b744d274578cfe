#!/usr/bin/env python3
"""Make a runnable TFM rerun case from cases/tfm/template and one wall variant.

The two variants differ only in constant/frontRearWalls/{U,Theta}.particles (and the newBC one
also has constant/wallCalibration); everything else is the template. The tracked files are never
edited: the case is written to --out.

usage: make_case.py --variant newBC|JJ --out DIR [--calibration FILE] [--cells 45x60x3]
                    [--end-time T] [--delta-t DT] [--fixed-step] [--write-interval W]
                    [--purge-write N] [--start-from-latest] [--lib-dir DIR]
                    [--velocity U] [--restitution E] [--friction-angle DEG] [--np N] [--prepare]

--prepare runs blockMesh, copies 0.orig to 0, runs setFields and (with --np > 1) decomposePar.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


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


def run(cmd, cwd):
    log = os.path.join(cwd, "log." + os.path.basename(cmd[0]))
    with open(log, "w") as out:
        if subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT) != 0:
            sys.exit(f"make_case.py: {' '.join(cmd)} failed; see {log}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--variant", required=True, choices=["newBC", "JJ"])
    ap.add_argument("--out", required=True)
    ap.add_argument("--calibration", help="wallCalibration file (A, B, Z) for newBC; "
                    "default: the provisional cases/tfm/variants/newBC/wallCalibration")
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
    ap.add_argument("--prepare", action="store_true")
    a = ap.parse_args()

    if a.width is not None and not 0 < a.width <= 1:
        sys.exit(f"make_case.py: --width {a.width} m: must be in (0, 1] m")
    if a.cells is None:
        a.cells = f"{round((a.width or 0.15) / (0.2 / 60))}x60x3"
    m = re.fullmatch(r"(\d+)x(\d+)x(\d+)", a.cells)
    if not m:
        sys.exit(f"make_case.py: --cells '{a.cells}' is not NXxNYxNZ, e.g. 45x60x3")
    if a.variant == "JJ" and a.calibration:
        sys.exit("make_case.py: --calibration is for --variant newBC only")

    for name, value, lo, hi in (("--velocity", a.velocity, 0.0, 20.0), ("--restitution", a.restitution, 0.0, 1.0),
                                ("--friction-angle", a.friction_angle, 0.0, 90.0)):
        if value is not None and not lo < value <= hi:
            sys.exit(f"make_case.py: {name} {value}: must be in ({lo:g}, {hi:g}]")

    out = os.path.abspath(a.out)
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "template"), out)
    walls = os.path.join(out, "constant", "frontRearWalls")
    os.makedirs(walls)
    variant = os.path.join(HERE, "variants", a.variant)
    for name in ("U.particles", "Theta.particles"):
        shutil.copy(os.path.join(variant, name), walls)
    if a.variant == "newBC":
        shutil.copy(a.calibration or os.path.join(variant, "wallCalibration"),
                    os.path.join(out, "constant", "wallCalibration"))

    if a.width is not None:
        mesh = os.path.join(out, "system", "blockMeshDict")
        with open(mesh) as f:
            text = f.read()
        text, n = re.subn(r"\(0\.15 ", f"({a.width!r} ", text)
        if n != 4:
            sys.exit(f"make_case.py: expected 4 vertices at x = 0.15 in {mesh}, found {n}")
        with open(mesh, "w") as f:
            f.write(text)
    if a.velocity is not None:
        u_air = os.path.join(out, "0.orig", "U.air")
        vector = r"uniform \([^)]*\)"
        set_keyword(u_air, "inletVelocity", f"uniform (0 {a.velocity!r} 0)", 1, vector)
        # the first guess of the patch value: interstitial under the initial alpha_s = 0.6
        set_keyword(u_air, "value", f"uniform (0 {a.velocity / 0.4!r} 0)", 1, vector)
    if a.restitution is not None:
        set_keyword(os.path.join(out, "constant", "turbulenceProperties.particles"), "e", repr(a.restitution), 1)
        set_keyword(os.path.join(out, "0.orig", "Theta.particles"), "restitutionCoefficient", repr(a.restitution), 1)
        if a.variant == "JJ":
            set_keyword(os.path.join(walls, "Theta.particles"), "restitutionCoefficient", repr(a.restitution), 1)
    if a.friction_angle is not None:
        set_keyword(os.path.join(out, "constant", "turbulenceProperties.particles"), "phi", repr(a.friction_angle), 1)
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
    if a.lib_dir:
        libs = " ".join(f'"{os.path.join(os.path.abspath(a.lib_dir), n)}"'
                        for n in ("libligfoamTfmWallSlip.so", "libligfoamTfmBeetstraDrag.so",
                                  "libligfoamTfmJohnsonJackson.so"))
        set_entry(control, "libs", f"({libs})")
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
