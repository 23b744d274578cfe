"""The files of a coupled case (ligfoamCoupledFoam), one method each: what coupled_writer.py
writes, apart from its presets and choices."""
import os

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  ligfoam coupled CFD-DEM case, preset {preset} (written by launcher/ligfoam/coupled_writer.py)
\\*---------------------------------------------------------------------------*/
FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}
"""


def dict_text(d, indent=0):
    """An OpenFOAM dictionary's text, nested dicts as sub-dictionaries."""
    pad = "    " * indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append(f"{pad}{k}\n{pad}{{\n{dict_text(v, indent + 1)}{pad}}}\n")
        else:
            out.append(f"{pad}{k:<20} {v};\n")
    return "".join(out)


class CaseFiles:
    """The files of the case in `out` of `preset` (named in each file's header)."""

    def __init__(self, out, preset):
        self.out, self.preset = out, preset

    def write(self, name, cls, obj, body):
        path = os.path.join(self.out, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(HEADER.format(preset=self.preset, cls=cls, obj=obj) + body)

    def mesh(self, box, cells):
        """system/blockMeshDict: the box in cells, its inlet, outlet and walls."""
        (W, H, Z), (nx, ny, nz) = box, cells
        self.write("system/blockMeshDict", "dictionary", "blockMeshDict", f"""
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

    def control(self, end_time, delta_t, write_interval, binary):
        """system/controlDict: a fixed step, field writes every write_interval."""
        self.write("system/controlDict", "dictionary", "controlDict", f"""
application     ligfoamCoupledFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end_time:.9g};
deltaT          {delta_t:.9g};
writeControl    runTime;
writeInterval   {write_interval:.9g};
purgeWrite      0;
writeFormat     {'binary' if binary else 'ascii'};
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
adjustTimeStep  no;
""")

    def decomposition(self, np_, axis):
        """system/decomposeParDict: np_ ranks split along `axis` (x or y)."""
        # LIGGGHTS splits the box along x into equal slabs (BedScript: processors * 1 1); the same
        # split of the mesh keeps most particles' cells on their own rank
        # (docs/parallel-exchange.md). Any split is correct, only slower.
        n = f"({np_} 1 1)" if axis == "x" else f"(1 {np_} 1)"
        self.write("system/decomposeParDict", "dictionary", "decomposeParDict", f"""
numberOfSubdomains {np_};
method          simple;
coeffs
{{
    n           {n};
    delta       0.001;
}}
""")

    def schemes(self):
        """system/fvSchemes."""
        self.write("system/fvSchemes", "dictionary", "fvSchemes", """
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

    def solution(self, np_, pressure_tolerance):
        """system/fvSolution: PISO, the p_rgh solver of the rank count."""
        # The pressure solver: in a serial run PCG with one structured multigrid V-cycle per
        # iteration (cartesianMG, foam-side cartesianMGPreconditioner.H), which works on the grid's
        # arrays; decomposed, GAMG (cartesianMG needs one uncoupled block).
        # --pressure-tolerance: every solve to that tolerance, the final one included
        first = (f"tolerance {pressure_tolerance:g}; relTol 0;" if pressure_tolerance is not None
                 else "tolerance 1e-10; relTol 0.001;")
        final = ("p_rghFinal { $p_rgh; tolerance 1e-8; relTol 0; }" if pressure_tolerance is None
                 else f"p_rghFinal {{ $p_rgh; }}   // --pressure-tolerance {pressure_tolerance:g}")
        if np_ > 1:
            pressureSolver = """// GAMG: on a decomposed mesh far fewer cycles than DIC-PCG's iterations to the same
    // tolerance (docs/coupled-solver.md, Cost).
    p_rgh      { solver GAMG; smoother GaussSeidel; nPreSweeps 0; nPostSweeps 1; nFinestSweeps 1;
                 """ + first + """ }"""
        else:
            pressureSolver = """// PCG preconditioned by a multigrid V-cycle on the structured grid (cartesianMG: serial runs;
    // make_case.py --np N > 1 writes GAMG): cheaper per cycle than GAMG's general face addressing
    // (docs/coupled-solver.md, Cost).
    p_rgh      { solver PCG; preconditioner cartesianMG; """ + first + """ }"""
        self.write("system/fvSolution", "dictionary", "fvSolution", """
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

    def fields(self, wall_u, inlet_u):
        """0/U, 0/p_rgh, 0/voidfraction; `inlet_u` the inlet's uniformFixedValue entry."""
        inlet = "uniformFixedValue"
        self.write("0/U", "volVectorField", "U", f"""
// interstitial gas velocity; at the inlet voidfraction = 1, so this is the superficial velocity
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{{
    inlet     {{ type {inlet}; {inlet_u} }}
    outlet    {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
    sideWalls {{ {wall_u} }}
    frontWall {{ {wall_u} }}
    rearWall  {{ {wall_u} }}
}}
""")
        self.write("0/p_rgh", "volScalarField", "p_rgh", """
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
        self.write("0/voidfraction", "volScalarField", "voidfraction", """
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

    def coupling(self, entries):
        """constant/couplingProperties: `entries` as a dictionary."""
        self.write("constant/couplingProperties", "dictionary", "couplingProperties",
                   "\n// Every key: foam-side/solvers/ligfoamCoupledFoam/couplingPropertiesReader.H\n" + dict_text(entries))
