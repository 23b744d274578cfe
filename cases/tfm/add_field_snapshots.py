#!/usr/bin/env python3
"""Add HDF5 field snapshots (the ligfoamFieldSnapshots function object of
foam-side/tfm-sampling) to a TFM case made by make_case.py: alpha_s and the solids velocity, and
Theta where the solids' model is the kinetic theory.

Writes <case>/system/fieldSnapshots and includes it from the case's controlDict
(`functions { #include "fieldSnapshots" }`); the tracked template is not touched.

usage: add_field_snapshots.py --case DIR --lib-dir DIR [--interval 0.02] [--file NAME]
                              [--cells NXxNYxNZ] [--variant NAME] [--overwrite | --resume]
"""
import argparse
import os
import re
import sys


def patch_type(path):
    with open(path) as f:
        m = re.search(r"^\s*type\s+(\w+)\s*;", f.read(), re.M)
    return m.group(1) if m else None


def case_variant(case):
    """The wall variant (cases/tfm/variants) whose front and rear walls' solids condition the case has."""
    mine = patch_type(os.path.join(case, "constant", "frontRearWalls", "U.particles"))
    variants = os.path.join(os.path.dirname(os.path.abspath(__file__)), "variants")
    found = [v for v in sorted(os.listdir(variants))
             if patch_type(os.path.join(variants, v, "U.particles")) == mine]
    if len(found) != 1:
        sys.exit(f"add_field_snapshots.py: {case}: its front and rear walls ({mine}) are not one variant's; "
                 "give --variant")
    return found[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--case", required=True)
    ap.add_argument("--lib-dir", required=True, help="directory of libligfoamTfmSampling.so")
    ap.add_argument("--interval", type=float, default=0.02, help="frame interval [s] (50 Hz: 0.02)")
    ap.add_argument("--file", default="fieldSnapshots.h5", help="output, relative to the case")
    ap.add_argument("--cells", help="grid nx x ny x nz (default: the mesh at 3.333 mm cells)")
    ap.add_argument("--variant", help="recorded in the file's case JSON (default: from the case)")
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--overwrite", action="store_true", help="replace an existing output file")
    mode.add_argument("--resume", action="store_true", help="a restarted run continues an existing output "
                      "file, dropping its frames after the start time")
    a = ap.parse_args()

    case = os.path.abspath(a.case)
    control = os.path.join(case, "system", "controlDict")
    if not os.path.isfile(control):
        sys.exit(f"add_field_snapshots.py: no {control} (make the case with make_case.py first)")
    lib = os.path.join(os.path.abspath(a.lib_dir), "libligfoamTfmSampling.so")
    if not os.path.isfile(lib):
        sys.exit(f"add_field_snapshots.py: {lib} not found (build the target ligfoamTfmSampling)")
    with open(control) as f:
        text = f.read()
    if re.search(r"^functions\b", text, re.M):
        sys.exit(f"add_field_snapshots.py: {control} already has a 'functions' entry")
    variant = a.variant or case_variant(case)
    # the kinetic theory's granular temperature, where the case has one (not phasePressure's)
    with open(os.path.join(case, "constant", "turbulenceProperties.particles")) as f:
        kinetic = re.search(r"^\s*RASModel\s+kineticTheory;", f.read(), re.M)
    theta = "    granularTemperature Theta.particles;\n" if kinetic else ""
    cells = ""
    if a.cells:
        m = re.fullmatch(r"(\d+)x(\d+)x(\d+)", a.cells)
        if not m:
            sys.exit(f"add_field_snapshots.py: --cells '{a.cells}' is not NXxNYxNZ, e.g. 45x60x3")
        cells = f"    cells           ({' '.join(m.groups())});\n"
    entry = (
        "// ligfoam: alpha.particles, U.particles (and Theta) on the bed grid into HDF5 (add_field_snapshots.py)\n"
        "fieldSnapshots\n{\n"
        "    type            ligfoamFieldSnapshots;\n"
        f'    libs            ("{lib}");\n'
        "    writeControl    adjustableRunTime;\n"
        f"    writeInterval   {a.interval!r};\n"
        f'    file            "{a.file}";\n'
        f"{cells}"
        f"{theta}"
        f"    overwrite       {'true' if a.overwrite else 'false'};\n"
        f"    resume          {'true' if a.resume else 'false'};\n"
        f"    caseInfo        {{ variant {variant}; }}\n"
        "}\n")
    with open(os.path.join(case, "system", "fieldSnapshots"), "w") as f:
        f.write(entry)
    with open(control, "a") as f:
        f.write('\nfunctions\n{\n    #include "fieldSnapshots"\n}\n')
    print(f"field snapshots every {a.interval} s into {os.path.join(case, a.file)}")


if __name__ == "__main__":
    main()
