"""The TFM rerun's case writer: cases/tfm/template with one wall variant's front and rear walls
(cases/tfm/variants), and a TfmCase's values written into the files twoPhaseEulerFoam reads.

A variant is a folder of cases/tfm/variants: the front and rear walls' {U,Theta}.particles, and
variant.json, which says which of a TfmCase's values fill which of their entries ("settings"),
which files go to constant/ ("files", e.g. the new BC's wallCalibration) and which libraries the
case loads. The variants differ only in those walls; everything else is the template. A value
left None keeps the template's (the paper's bed, case 1). The tracked files are never edited.

The launcher writes its reruns' cases from the loaded case file (tfm.py); cases/tfm/make_case.py
is this writer's command line, for cases by hand and the experiments.
"""
import json
import os
import re
import shutil
from dataclasses import dataclass, fields
from typing import Optional

from .casefile_keys import KEYS, holds, interval, words
from .foam_dict import (CaseWriteError, has_entry, read, replace_once, run, set_braced, set_entry, set_keyword,
                        write_text)
from .paths import ROOT

TEMPLATE = os.path.join(ROOT, "cases", "tfm", "template")
VARIANTS = os.path.join(ROOT, "cases", "tfm", "variants")
TEMPLATE_WIDTH, TEMPLATE_HEIGHT = 0.15, 0.2      # m: the template's box (system/blockMeshDict)
TEMPLATE_BED_HEIGHT, TEMPLATE_SOLIDS_FRACTION = 0.06, 0.6   # its initial bed (system/setFieldsDict)
DRAG_LAWS = ("Beetstra", "Gidaspow")   # ligfoam's Beetstra (the template's), OpenFOAM's GidaspowErgunWenYu
BASE_LIBRARIES = ("libligfoamTfmWallSlip.so", "libligfoamTfmBeetstraDrag.so", "libligfoamTfmJohnsonJackson.so")


def variants():
    """The wall variants: name -> variant.json's entry, in its "order"."""
    found = {}
    for name in os.listdir(VARIANTS):
        path = os.path.join(VARIANTS, name, "variant.json")
        if os.path.isfile(path):
            with open(path) as f:
                found[name] = json.load(f)
    return dict(sorted(found.items(), key=lambda item: item[1]["order"]))


@dataclass
class TfmCase:
    """One TFM case: its wall variant, grid, bed, closures and run controls (SI units)."""
    variant: str
    calibration: Optional[str] = None       # wallCalibration (A, B, Z) for a calibrated variant
    cells: Optional[tuple] = None           # (nx, ny, nz); default W / 3.333 mm x 60 x 3
    width: Optional[float] = None           # m, the box
    height: Optional[float] = None
    thickness: Optional[float] = None
    diameter: Optional[float] = None        # m
    particle_density: Optional[float] = None   # kg/m^3
    gas_density: Optional[float] = None     # kg/m^3 (constant)
    gas_viscosity: Optional[float] = None   # Pa s
    bed_height: Optional[float] = None      # m, the initial bed
    initial_solids_fraction: Optional[float] = None
    velocity: Optional[float] = None        # m/s, superficial at the inlet
    restitution: Optional[float] = None     # the kinetic theory's e
    wall_restitution: Optional[float] = None   # the walls' e (default: restitution)
    friction_angle: Optional[float] = None  # deg, JohnsonJackson frictional stress
    specularity: Optional[float] = None     # Johnson & Jackson's, side walls (and the variants that take it)
    wall_friction: Optional[float] = None   # particle-wall friction coefficient (the variants that take it)
    alpha_max: Optional[float] = None
    alpha_min_friction: Optional[float] = None
    drag: Optional[str] = None              # DRAG_LAWS
    theta_slip_production: str = "on"      # v1912's J2; "off" takes it out (ligfoam's fvOption)
    lib_dir: Optional[str] = None           # libligfoamTfm*.so (absolute paths in libs)
    np: int = 1
    end_time: Optional[float] = None        # s
    delta_t: Optional[float] = None
    fixed_step: bool = False
    write_interval: Optional[float] = None
    purge_write: Optional[int] = None       # keep the N newest time directories (0: all)
    start_from_latest: bool = False          # running the solver again continues from the newest write
    prepare: bool = False                    # blockMesh, 0.orig to 0, setFields (decomposePar with np > 1)

    def __post_init__(self):
        # a whole number given for a float value is written as that float (20 s as 20.0)
        for f in fields(self):
            value = getattr(self, f.name)
            if f.type == Optional[float] and isinstance(value, int) and not isinstance(value, bool):
                setattr(self, f.name, float(value))


# The case-file key that gives each value its range (casefile_keys.KEYS, the one table). The bed
# height and the wall friction coefficient are derived (from the count and from an angle); their
# ranges follow from the keys they come from and are checked in problems().
RANGE_KEYS = {
    "width": ("bed", "width"), "height": ("bed", "height"), "thickness": ("bed", "thickness"),
    "diameter": ("particles", "diameter"), "particle_density": ("particles", "density"),
    "gas_density": ("gas", "density"), "gas_viscosity": ("gas", "viscosity"),
    "initial_solids_fraction": ("tfm", "initial_solids_fraction"),
    "velocity": ("fluidization", "superficial_velocity"), "restitution": ("tfm", "restitution"),
    "wall_restitution": ("contact", "wall_restitution"), "friction_angle": ("contact", "friction_angle"),
    "specularity": ("tfm", "specularity"), "alpha_max": ("tfm", "alpha_max"),
    "alpha_min_friction": ("tfm", "alpha_min_friction"),
}


def option(name):
    """A TfmCase value's make_case.py flag (the name the messages give it)."""
    return "--" + name.replace("_", "-")


def problems(case):
    """Every problem of `case`, one message each (empty: it can be written)."""
    walls, out = variants(), []
    if case.variant not in walls:
        return [f"--variant {case.variant!r}: no such wall variant (known: {', '.join(walls)})"]
    wall = walls[case.variant]
    for name, (table, key) in RANGE_KEYS.items():
        value, k = getattr(case, name), KEYS[(table, key)]
        if value is not None and not holds(k, value):
            out.append(f"{option(name)} {value}: must be in {interval(k)} ({k.unit}; [{table}] {key})")
    if case.bed_height is not None and not 0 < case.bed_height < (case.height or TEMPLATE_HEIGHT):
        out.append(f"--bed-height {case.bed_height}: must be above 0 and below the box height "
                   f"{case.height or TEMPLATE_HEIGHT} m")
    if case.wall_friction is not None and not 0 <= case.wall_friction < float("inf"):
        out.append(f"--wall-friction {case.wall_friction}: must be a finite coefficient >= 0 (the tangent of "
                   "[contact] wall_friction_angle)")
    if case.cells is not None and (len(case.cells) != 3 or any(not isinstance(n, int) or n < 1 for n in case.cells)):
        out.append(f"--cells {case.cells}: must be three whole counts of at least 1, NXxNYxNZ (e.g. 45x60x3)")
    if case.calibration and "calibration" not in wall["files"].values():
        takers = [n for n, w in walls.items() if "calibration" in w["files"].values()]
        out.append(f"--calibration is for --variant {' or '.join(takers)} only")
    if case.drag is not None and case.drag not in DRAG_LAWS:
        out.append(f"--drag {case.drag!r}: must be one of {', '.join(DRAG_LAWS)}")
    if case.theta_slip_production not in words("tfm", "theta_slip_production"):
        out.append(f"--theta-slip-production {case.theta_slip_production!r}: must be one of "
                   f"{', '.join(words('tfm', 'theta_slip_production'))} ([tfm] theta_slip_production)")
    if case.purge_write is not None and case.purge_write < 0:
        out.append(f"--purge-write {case.purge_write}: must be >= 0 (0 keeps every write)")
    if case.np < 1:
        out.append(f"--np {case.np}: must be at least 1")
    if wall["libraries"] and not case.lib_dir:
        out.append(f"--variant {case.variant} needs --lib-dir (its wall patches are ligfoam's: "
                   f"{', '.join(wall['libraries'])})")
    if case.theta_slip_production == "off" and not case.lib_dir:
        out.append("--theta-slip-production off needs --lib-dir (its fvOption is ligfoam's)")
    return out


def default_cells(width):
    """The template's grid for a box `width` wide: 3.333 mm cells, 60 high, 3 across."""
    return (round((width or TEMPLATE_WIDTH) / (TEMPLATE_HEIGHT / 60)), 60, 3)


def write(case, out):
    """Write `case` to the new folder `out` (a folder there is replaced), meshed and initialised
    with case.prepare. CaseWriteError says what stops it."""
    found = problems(case)
    if found:
        raise CaseWriteError("; ".join(found))
    a, wall = case, variants()[case.variant]
    cells = a.cells or default_cells(a.width)
    out = os.path.abspath(out)
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(TEMPLATE, out)
    constant, system, orig = (os.path.join(out, d) for d in ("constant", "system", "0.orig"))
    wall_dir = os.path.join(constant, "frontRearWalls")
    os.makedirs(wall_dir)
    variant = os.path.join(VARIANTS, a.variant)
    wall_files = [os.path.join(wall_dir, n) for n in ("U.particles", "Theta.particles")]
    for path in wall_files:
        shutil.copy(os.path.join(variant, os.path.basename(path)), wall_dir)
    for name, value in wall["files"].items():
        shutil.copy(getattr(a, value) or os.path.join(variant, name), os.path.join(constant, name))

    if a.width is not None or a.height is not None or a.thickness is not None:
        box(os.path.join(system, "blockMeshDict"), a.width or TEMPLATE_WIDTH, a.height or TEMPLATE_HEIGHT,
            a.thickness or 0.01)
    if a.velocity is not None:
        u_air, vector = os.path.join(orig, "U.air"), r"uniform \([^)]*\)"
        set_keyword(u_air, "inletVelocity", f"uniform (0 {a.velocity!r} 0)", 1, vector)
        # the first guess of the patch value: interstitial under the initial alpha_s
        interstitial = a.velocity / (1 - (a.initial_solids_fraction or TEMPLATE_SOLIDS_FRACTION))
        set_keyword(u_air, "value", f"uniform (0 {interstitial!r} 0)", 1, vector)
    kinetic = os.path.join(constant, "turbulenceProperties.particles")
    if a.restitution is not None:
        set_keyword(kinetic, "e", repr(a.restitution), 1)
    wall_e = a.wall_restitution if a.wall_restitution is not None else a.restitution
    if wall_e is not None:   # the side walls' granular temperature
        set_keyword(os.path.join(orig, "Theta.particles"), "restitutionCoefficient", repr(wall_e), 1)
    if a.friction_angle is not None:
        set_keyword(kinetic, "phi", repr(a.friction_angle), 1)
    if a.specularity is not None:   # the side walls
        for n in ("U.particles", "Theta.particles"):
            set_keyword(os.path.join(orig, n), "specularityCoefficient", repr(a.specularity), 1)
    # the front and rear walls: each entry the variant takes, in whichever of its files has it
    values = {"specularity": a.specularity, "wall_restitution": wall_e, "wall_friction": a.wall_friction}
    for key, name in wall["settings"].items():
        if values[name] is None:
            continue
        holders = [p for p in wall_files if has_entry(p, key)]
        if not holders:
            raise CaseWriteError(f"variants/{a.variant}/variant.json sets '{key}', which neither wall file has")
        for path in holders:
            set_keyword(path, key, repr(values[name]), 1)
    phases = os.path.join(constant, "phaseProperties")
    if a.alpha_max is not None:
        set_keyword(phases, "alphaMax", repr(a.alpha_max), 1)
        set_keyword(kinetic, "alphaMax", repr(a.alpha_max), 1)
    if a.alpha_min_friction is not None:
        set_keyword(kinetic, "alphaMinFriction", repr(a.alpha_min_friction), 1)
    if a.diameter is not None:   # the particles' d comes first
        replace_once(phases, "constantCoeffs  { d 1.14e-3; }", f"constantCoeffs  {{ d {a.diameter!r}; }}")
    if a.particle_density is not None:
        set_braced(os.path.join(constant, "thermophysicalProperties.particles"), "equationOfState", "rho",
                   repr(a.particle_density))
    if a.drag == "Gidaspow":
        replace_once(phases, "        type            Beetstra;   // foam-side/tfm: Beetstra, van der Hoef & Kuipers (2007)\n",
                     "        type            GidaspowErgunWenYu;   // OpenFOAM's: Ergun / Wen & Yu\n")
    air = os.path.join(constant, "thermophysicalProperties.air")
    if a.gas_density is not None:
        set_braced(air, "equationOfState", "rho", repr(a.gas_density))
    if a.gas_viscosity is not None:
        set_braced(air, "transport", "mu", repr(a.gas_viscosity))
    if a.bed_height is not None or a.initial_solids_fraction is not None:
        initial_bed(os.path.join(system, "setFieldsDict"), a.bed_height or TEMPLATE_BED_HEIGHT,
                    a.initial_solids_fraction or TEMPLATE_SOLIDS_FRACTION)
    for key, n in zip(("nx", "ny", "nz"), cells):
        set_entry(os.path.join(system, "meshDensity"), key, str(n))
    control = os.path.join(system, "controlDict")
    for key, value in (("endTime", a.end_time), ("deltaT", a.delta_t), ("writeInterval", a.write_interval)):
        if value is not None:
            set_entry(control, key, repr(value))
    if a.fixed_step:
        set_entry(control, "adjustTimeStep", "no")
    if a.start_from_latest:
        set_entry(control, "startFrom", "latestTime")
    if a.purge_write is not None:
        set_entry(control, "purgeWrite", str(a.purge_write))
    if a.lib_dir:
        names = [*BASE_LIBRARIES, *wall["libraries"]]
        if a.theta_slip_production == "off":
            names.append("libligfoamTfmThetaSources.so")
        libs = " ".join(f'"{os.path.join(os.path.abspath(a.lib_dir), n)}"' for n in names)
        set_entry(control, "libs", f"({libs})")
    if a.theta_slip_production == "off":
        no_slip_production(kinetic, os.path.join(system, "fvOptions"))
    if a.np > 1:
        decompose = os.path.join(system, "decomposeParDict")
        set_entry(decompose, "numberOfSubdomains", str(a.np))
        with open(decompose) as f:
            text = f.read()
        with open(decompose, "w") as f:
            f.write(re.sub(r"n \(\d+ 1 1\)", f"n ({a.np} 1 1)", text))
    if a.prepare:
        prepare(out, control, a.np)
    return out


def box(mesh, W, H, Z):
    """blockMeshDict's vertices for a W x H x Z box."""
    vertices = (f"vertices\n(\n    (0 0 0) ({W!r} 0 0) ({W!r} {H!r} 0) (0 {H!r} 0)\n"
                f"    (0 0 {Z!r}) ({W!r} 0 {Z!r}) ({W!r} {H!r} {Z!r}) (0 {H!r} {Z!r})\n);")
    text, n = re.subn(r"^vertices\s*\(.*?^\);", lambda _: vertices, read(mesh), flags=re.M | re.S)
    if n != 1:
        raise CaseWriteError(f"expected one vertices list in {mesh}, found {n}")
    write_text(mesh, text)


def initial_bed(fields_dict, bed_height, solids_fraction):
    """setFieldsDict's initial bed: alpha_s `solids_fraction` up to `bed_height`."""
    set_keyword(fields_dict, "box", f"(-1 -1 -1) (1 {bed_height!r} 1)", 1, r"\([^)]*\)\s*\([^)]*\)")
    for phase, template, value in (("air", "0.4", 1 - solids_fraction), ("particles", "0.6", solids_fraction)):
        replace_once(fields_dict, f"volScalarFieldValue alpha.{phase} {template}\n",
                     f"volScalarFieldValue alpha.{phase} {value!r}\n")


def no_slip_production(kinetic, options):
    """system/fvOptions with ligfoam's fvOption taking v1912's J2 out, at the kinetic theory's residualAlpha."""
    residual = re.search(r"^\s*residualAlpha\s+([^;\s]+);", read(kinetic), re.M).group(1)
    write_text(options, f"""FoamFile {{ version 2.0; format ascii; class dictionary; object fvOptions; }}

// v1912's mean-slip production of Theta (Koch's J2) taken out of the kinetic theory's Theta
// equation: MFIX's Syamlal-O'Brien model, the paper's TFM, has none (docs/tfm.md)
noThetaSlipProduction
{{
    type            ligfoamNoThetaSlipProduction;
    phase           particles;
    residualAlpha   {residual};     // the kinetic theory's (turbulenceProperties.particles)
}}
""")


def prepare(out, control, np_):
    """blockMesh, 0.orig copied to 0, setFields, and decomposePar for np_ > 1."""
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    run(["blockMesh"], out)
    shutil.copytree(os.path.join(out, "0.orig"), os.path.join(out, "0"))
    run(["setFields"], out)
    if np_ > 1:
        # decomposePar with our libraries loaded crashes when its processor Time objects unload
        # them; without them it copies our patch entries verbatim (generic patch fields), which
        # is all it needs to do.
        kept = read(control)
        set_entry(control, "libs", "()")
        try:
            run(["decomposePar", "-force"], out)
        finally:
            write_text(control, kept)


def add_field_snapshots(case_dir, lib_dir, interval, cells=None, variant=None, file="fieldSnapshots.h5",
                        overwrite=False, resume=False):
    """The ligfoamFieldSnapshots function object (foam-side/tfm-sampling) in a written case:
    alpha_s and the solids velocity (and Theta under the kinetic theory) every `interval` s into
    HDF5, as system/fieldSnapshots included from its controlDict."""
    case_dir = os.path.abspath(case_dir)
    control = os.path.join(case_dir, "system", "controlDict")
    if not os.path.isfile(control):
        raise CaseWriteError(f"no {control} (write the case first)")
    lib = os.path.join(os.path.abspath(lib_dir), "libligfoamTfmSampling.so")
    if not os.path.isfile(lib):
        raise CaseWriteError(f"{lib} not found (build the target ligfoamTfmSampling)")
    if re.search(r"^functions\b", read(control), re.M):
        raise CaseWriteError(f"{control} already has a 'functions' entry")
    if overwrite and resume:
        raise CaseWriteError("a snapshot file is either overwritten or resumed, not both")
    variant = variant or case_variant(case_dir)
    kinetic = re.search(r"^\s*RASModel\s+kineticTheory;",
                        read(os.path.join(case_dir, "constant", "turbulenceProperties.particles")), re.M)
    theta = "    granularTemperature Theta.particles;\n" if kinetic else ""
    grid = f"    cells           ({' '.join(str(n) for n in cells)});\n" if cells else ""
    write_text(os.path.join(case_dir, "system", "fieldSnapshots"), (
        "// ligfoam: alpha.particles, U.particles (and Theta) on the bed grid into HDF5 (add_field_snapshots.py)\n"
        "fieldSnapshots\n{\n"
        "    type            ligfoamFieldSnapshots;\n"
        f'    libs            ("{lib}");\n'
        "    writeControl    adjustableRunTime;\n"
        f"    writeInterval   {interval!r};\n"
        f'    file            "{file}";\n'
        f"{grid}"
        f"{theta}"
        f"    overwrite       {'true' if overwrite else 'false'};\n"
        f"    resume          {'true' if resume else 'false'};\n"
        f"    caseInfo        {{ variant {variant}; }}\n"
        "}\n"))
    with open(control, "a") as f:
        f.write('\nfunctions\n{\n    #include "fieldSnapshots"\n}\n')
    return os.path.join(case_dir, file)


def case_variant(case_dir):
    """The variant whose front and rear walls' solids condition a written case has."""
    mine = patch_type(os.path.join(case_dir, "constant", "frontRearWalls", "U.particles"))
    found = [v for v in sorted(variants()) if patch_type(os.path.join(VARIANTS, v, "U.particles")) == mine]
    if len(found) != 1:
        raise CaseWriteError(f"{case_dir}: its front and rear walls ({mine}) are not one variant's; give the variant")
    return found[0]


def patch_type(path):
    m = re.search(r"^\s*type\s+(\w+)\s*;", read(path), re.M)
    return m.group(1) if m else None


def cells_of(text):
    """'45x60x3' as (45, 60, 3); CaseWriteError for anything else."""
    m = re.fullmatch(r"(\d+)x(\d+)x(\d+)", text)
    if not m:
        raise CaseWriteError(f"--cells '{text}' is not NXxNYxNZ, e.g. 45x60x3")
    return tuple(int(n) for n in m.groups())
