"""The coupled CFD-DEM case writer (ligfoamCoupledFoam): the bed of case 1 or a validation case
from a preset, with a CoupledCase's values written into the files the solver reads.

The launcher writes its runs' cases from the loaded case file (coupled.py);
cases/coupled/make_case.py is this writer's command line, for the validation cases, tests and
benchmarks. The presets are PRESET_SUMMARY's (the same files, different parameters;
cases/coupled/README.md). The output folder must not exist (runs never overwrite anything).
"""
import json
import os
from dataclasses import dataclass, field
from typing import Optional

from . import coupled_files
from .foam_dict import CaseWriteError
from .grid import counts

PRESET_SUMMARY = """\
Presets:
  bed          case 1: 0.15 x 0.2 x 0.01 m, 45 x 60 x 3 cells of 3.333 mm, inlet superficial
               1.24 m/s = 2 U_mf, fixed pressure on top, gas no-slip on the walls, packed bed
               from the restart.
  fixedBed     a frozen packed bed in a 1-cell-wide column (slip walls): pressure drop against
               Beetstra for the measured packing (1D: the layer solids fractions are exact).
  budget       the fixedBed column, particles free (fluidizing at the velocity): momentum budget.
  settling     one glass sphere falling from rest in still gas (column 0.02 x 0.2 x 0.02 m,
               1 x 10 x 1 cells, closed bottom).
  terminal     one glass sphere at rest in the same column with the gas rising at the velocity
               (the Beetstra terminal velocity: the sphere should stay where it is).
  hydrostatic  one neutrally buoyant sphere (rho_s = rho_g) at rest in the same column.
  sweep        a packed bed with a stepped inlet velocity table (sweep velocities, hold time).
"""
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
BED_PRESETS = ("bed", "sweep")   # cubic cells of a size; the others have their own grid
SWEEP_RAMP = 0.01   # s: the ramps between a sweep's plateaus


@dataclass
class CoupledCase:
    """One coupled case: a preset and what overrides it (SI units)."""
    preset: str
    restart: Optional[str] = None           # packed-bed restart (ligfoam-pack-bed's packedBed.restart)
    velocity: Optional[float] = None        # m/s, inlet superficial
    end_time: Optional[float] = None
    delta_t: Optional[float] = None
    width: Optional[float] = None           # m (and with the bed presets, cells = box / cell_size)
    height: Optional[float] = None
    thickness: Optional[float] = None
    cell_size: Optional[float] = None       # m, the bed presets' cube (default 3.333 mm)
    gas_density: Optional[float] = None     # kg/m^3 (default 1.2)
    gas_viscosity: Optional[float] = None   # Pa s (default 1.8e-5)
    contact_model: str = "hooke/stiffness"
    drag_model: str = "Beetstra"           # the solver's reader refuses an unknown law with the list
    sweep: Optional[tuple] = None           # the sweep preset's superficial velocities [m/s]
    hold: float = 0.25                      # s per sweep velocity
    snapshot_rate: Optional[float] = None   # Hz
    write_interval: Optional[float] = None  # s
    checkpoint_interval: Optional[float] = None   # s, at field writes (0: every write)
    dem: dict = field(default_factory=dict)   # DEM key -> number; the case's values win over the preset's
    frozen: bool = False                    # particles held fixed (no DEM advance)
    np: int = 1                             # ranks: system/decomposeParDict (simple)
    decompose: str = "x"                    # the split's axis: x along LIGGGHTS', y across (tests)
    particle_forces: Optional[str] = None   # diagnostic per-particle drag file
    binary: bool = False
    pressure_tolerance: Optional[float] = None   # every p_rgh solve to it, relTol 0
    relative_restart: bool = False          # the restart path relative to the case


def problems(case):
    """Every problem of `case` that stops it being written."""
    out = []
    if case.preset not in PRESETS:
        return [f"preset {case.preset!r}: no such preset (known: {', '.join(sorted(PRESETS))})"]
    p = PRESETS[case.preset]
    if case.np < 1:
        out.append(f"--np {case.np}: must be at least 1")
    if case.decompose not in ("x", "y"):
        out.append(f"--decompose {case.decompose!r}: must be x or y")
    if case.cell_size is not None and case.preset not in BED_PRESETS:
        out.append(f"--cell-size is for the bed presets ({', '.join(BED_PRESETS)}), not {case.preset}")
    if "positions" not in p and not case.restart:
        out.append(f"preset {case.preset} needs --restart (a packed bed)")
    if case.preset == "sweep" and not case.sweep:
        out.append("the sweep preset needs --sweep U1,U2,...")
    for key, value in case.dem.items():
        if not key or key == "box" or isinstance(value, bool) or not isinstance(value, (int, float)):
            out.append(f"--dem {key}={value!r}: expected KEY=NUMBER (a DEM key other than box)")
    return out


def grid(case):
    """The box (W, H, Z) [m] and its cells (nx, ny, nz): the preset's, or with the bed presets
    the box in cubes of cell_size (3.333 mm by default)."""
    p = PRESETS[case.preset]
    W, H, Z = p["size"]
    cells = p["cells"]
    cell = H / cells[1]   # the bed presets' cubes
    W, H, Z = case.width or W, case.height or H, case.thickness or Z
    if case.preset in BED_PRESETS:
        try:
            cells = counts((W, H, Z), case.cell_size if case.cell_size is not None else cell)
        except ValueError as e:
            raise CaseWriteError(f"{W:g} x {H:g} x {Z:g} m: {e}") from None
    return (W, H, Z), cells


def inlet_table(speeds, hold):
    """The sweep's inlet velocity table (each plateau `hold` long, ramps of SWEEP_RAMP between)
    and its end time."""
    rows, t = [], 0.0
    for i, u in enumerate(speeds):
        rows.append(f"({t + (SWEEP_RAMP if i else 0):.6g} (0 {u:.6g} 0))")
        t += hold
        rows.append(f"({t:.6g} (0 {u:.6g} 0))")
    return f"uniformValue table ( {' '.join(rows)} );", t


def write(case, out):
    """Write `case` to the new folder `out`; CaseWriteError says what stops it."""
    found = problems(case)
    if found:
        raise CaseWriteError("; ".join(found))
    if os.path.exists(out):
        raise CaseWriteError(f"{out} exists; choose a new directory")
    p = dict(PRESETS[case.preset])
    for key, value in (("velocity", case.velocity), ("endTime", case.end_time), ("deltaT", case.delta_t),
                       ("snapshotRate", case.snapshot_rate), ("writeInterval", case.write_interval),
                       ("checkpointInterval", case.checkpoint_interval)):
        if value is not None:
            p[key] = value
    p["frozen"] = p["frozen"] or case.frozen
    box, cells = grid(case)
    if case.preset == "sweep":
        inlet, p["endTime"] = inlet_table(case.sweep, case.hold)
    else:
        inlet = f"uniformValue constant (0 {p['velocity']!r} 0);"
    files = coupled_files.CaseFiles(out, case.preset)
    files.mesh(box, cells)
    files.control(p["endTime"], p["deltaT"], p["writeInterval"], case.binary)
    if case.np > 1:
        files.decomposition(case.np, case.decompose)
    files.schemes()
    files.solution(case.np, case.pressure_tolerance)
    files.fields("type noSlip;" if p["walls"] == "noSlip" else "type slip;", inlet)
    files.coupling(coupling_properties(case, p, box, out))
    return box, cells


def coupling_properties(case, p, box, out):
    """constant/couplingProperties' entries: the particles' source, the run's controls, the gas,
    the drag law and the DEM's parameters."""
    W, H, Z = box
    cp = {}
    if "positions" in p:
        cp["particleSource"] = "list"
        cp["particlePositions"] = "( " + " ".join(f"({x:.9g} {y:.9g} {z:.9g})" for x, y, z in p["positions"]) + " )"
    else:
        cp["particleSource"] = "restart"
        restart = os.path.abspath(case.restart)
        if case.relative_restart:
            restart = os.path.relpath(restart, os.path.abspath(out))
        cp["restartFile"] = f'"{restart}"'
    cp["frozenParticles"] = "true" if p["frozen"] else "false"
    cp["snapshotRate"] = f"{p['snapshotRate']:.9g}"
    if "checkpointInterval" in p:
        cp["checkpointInterval"] = f"{p['checkpointInterval']:.9g}"
    if case.particle_forces:
        cp["particleForcesFile"] = f'"{case.particle_forces}"'
    cp["gasDensity"] = repr(case.gas_density) if case.gas_density is not None else "1.2"
    cp["gasDynamicViscosity"] = repr(case.gas_viscosity) if case.gas_viscosity is not None else "1.8e-5"
    cp["dragModel"] = case.drag_model
    dem = {"box": {"width": f"{W!r}", "height": f"{H!r}", "thickness": f"{Z!r}"}}
    if case.restart and "positions" not in p:
        report = os.path.join(os.path.dirname(os.path.abspath(case.restart)), "packedBed.json")
        if os.path.exists(report):
            with open(report) as f:
                dem["particleCount"] = str(json.load(f)["particles"])
    for key, value in (*p.get("dem", {}).items(), *case.dem.items()):   # the case's own values win
        dem[key] = repr(float(value))
    if case.contact_model != "hooke/stiffness":
        dem["contactModel"] = case.contact_model
    cp["dem"] = dem
    return cp
