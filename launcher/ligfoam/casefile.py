"""Case files: one TOML file per bed case (cases/<name>.toml, or a user's file anywhere).

A case may start from another (`base = "case1"`: a shipped name, or a path relative to the file)
and override its keys. Every problem of a file is reported at once, each with the file, the key,
the value given and what is allowed, and a "did you mean" for unknown keys; a bad case file never
ends in a traceback. The keys and their units are in docs/case-files.md.
"""
import difflib
import math
import os
import re
import tomllib

from . import grid, minimum_fluidization
# the key tables (read here and by the launcher's commands as casefile.KEYS, ...)
from .casefile_keys import (EITHER, HERTZ_KEYS, INTEGER, KEYS, LINEAR_KEYS, LISTS, OPTIONAL, TABLES,  # noqa: F401
                            TOOL_KEYS, holds, interval, words)

SHIPPED = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "cases")
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")

class CaseError(Exception):
    """Every problem of a case file, one per line."""


def shipped_names():
    return sorted(f[:-5] for f in os.listdir(SHIPPED) if f.endswith(".toml"))


def resolve(arg, relative_to=None):
    """A shipped case name, or a path to a .toml file (relative to `relative_to` if given)."""
    if arg.endswith(".toml") or os.sep in arg:
        path = arg if os.path.isabs(arg) or relative_to is None else os.path.join(relative_to, arg)
        if not os.path.isfile(path):
            raise CaseError(f"case file {path!r} does not exist")
        return os.path.abspath(path)
    if not NAME.match(arg):
        raise CaseError(f"case name {arg!r}: use letters, digits, '_', '.', '-' only (no spaces or quotes), "
                        "or give the path of a .toml case file")
    path = os.path.join(SHIPPED, arg + ".toml")
    if not os.path.isfile(path):
        hint = difflib.get_close_matches(arg, shipped_names(), 1)
        raise CaseError(f"unknown case {arg!r}; the shipped cases are {', '.join(shipped_names())}"
                        + (f" (did you mean {hint[0]!r}?)" if hint else "") + ", or give the path of a .toml file")
    return path


def label(arg):
    """The name a case's runs are filed under: the file name without .toml."""
    return os.path.basename(resolve(arg))[:-5]


def _read(path, chain):
    if path in chain:
        raise CaseError(f"{path}: base cases form a cycle: {' -> '.join(chain + [path])}")
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise CaseError(f"{path}: not valid TOML: {e}") from None
    values, problems = {}, []
    base = data.pop("base", None)
    if base is not None:
        if not isinstance(base, str):
            problems.append(f"{path}: base = {base!r}: must be a case name or a path (a string)")
        else:
            try:
                values = _read(resolve(base, os.path.dirname(path)), chain + [path])
            except CaseError as e:
                problems.append(f"{path}: base = {base!r}: {e}")
    known_keys = [k for _, k in KEYS]
    for table, entries in data.items():
        if not isinstance(entries, dict):
            hint = difflib.get_close_matches(table, known_keys, 1)
            where = f"; {hint[0]!r} belongs in [{next(t for t, k in KEYS if k == hint[0])}]" if hint else ""
            problems.append(f"{path}: {table} = {entries!r} outside a table (allowed tables: "
                            f"{', '.join('[' + t + ']' for t in TABLES)}, and base){where}")
            continue
        if table not in TABLES:
            hint = difflib.get_close_matches(table, TABLES, 1)
            problems.append(f"{path}: unknown table [{table}] (allowed: {', '.join('[' + t + ']' for t in TABLES)})"
                            + (f"; did you mean [{hint[0]}]?" if hint else ""))
            continue
        for key, value in entries.items():
            if (table, key) not in KEYS:
                allowed = [k for t, k in KEYS if t == table]
                hint = difflib.get_close_matches(key, allowed, 1)
                problems.append(f"{path}: [{table}] unknown key {key!r} (allowed: {', '.join(allowed)})"
                                + (f"; did you mean {hint[0]!r}?" if hint else ""))
                continue
            spec = KEYS[(table, key)]
            unit, meaning = spec.unit, spec.meaning
            choices = words(table, key)
            if value in choices:
                values[(table, key)] = (value, path)
                continue
            if unit == "word":
                hint = difflib.get_close_matches(str(value), choices, 1)
                problems.append(f"{path}: [{table}] {key} = {value!r}: must be one of "
                                f"{', '.join(repr(w) for w in choices)} ({meaning})"
                                + (f"; did you mean {hint[0]!r}?" if hint else ""))
                continue
            if (table, key) in LISTS:
                fewest, most = LISTS[(table, key)]
                good = isinstance(value, list) and fewest <= len(value) <= most and all(
                    isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                    and holds(spec, x) for x in value)
                if not good:
                    problems.append(f"{path}: [{table}] {key} = {value!r}: must be a list of {fewest} to {most} "
                                    f"numbers, each in {interval(spec)}"
                                    f"{'' if unit == '-' else ' ' + unit} ({meaning})")
                    continue
                values[(table, key)] = ([float(x) for x in value], path)
                continue
            integer = (table, key) in INTEGER
            number = value if isinstance(value, (int, float)) and not isinstance(value, bool) else None
            if integer and not isinstance(number, int):
                number = None
            if number is None or not math.isfinite(number) or not holds(spec, number):
                alternatives = "".join(f" or {w!r}" for w in choices)
                problems.append(f"{path}: [{table}] {key} = {value!r}: must be {'an integer' if integer else 'a number'} "
                                f"in {interval(spec)}{'' if unit == '-' else ' ' + unit}{alternatives} "
                                f"({meaning})")
                continue
            values[(table, key)] = (number if integer else float(number), path)
    # the two forms of the velocity, and of the particle count: one in a file replaces the other of its base
    for first, second in EITHER:
        mine = [k for k in (first, second) if k[1] in data.get(k[0], {})]
        if len(mine) == 2:
            problems.append(f"{path}: [{first[0]}] gives both {first[1]} and {second[1]}; give one")
        elif mine:
            values.pop(second if mine[0] == first else first, None)
    if problems:
        raise CaseError("\n".join(problems))
    return values


def _given(path):
    """The file's values with its bases', {(table, key): value}."""
    return {k: v for k, (v, _) in _read(path, []).items()}


def load(arg):
    """The case as the stages read it (the keys below, SI units). Raises CaseError with every
    problem. U_mf, when the file says "computed", is None until with_packed_bed() computes it.
    A reproduction stores this dict as its identity (launcher/ligfoam/reproduce.py: migrated_case says
    what a key added since means for the reproductions stored before it)."""
    path = resolve(arg)
    given = _given(path)
    problems = []
    hertz = given.get(("contact", "model")) == "hertz"
    for key in KEYS:
        if hertz and key in LINEAR_KEYS:
            continue   # the Hertz law takes its stiffness from the material
        if key not in given and key not in OPTIONAL and key[0] not in ("calibration", "compare"):
            problems.append(f"{path}: [{key[0]}] {key[1]} missing (nor in its base): {KEYS[key].meaning}, {KEYS[key].unit}")
    for pair in EITHER:
        if not any(k in given for k in pair):
            problems.append(f"{path}: [{pair[0][0]}] needs {pair[0][1]} or {pair[1][1]} (nor in its base)")
    if given.get(("contact", "model")) == "hertz":
        problems += [f"{path}: [contact] {k} missing (nor in its base): model = \"hertz\" needs it ({KEYS[('contact', k)].meaning})"
                     for k in HERTZ_KEYS if ("contact", k) not in given]
    diameters, fractions = given.get(("particles", "diameters")), given.get(("particles", "mass_fractions"))
    if (diameters is None) != (fractions is None):
        problems.append(f"{path}: [particles] diameters and mass_fractions go together; "
                        f"{'mass_fractions' if fractions is None else 'diameters'} missing (nor in its base)")
    elif diameters is not None:
        if len(diameters) != len(fractions):
            problems.append(f"{path}: [particles] diameters has {len(diameters)} classes, mass_fractions "
                            f"{len(fractions)}: one fraction per diameter")
        elif abs(sum(fractions) - 1.0) > 1e-9:
            problems.append(f"{path}: [particles] mass_fractions = {fractions}: sum to {sum(fractions):.12g}; "
                            "must sum to 1")
    if ("particles", "static_bed_height") in given and ("particles", "static_solids_fraction") not in given:
        problems.append(f"{path}: [particles] static_bed_height needs static_solids_fraction (the count is "
                        "their product's volume over the sphere's)")
    lo, hi = given.get(("calibration", "bin_low"), 0.05), given.get(("calibration", "bin_high"), 0.65)
    if not lo < hi:   # ligfoam-calibrate's defaults
        problems.append(f"{path}: [calibration] bin_low = {lo:g} must be below bin_high = {hi:g}")
    if problems:
        raise CaseError("\n".join(problems))
    def v(table, key, default=None):
        return given.get((table, key), default)

    box = [v("bed", "width"), v("bed", "height"), v("bed", "thickness")]
    classes = [list(c) for c in zip(diameters, fractions)] if diameters is not None else None
    # a distribution's one diameter, where a stage takes one (TFM, U_mf, mesh check): the Sauter mean
    diameter = 1.0 / sum(w / d for d, w in classes) if classes else v("particles", "diameter")
    particle_volume = mean_particle_volume({"sizeClasses": classes, "particleDiameter": diameter})
    count = v("particles", "count") or round(v("particles", "static_solids_fraction") * box[0] * box[2]
                                             * v("particles", "static_bed_height") / particle_volume)
    angle = v("contact", "friction_angle")
    wall_angle = v("contact", "wall_friction_angle", angle)
    case = {
        "box": box, "particleDiameter": diameter, "sizeClasses": classes,
        "particleDensity": v("particles", "density"),
        "particleCount": count,
        "normalStiffness": v("contact", "normal_stiffness"), "tangentialStiffness": v("contact", "tangential_stiffness"),
        "restitution": v("contact", "restitution"), "frictionAngleDeg": angle,
        "frictionCoefficient": math.tan(math.radians(angle)),
        "wallRestitution": v("contact", "wall_restitution", v("contact", "restitution")),
        "wallFrictionAngleDeg": wall_angle, "wallFrictionCoefficient": math.tan(math.radians(wall_angle)),
        "gasDensity": v("gas", "density"), "gasViscosity": v("gas", "viscosity"),
        "U_mf": None if v("fluidization", "U_mf") == "computed" else v("fluidization", "U_mf"), "U_over_Umf": v("fluidization", "U_over_Umf"),
        "superficialVelocity": v("fluidization", "superficial_velocity"),
        "cellSize": v("mesh", "cell_size"), "cfdTimeStep": v("cfd", "time_step"), "timeStep": v("dem", "time_step"),
        # the DEM's step rule (DemParameters::stepsPerDampingRatio); 450 keeps every contact's e within 0.005
        "stepsPerDampingRatio": v("dem", "steps_per_damping_ratio", 450.0),
        "snapshotRate": v("snapshots", "rate"), "specularity": v("tfm", "specularity"),
        "alphaMax": v("tfm", "alpha_max"), "alphaMinFriction": v("tfm", "alpha_min_friction"),
        "tfmInitialSolidsFraction": v("tfm", "initial_solids_fraction"),
        "tfmRestitution": tfm_restitution(v("tfm", "restitution", v("contact", "restitution")),
                                          v("contact", "restitution"), math.tan(math.radians(angle))),
        "thetaSlipProduction": v("tfm", "theta_slip_production", "on"),   # v1912's, as before the key
        "tfmFrameRate": v("tfm", "frame_rate", v("snapshots", "rate")),
        "dragLaw": v("drag", "law", "Beetstra"),   # the paper's, when a file names none
        "contactModel": v("contact", "model", "hooke/stiffness"),   # the paper's likewise
        "youngsModulus": v("contact", "youngs_modulus"), "poissonRatio": v("contact", "poisson_ratio"),
        "maxImpactVelocity": v("contact", "max_impact_velocity"),
    }
    case = _fluidization(case)
    problems = derived_problems(case, path) + _tool_remarks(case, given, path)[0]
    if problems:
        raise CaseError("\n".join(problems))
    return case


def size_classes(case):
    """[[diameter, mass fraction], ...]: a distribution's classes, or the one class of a
    monodisperse bed (as DemParameters' sizeClassesInForce)."""
    return case.get("sizeClasses") or [[case["particleDiameter"], 1.0]]


def mean_particle_volume(case):
    """The mean sphere volume over the count [m^3]: pi d^3 / 6, or over a distribution's classes
    with number fractions (w_k / d_k^3) / sum_j (w_j / d_j^3)."""
    classes = size_classes(case)
    numbers = [w / d ** 3 for d, w in classes]
    return sum(n * math.pi / 6.0 * d ** 3 for n, (d, _) in zip(numbers, classes)) / sum(numbers)


def effective_restitution(e, mu):
    """The kinetic theory's restitution for frictional spheres: Chialvo & Sundaresan's (2013) fit to
    their DEM of sheared frictional spheres, e - 1.5 mu exp(-3 mu) (0.747 for e 0.9, mu 0.577)."""
    return e - 1.5 * mu * math.exp(-3.0 * mu)


def tfm_restitution(given, e, mu):
    """[tfm] restitution as a number: a number as given, "effective" from [contact]'s e and mu."""
    return effective_restitution(e, mu) if given == "effective" else given


def _fluidization(case):
    """Fill in whichever of the velocity, U/U_mf and U_mf follows from the others."""
    case = dict(case)
    u_mf, ratio, u = case["U_mf"], case["U_over_Umf"], case["superficialVelocity"]
    if u_mf is not None:
        if ratio is not None:
            case["superficialVelocity"] = ratio * u_mf
        else:
            case["U_over_Umf"] = u / u_mf
    return case


def with_packed_bed(case, report):
    """The case with U_mf computed where the file asks for it: its drag law at the packed bed's
    bulk alpha_s (`report`: its packedBed.json). Returns (case, how U_mf was found)."""
    if case["U_mf"] is not None:
        return case, f"U_mf = {case['U_mf']:g} m/s (given)"
    phi = report["bulkSolidsFraction"]
    u_mf = minimum_fluidization.minimum_fluidization_velocity(
        phi, case["particleDiameter"], case["particleDensity"], case["gasDensity"], case["gasViscosity"],
        case["dragLaw"])
    return _fluidization({**case, "U_mf": u_mf}), \
        f"U_mf = {u_mf:.6g} m/s (computed: {case['dragLaw']} drag at the packed bed's alpha_s = {phi:.4f})"


def narrowed(case, width):
    """The case on a bed `width` wide (the same thickness, particles and packing: the particle
    count in proportion); the case itself for width None."""
    if width is None or width == case["box"][0]:
        return case
    return {**case, "box": [width, *case["box"][1:]],
            "particleCount": round(case["particleCount"] * width / case["box"][0])}


def derived_problems(case, where):
    """The checks that need several keys: the mesh fits the box in whole cells no smaller than a
    particle; the CFD step is a whole number of DEM steps; the TFM's initial bed fits the box.
    (The DEM step against the collision time is ligfoam-dem-check's, which `check` runs.)"""
    problems = []
    cell = case["cellSize"]
    for axis, length, n in grid.misfits(case["box"], cell):
        problems.append(f"{where}: [mesh] cell_size = {cell:g} m: the bed {axis} {length:g} m is "
                        f"{n:.4g} cells; it must be a whole number of cells")
    largest = max(d for d, _ in size_classes(case))
    if cell < largest:
        problems.append(f"{where}: [mesh] cell_size = {cell:g} m: smaller than the particle diameter "
                        f"{largest:g} m (the void fraction of a cell needs several particles)")
    if not grid.whole(case["cfdTimeStep"] / case["timeStep"]):
        problems.append(f"{where}: [cfd] time_step = {case['cfdTimeStep']:g} s: must be a whole number of DEM steps "
                        f"({case['timeStep']:g} s); it is {case['cfdTimeStep'] / case['timeStep']:.4g}")
    if case["tfmRestitution"] < 0:   # only "effective" can make it: e small, friction near 1/3
        problems.append(f"{where}: [tfm] restitution = \"effective\": [contact] restitution {case['restitution']:g} with "
                        f"the friction coefficient {case['frictionCoefficient']:.3g} gives e - 1.5 mu exp(-3 mu) = "
                        f"{case['tfmRestitution']:.3g}, below 0; give [tfm] restitution a number in [0, 1]")
    W, H, Z = case["box"]
    solids = case["particleCount"] * mean_particle_volume(case)
    tfm_bed = solids / (case["tfmInitialSolidsFraction"] * W * Z)
    if tfm_bed >= H:
        problems.append(f"{where}: [particles]: {case['particleCount']} spheres make a bed {tfm_bed:.4g} m high at "
                        f"alpha_s = {case['tfmInitialSolidsFraction']:g}, not below the box height {H:g} m")
    return problems


# The paper's velocity profile (figure 5b) is at 5.5 cm of its 6 cm static bed (69,611 spheres at
# alpha_s 0.6): a bed of another height gets the profile at the same fraction of its own.
PAPER_PROFILE_FRACTION_OF_STATIC_BED = 0.055 / 0.06


def static_bed_height(case):
    """The static bed's height [m]: the spheres' volume at the TFM's initial alpha_s over W x Z."""
    W, _, Z = case["box"]
    return case["particleCount"] * mean_particle_volume(case) / (case["tfmInitialSolidsFraction"] * W * Z)


def default_profile_height(case):
    return PAPER_PROFILE_FRACTION_OF_STATIC_BED * static_bed_height(case)


def _tool_remarks(case, given, where):
    """The [compare] and [calibration] keys against the bed: (problems, notes). A profile at or
    above the box is refused. Said, not refused: a profile above the static bed lies in the bed
    only where the bed expands past it (ligfoam-compare warns where it does not); exclusions that
    cover the static bed leave only its expansion (the fluidized bed is taller)."""
    problems, notes = [], []
    H0, H = static_bed_height(case), case["box"][1]
    profile = given.get(("compare", "profile_height"))
    if profile is not None and profile >= H:
        problems.append(f"{where}: [compare] profile_height = {profile:g} m: at or above the box height {H:g} m; "
                        f"must be inside the bed (the static bed is {H0:.4g} m; without the key the profile is at "
                        f"{default_profile_height(case):.4g} m, the paper's fraction of it)")
    elif profile is not None and profile > H0:
        notes.append(f"[compare] profile_height = {profile:g} m is above the static bed ({H0:.4g} m): it is inside "
                     f"the bed only where the bed expands past it")
    low = given.get(("calibration", "distributor_exclusion"), 0.01)   # ligfoam-calibrate's defaults
    top = given.get(("calibration", "surface_exclusion"), 0.01)
    if low + top >= H0:
        notes.append(f"[calibration] distributor_exclusion = {low:g} m and surface_exclusion = {top:g} m cover the "
                     f"whole static bed ({H0:.4g} m high): the calibration keeps only the wall cells of the bed's "
                     f"expansion above it, if any")
    return problems, notes


def tool_notes(arg):
    """What `check` says of the case file's [compare] and [calibration] keys without refusing
    them (_tool_remarks); the file must load cleanly."""
    return _tool_remarks(load(arg), _given(resolve(arg)), resolve(arg))[1]


def tool_options(arg):
    """The flags of ligfoam-calibrate ("calibration") and ligfoam-compare ("compare") that the
    case file sets, e.g. {"calibration": ["--slabs", "6"], "compare": []}; the file must already
    have loaded cleanly. A command reads them once, at its start: an edit of the file while a long
    command runs does not reach its later stages (nor a key its loaded code does not know)."""
    values = _read(resolve(arg), [])
    flags = {"calibration": [], "compare": []}
    for (table, key), spec in TOOL_KEYS.items():
        if (table, key) in values:
            value = values[(table, key)][0]
            flags[table] += [spec.flag, value if isinstance(value, str) else repr(value)]
    return flags
