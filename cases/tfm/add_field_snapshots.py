#!/usr/bin/env python3
"""Add HDF5 field snapshots (the ligfoamFieldSnapshots function object of
foam-side/tfm-sampling) to a TFM case made by make_case.py (the command line of
launcher/ligfoam/tfm_writer.py's add_field_snapshots): alpha_s and the solids velocity, and
Theta where the solids' model is the kinetic theory.

Writes <case>/system/fieldSnapshots and includes it from the case's controlDict
(`functions { #include "fieldSnapshots" }`); the tracked template is not touched.

usage: add_field_snapshots.py --case DIR --lib-dir DIR [--interval 0.02] [--file NAME]
                              [--cells NXxNYxNZ] [--variant NAME] [--overwrite | --resume]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "launcher"))
from ligfoam.tfm_writer import CaseWriteError, add_field_snapshots, cells_of  # noqa: E402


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
    try:
        path = add_field_snapshots(a.case, a.lib_dir, a.interval, cells_of(a.cells) if a.cells else None, a.variant,
                                   a.file, a.overwrite, a.resume)
    except CaseWriteError as e:
        sys.exit(f"add_field_snapshots.py: {e}")
    print(f"field snapshots every {a.interval} s into {path}")


if __name__ == "__main__":
    main()
