#!/usr/bin/env python3
"""Make a runnable TFM rerun case from cases/tfm/template and one wall variant: the command line
of the launcher's TFM case writer (launcher/ligfoam/tfm_writer.py, which says what a variant is),
for cases by hand. `ligfoam tfm` writes a case file's rerun with the same writer.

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
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "launcher"))
from ligfoam.casefile_keys import words  # noqa: E402
from ligfoam.tfm_writer import DRAG_LAWS, CaseWriteError, TfmCase, cells_of, default_cells, variants, write  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--variant", required=True, choices=list(variants()))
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
    ap.add_argument("--drag", choices=list(DRAG_LAWS), help="drag law: ligfoam's Beetstra (the "
                    "template's) or OpenFOAM's GidaspowErgunWenYu")
    ap.add_argument("--theta-slip-production", choices=words("tfm", "theta_slip_production"), default="on",
                    help="v1912's production of Theta by the mean slip (Koch's J2): on (v1912's), or off "
                         "(MFIX's model; the fvOption ligfoamNoThetaSlipProduction takes it out; needs --lib-dir)")
    ap.add_argument("--prepare", action="store_true")
    a = vars(ap.parse_args())
    out = a.pop("out")
    try:
        if a["cells"] is not None:
            a["cells"] = cells_of(a["cells"])
        case = TfmCase(**a)
        write(case, out)
    except CaseWriteError as e:
        sys.exit(f"make_case.py: {e}")
    cells = case.cells or default_cells(case.width)
    print(f"made {case.variant} case in {os.path.abspath(out)} ({'x'.join(map(str, cells))} cells)")


if __name__ == "__main__":
    main()
