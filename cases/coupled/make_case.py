#!/usr/bin/env python3
"""Write a ligfoamCoupledFoam case: the bed of case 1 or a validation case. The command line of
the launcher's coupled case writer (launcher/ligfoam/coupled_writer.py; its presets are below);
`ligfoam run` writes a case file's run with the same writer.

    make_case.py <preset> <output dir> [--restart FILE] [--velocity U] [--end-time T] [...]

The output directory must not exist (runs never overwrite anything).

"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "launcher"))
from ligfoam.coupled_writer import PRESET_SUMMARY, PRESETS, CaseWriteError, CoupledCase, write  # noqa: E402


def dem_value(item):
    """A --dem KEY=NUMBER as (key, number)."""
    key, sep, value = item.partition("=")
    try:
        number = float(value)
    except ValueError:
        sep = ""
    if not sep or not key or key == "box":
        raise CaseWriteError(f"--dem {item!r}: expected KEY=NUMBER")
    return key, number


def main():
    ap = argparse.ArgumentParser(description=__doc__ + PRESET_SUMMARY, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("preset", choices=sorted(PRESETS))
    ap.add_argument("output")
    ap.add_argument("--restart", help="packed-bed restart (ligfoam-pack-bed's packedBed.restart)")
    ap.add_argument("--velocity", type=float, help="inlet superficial velocity [m/s]")
    ap.add_argument("--end-time", type=float)
    ap.add_argument("--delta-t", type=float)
    ap.add_argument("--width", type=float, help="bed width W [m] (and cells in x = W / 3.333 mm for the bed presets)")
    ap.add_argument("--height", type=float, help="bed height H [m]")
    ap.add_argument("--thickness", type=float, help="bed thickness Z [m]")
    ap.add_argument("--cell-size", type=float, help="cubic cell [m]: cells = box / size (the bed presets: "
                    "3.333 mm)")
    ap.add_argument("--gas-density", type=float, help="rho_g [kg/m^3] (default 1.2)")
    ap.add_argument("--gas-viscosity", type=float, help="mu_g [Pa s] (default 1.8e-5)")
    ap.add_argument("--contact-model", default="hooke/stiffness",
                    help="the DEM contact law, one of ligfoam-dem-check --list-contact-models (the hertz material: "
                         "--dem youngsModulus=... poissonRatio=...; the solver refuses another with the list)")
    ap.add_argument("--drag-model", default="Beetstra",
                    help="the coupled run's drag law, one of coupling/DragLaw.hpp's (ligfoam-umf --list-laws; "
                         "the solver refuses another before it starts)")
    ap.add_argument("--sweep", help="sweep preset: comma-separated superficial velocities [m/s]")
    ap.add_argument("--hold", type=float, default=0.25, help="sweep preset: time per velocity [s]")
    ap.add_argument("--snapshot-rate", type=float)
    ap.add_argument("--dem", action="append", default=[], metavar="KEY=VALUE",
                    help="a DEM parameter of the case (repeatable), e.g. restitution=0.5 timeStep=1e-6")
    ap.add_argument("--write-interval", type=float, help="OpenFOAM field output interval [s]")
    ap.add_argument("--checkpoint-interval", type=float,
                    help="simulated time between checkpoints [s], at field writes (0: every write)")
    ap.add_argument("--frozen", action="store_true", help="particles held fixed (no DEM advance)")
    ap.add_argument("--np", type=int, default=1,
                    help="ranks: writes system/decomposeParDict (simple; run decomposePar, then "
                         "mpirun -np N ligfoamCoupledFoam -parallel)")
    ap.add_argument("--decompose", choices=["x", "y"], default="x",
                    help="axis of the OpenFOAM split (x: along LIGGGHTS' split, mostly local exchange; "
                         "y: across it, for tests)")
    ap.add_argument("--particle-forces", metavar="FILE",
                    help="diagnostic: per-particle beta and drag of every step to FILE.<rank>")
    ap.add_argument("--binary", action="store_true", help="binary field output")
    ap.add_argument("--pressure-tolerance", type=float, metavar="TOL",
                    help="every p_rgh solve to this tolerance, relTol 0 (for comparisons across rank "
                         "counts, where the default 1e-3 of the first corrector would dominate)")
    ap.add_argument("--relative-restart", action="store_true",
                    help="write the restart path relative to the case (the committed template)")
    a = vars(ap.parse_args())
    preset, out = a.pop("preset"), a.pop("output")
    try:
        a["dem"] = dict(dem_value(item) for item in a["dem"])
        if a["sweep"]:
            try:
                a["sweep"] = tuple(float(u) for u in a["sweep"].split(","))
            except ValueError:
                raise CaseWriteError(f"--sweep {a['sweep']!r}: expected comma-separated velocities, e.g. 0.3,0.6,0.9")
        box, cells = write(CoupledCase(preset, **a), out)
    except CaseWriteError as e:
        sys.exit(f"make_case.py: {e}")
    print(f"wrote {out} ({preset}: {' x '.join(map(str, cells))} cells over {' x '.join(map(str, box))} m)")


if __name__ == "__main__":
    main()
