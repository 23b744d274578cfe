#!/usr/bin/env python3
"""Write a ligfoamCoupledFoam case: the bed of case 1 (the template) or a validation case.

    make_case.py <preset> <output dir> [--restart FILE] [--velocity U] [--end-time T] [...]

Presets (the same files, different parameters; see cases/coupled/README.md):
  bed          case 1: 0.15 x 0.2 x 0.01 m, 45 x 60 x 3 cells of 3.333 mm, inlet superficial
               1.24 m/s = 2 U_mf, fixed pressure on top, gas no-slip on the walls, packed bed
               from --restart.
  fixedBed     a frozen packed bed in a 1-cell-wide column (slip walls): pressure drop against
               Beetstra for the measured packing (1D: the layer solids fractions are exact).
  budget       the fixedBed column, particles free (fluidizing at --velocity): momentum budget.
  settling     one glass sphere falling from rest in still gas (column 0.02 x 0.2 x 0.02 m,
               1 x 10 x 1 cells, closed bottom).
  terminal     one glass sphere at rest in the same column with the gas rising at --velocity
               (the Beetstra terminal velocity: the sphere should stay where it is).
  hydrostatic  one neutrally buoyant sphere (rho_s = rho_g) at rest in the same column.
  sweep        a packed bed with a stepped inlet velocity table (--sweep U1,U2,..., --hold T).
The output directory must not exist (runs never overwrite anything).
"""
import argparse
import json
import os
import sys

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  ligfoam coupled CFD-DEM case, preset {preset} (written by cases/coupled/make_case.py)
\\*---------------------------------------------------------------------------*/
FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}
"""


def foam_file(path, preset, cls, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(preset=preset, cls=cls, obj=obj) + body)


def dict_text(d, indent=0):
    pad = "    " * indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append(f"{pad}{k}\n{pad}{{\n{dict_text(v, indent + 1)}{pad}}}\n")
        else:
            out.append(f"{pad}{k:<20} {v};\n")
    return "".join(out)


PRESETS = {
    # size (W H Z) [m], cells, walls, inlet superficial velocity [m/s], deltaT, endTime, write
    "bed": dict(size=(0.15, 0.2, 0.01), cells=(45, 60, 3), walls="noSlip", velocity=1.24,
                deltaT=1e-4, endTime=1.0, writeInterval=0.02, frozen=False, snapshotRate=50,
                # a checkpoint (about 0.4 s of wall time on the full bed) per 5 field writes:
                # a killed run loses at most about 7 min (1000 CFD steps)
                checkpointInterval=0.1,
                # Table 2, case 1 (the DemParameters defaults, written out for the reader)
                dem={"restitution": 0.9, "frictionCoefficient": 0.57735026918962573}),
    "fixedBed": dict(size=(0.01, 0.2, 0.01), cells=(1, 60, 1), walls="slip", velocity=0.3,
                     deltaT=1e-4, endTime=0.01, writeInterval=0.01, frozen=True, snapshotRate=0),
    "budget": dict(size=(0.01, 0.2, 0.01), cells=(1, 60, 1), walls="slip", velocity=1.24,
                   deltaT=1e-4, endTime=0.01, writeInterval=0.01, frozen=False, snapshotRate=0),
    "settling": dict(size=(0.02, 0.2, 0.02), cells=(1, 10, 1), walls="slip", velocity=0.0,
                     deltaT=1e-4, endTime=0.18, writeInterval=0.18, frozen=False, snapshotRate=50,
                     positions=[(0.01, 0.19, 0.01)]),
    "terminal": dict(size=(0.02, 0.2, 0.02), cells=(1, 10, 1), walls="slip", velocity=6.0,
                     deltaT=1e-4, endTime=0.3, writeInterval=0.3, frozen=False, snapshotRate=0,
                     positions=[(0.01, 0.1, 0.01)]),
    "hydrostatic": dict(size=(0.02, 0.2, 0.02), cells=(1, 10, 1), walls="slip", velocity=0.0,
                        deltaT=1e-4, endTime=0.1, writeInterval=0.1, frozen=False, snapshotRate=0,
                        positions=[(0.01, 0.1, 0.01)],
                        # rho_s = rho_g; soft springs keep the collision-resolving step check
                        # satisfiable for so light a sphere (it never touches anything)
                        dem={"particleDensity": 1.2, "normalStiffness": 1e-3,
                             "tangentialStiffness": 5e-4}),
    "sweep": dict(size=(0.02, 0.2, 0.01), cells=(6, 60, 3), walls="noSlip", velocity=None,
                  deltaT=1e-4, endTime=None, writeInterval=0.5, frozen=False, snapshotRate=0),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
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
    ap.add_argument("--contact-model", choices=["hooke/stiffness", "hertz"], default="hooke/stiffness",
                    help="the DEM contact law (the hertz material: --dem youngsModulus=... poissonRatio=...)")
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
    a = ap.parse_args()

    p = dict(PRESETS[a.preset])
    if os.path.exists(a.output):
        sys.exit(f"make_case.py: {a.output} exists; choose a new directory")
    if a.velocity is not None:
        p["velocity"] = a.velocity
    if a.end_time is not None:
        p["endTime"] = a.end_time
    if a.delta_t is not None:
        p["deltaT"] = a.delta_t
    if a.snapshot_rate is not None:
        p["snapshotRate"] = a.snapshot_rate
    if a.write_interval is not None:
        p["writeInterval"] = a.write_interval
    if a.checkpoint_interval is not None:
        p["checkpointInterval"] = a.checkpoint_interval
    if a.frozen:
        p["frozen"] = True
    if a.np < 1:
        sys.exit(f"make_case.py: --np {a.np}: must be at least 1")
    W, H, Z = p["size"]
    nx, ny, nz = p["cells"]
    cell = H / ny  # the bed presets' cubes (3.333 mm)
    W, H, Z = a.width or W, a.height or H, a.thickness or Z
    if a.cell_size is not None:
        if a.preset not in ("bed", "sweep"):
            sys.exit(f"make_case.py: --cell-size is for the bed presets (bed, sweep), not {a.preset}")
        cell = a.cell_size
    if a.preset in ("bed", "sweep"):
        nx, ny, nz = (max(1, round(length / cell)) for length in (W, H, Z))
        if any(abs(n * cell - length) > 1e-6 * length for n, length in zip((nx, ny, nz), (W, H, Z))):
            sys.exit(f"make_case.py: {W:g} x {H:g} x {Z:g} m is not a whole number of {cell:g} m cells")
    if "positions" not in p and not a.restart:
        sys.exit(f"make_case.py: preset {a.preset} needs --restart (a packed bed)")

    inlet = "uniformFixedValue"
    if a.preset == "sweep":
        if not a.sweep:
            sys.exit("make_case.py: the sweep preset needs --sweep U1,U2,...")
        speeds = [float(s) for s in a.sweep.split(",")]
        rows, t = [], 0.0
        ramp = 0.01  # 10 ms ramps between the plateaus
        for i, u in enumerate(speeds):
            rows.append(f"({t + (ramp if i else 0):.6g} (0 {u:.6g} 0))")
            t += a.hold
            rows.append(f"({t:.6g} (0 {u:.6g} 0))")
        p["endTime"] = t
        inletU = f"uniformValue table ( {' '.join(rows)} );"
    else:
        inletU = f"uniformValue constant (0 {p['velocity']!r} 0);"

    out = a.output
    pr = a.preset
    foam_file(f"{out}/system/blockMeshDict", pr, "dictionary", "blockMeshDict", f"""
scale 1;
vertices ( (0 0 0) ({W} 0 0) ({W} {H} 0) (0 {H} 0) (0 0 {Z}) ({W} 0 {Z}) ({W} {H} {Z}) (0 {H} {Z}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1) );
boundary
(
    inlet     {{ type patch; faces ((1 5 4 0)); }}
    outlet    {{ type patch; faces ((3 7 6 2)); }}
    sideWalls {{ type wall;  faces ((0 4 7 3) (2 6 5 1)); }}
    frontWall {{ type wall;  faces ((0 3 2 1)); }}
    rearWall  {{ type wall;  faces ((4 5 6 7)); }}
);
""")
    foam_file(f"{out}/system/controlDict", pr, "dictionary", "controlDict", f"""
application     ligfoamCoupledFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {p['endTime']:.9g};
deltaT          {p['deltaT']:.9g};
writeControl    runTime;
writeInterval   {p['writeInterval']:.9g};
purgeWrite      0;
writeFormat     {'binary' if a.binary else 'ascii'};
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
adjustTimeStep  no;
""")
    if a.np > 1:
        # LIGGGHTS splits the box along x into equal slabs (BedScript: processors * 1 1); the same
        # split of the mesh keeps most particles' cells on their own rank
        # (docs/parallel-exchange.md). Any split is correct, only slower.
        n = f"({a.np} 1 1)" if a.decompose == "x" else f"(1 {a.np} 1)"
        foam_file(f"{out}/system/decomposeParDict", pr, "dictionary", "decomposeParDict", f"""
numberOfSubdomains {a.np};
method          simple;
coeffs
{{
    n           {n};
    delta       0.001;
}}
""")
    foam_file(f"{out}/system/fvSchemes", pr, "dictionary", "fvSchemes", """
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(phi,U)      Gauss limitedLinearV 1;   // second order, bounded (the paper: second order)
    div(((voidfraction*nu)*dev2(T(grad(U))))) Gauss linear;
}
// orthogonal: the solver accepts only uniform Cartesian meshes (cartesianMeshQuery), on which the
// non-orthogonal correction is zero; "corrected" would compute it (a full gradient) every time
laplacianSchemes { default Gauss linear orthogonal; }
interpolationSchemes { default linear; }
snGradSchemes   { default orthogonal; }
""")
    # The pressure solver: in a serial run PCG with one structured multigrid V-cycle per
    # iteration (cartesianMG, foam-side cartesianMGPreconditioner.H), which works on the grid's
    # arrays; decomposed, GAMG (cartesianMG needs one uncoupled block).
    # --pressure-tolerance: every solve to that tolerance, the final one included
    first = (f"tolerance {a.pressure_tolerance:g}; relTol 0;" if a.pressure_tolerance is not None
             else "tolerance 1e-10; relTol 0.001;")
    final = ("p_rghFinal { $p_rgh; tolerance 1e-8; relTol 0; }" if a.pressure_tolerance is None
             else f"p_rghFinal {{ $p_rgh; }}   // --pressure-tolerance {a.pressure_tolerance:g}")
    if a.np > 1:
        pressureSolver = """// GAMG: on a decomposed mesh far fewer cycles than DIC-PCG's iterations to the same
    // tolerance (docs/coupled-solver.md, Cost).
    p_rgh      { solver GAMG; smoother GaussSeidel; nPreSweeps 0; nPostSweeps 1; nFinestSweeps 1;
                 """ + first + """ }"""
    else:
        pressureSolver = """// PCG preconditioned by a multigrid V-cycle on the structured grid (cartesianMG: serial runs;
    // make_case.py --np N > 1 writes GAMG): cheaper per cycle than GAMG's general face addressing
    // (docs/coupled-solver.md, Cost).
    p_rgh      { solver PCG; preconditioner cartesianMG; """ + first + """ }"""
    foam_file(f"{out}/system/fvSolution", pr, "dictionary", "fvSolution", """
solvers
{
    // The first PISO corrector only to relTol 1e-3: the second starts from a residual of 1e-3
    // whatever the first reached, and it sets the fluxes and the pressure force (a looser 1e-2
    // leaves a remainder that differs between 1 and 2 ranks beyond solver.parallel.dynamic's
    // limit). The second to 1e-8: below anything the validation resolves
    // (docs/coupled-solver.md, Cost).
    """ + pressureSolver + """
    """ + final + """
    // U (solved only with momentumPredictor yes, see PIMPLE below): 3-4 sweeps reach 1e-12 on
    // the bed, so 4 sweeps per residual check.
    U          { solver smoothSolver; smoother symGaussSeidel; nSweeps 4; tolerance 1e-12; relTol 0; }
    UFinal     { $U; }
}
// grad(U) once per step: the limiter of div(phi,U) and the stress term both take it (the same
// field bit for bit, one gradient fewer)
cache
{
    grad(U);
}
PIMPLE
{
    nOuterCorrectors 1;     // PISO
    nCorrectors      2;
    nNonOrthogonalCorrectors 0;
    // No momentum predictor: the step's U is the flux reconstruction U = reconstruct(phi)/eps
    // (pEqn.H) in any case, and the predictor's U, solved against the old pressure with the
    // implicit drag, is not: the pressure equation then starts further off, and needs about half
    // the cycles without it (validation: docs/coupled-solver.md, Cost).
    momentumPredictor no;
    pRefCell  0;
    pRefValue 0;
}
""")
    wallU = "type noSlip;" if p["walls"] == "noSlip" else "type slip;"
    foam_file(f"{out}/0/U", pr, "volVectorField", "U", f"""
// interstitial gas velocity; at the inlet voidfraction = 1, so this is the superficial velocity
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{{
    inlet     {{ type {inlet}; {inletU} }}
    outlet    {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
    sideWalls {{ {wallU} }}
    frontWall {{ {wallU} }}
    rearWall  {{ {wallU} }}
}}
""")
    foam_file(f"{out}/0/p_rgh", pr, "volScalarField", "p_rgh", """
// kinematic pressure without the hydrostatic part [m^2/s^2]; p [Pa] = rho_g (p_rgh + g.(x - x_top))
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    inlet     { type fixedFluxPressure; value uniform 0; }
    outlet    { type fixedValue; value uniform 0; }
    sideWalls { type fixedFluxPressure; value uniform 0; }
    frontWall { type fixedFluxPressure; value uniform 0; }
    rearWall  { type fixedFluxPressure; value uniform 0; }
}
""")
    foam_file(f"{out}/0/voidfraction", pr, "volScalarField", "voidfraction", """
// the internal values come from the particles; 1 at the inlet makes U there superficial
dimensions      [0 0 0 0 0 0 0];
internalField   uniform 1;
boundaryField
{
    inlet     { type fixedValue; value uniform 1; }
    outlet    { type zeroGradient; }
    sideWalls { type zeroGradient; }
    frontWall { type zeroGradient; }
    rearWall  { type zeroGradient; }
}
""")
    cp = {}
    if "positions" in p:
        cp["particleSource"] = "list"
        cp["particlePositions"] = "( " + " ".join(f"({x:.9g} {y:.9g} {z:.9g})" for x, y, z in p["positions"]) + " )"
    else:
        cp["particleSource"] = "restart"
        restart = os.path.abspath(a.restart)
        if a.relative_restart:
            restart = os.path.relpath(restart, os.path.abspath(out))
        cp["restartFile"] = f'"{restart}"'
    cp["frozenParticles"] = "true" if p["frozen"] else "false"
    cp["snapshotRate"] = f"{p['snapshotRate']:.9g}"
    if "checkpointInterval" in p:
        cp["checkpointInterval"] = f"{p['checkpointInterval']:.9g}"
    if a.particle_forces:
        cp["particleForcesFile"] = f'"{a.particle_forces}"'
    cp["gasDensity"] = repr(a.gas_density) if a.gas_density is not None else "1.2"
    cp["gasDynamicViscosity"] = repr(a.gas_viscosity) if a.gas_viscosity is not None else "1.8e-5"
    cp["dragModel"] = a.drag_model
    dem = {"box": {"width": f"{W!r}", "height": f"{H!r}", "thickness": f"{Z!r}"}}
    if a.restart and "positions" not in p:
        report = os.path.join(os.path.dirname(os.path.abspath(a.restart)), "packedBed.json")
        if os.path.exists(report):
            with open(report) as f:
                dem["particleCount"] = str(json.load(f)["particles"])
    for k, v in p.get("dem", {}).items():
        dem[k] = repr(float(v))
    for item in a.dem:  # the case's own values (its case file, via ligfoam run) win
        key, sep, value = item.partition("=")
        try:
            float(value)
        except ValueError:
            sep = ""
        if not sep or not key or key == "box":
            sys.exit(f"make_case.py: --dem {item!r}: expected KEY=NUMBER")
        dem[key] = repr(float(value))
    if a.contact_model != "hooke/stiffness":
        dem["contactModel"] = a.contact_model
    cp["dem"] = dem
    foam_file(f"{out}/constant/couplingProperties", pr, "dictionary", "couplingProperties",
              "\n// Every key: foam-side/solvers/ligfoamCoupledFoam/couplingPropertiesReader.H\n" + dict_text(cp))
    print(f"wrote {out} ({pr}: {nx} x {ny} x {nz} cells over {W} x {H} x {Z} m)")


if __name__ == "__main__":
    main()
