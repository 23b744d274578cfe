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

SHIPPED = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "cases")
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")

# (table, key): (unit, low, high, low included, meaning[, int]). Only the keys the stages read
# from the case file are here; the rest of a bed (particles, gas, geometry, contact stiffnesses)
# is still the paper's (docs/physics.md §1) until the stages read them.
KEYS = {
    ("fluidization", "U_over_Umf"): ("-", 0.0, 20.0, False, "superficial velocity as a multiple of U_mf"),
    ("fluidization", "superficial_velocity"): ("m/s", 0.0, 20.0, False, "superficial gas velocity at the inlet"),
    ("fluidization", "U_mf"): ("m/s", 0.0, 20.0, False, "minimum fluidization velocity"),
    ("contact", "restitution"): ("-", 0.0, 1.0, False, "coefficient of restitution, particle-particle = particle-wall"),
    ("contact", "friction_angle"): ("deg", 0.0, 90.0, False, "friction angle; the coefficient is tan(angle)"),
    ("dem", "time_step"): ("s", 0.0, 1e-3, False, "DEM time step"),
}
# Options of the calibration (ligfoam-calibrate) and the comparison (ligfoam-compare): optional,
# each passed as its flag; a key left out keeps the tool's default (docs/calibration.md).
TOOL_KEYS = {
    ("calibration", "cell_size"): ("m", 0.0, 0.1, False, "x-y cell; n = round(W / cell_size)", "--cell-size"),
    ("calibration", "slabs"): ("-", 2, 100, True, "virtual slabs across the thickness", "--slabs", int),
    ("calibration", "distributor_exclusion"): ("m", 0.0, 1.0, True, "cells below this height left out",
                                               "--distributor-exclusion"),
    ("calibration", "surface_exclusion"): ("m", 0.0, 1.0, True, "cells this far below the surface left out",
                                           "--surface-exclusion"),
    ("calibration", "surface_alpha"): ("-", 0.0, 1.0, False, "alpha_s that defines the bed surface", "--surface-alpha"),
    ("calibration", "min_particles"): ("-", 1, 10**6, True, "particle centres needed in each wall slab",
                                       "--min-particles", int),
    ("calibration", "bin_low"): ("-", 0.0, 1.0, True, "lowest alpha_s bin edge", "--bin-low"),
    ("calibration", "bin_high"): ("-", 0.0, 1.0, False, "highest alpha_s bin edge", "--bin-high"),
    ("calibration", "bin_width"): ("-", 0.0, 1.0, False, "alpha_s bin width", "--bin-width"),
    ("calibration", "min_bin_points"): ("-", 3, 10**9, True, "bins with fewer wall faces stay out of the fit",
                                        "--min-bin-points", int),
    ("calibration", "block_frames"): ("-", 1, 10**6, True, "bootstrap block [frames]", "--block-frames", int),
    ("calibration", "bootstrap"): ("-", 0, 10**6, True, "bootstrap resamples (0: off)", "--bootstrap", int),
    ("calibration", "confidence"): ("-", 0.0, 1.0, False, "bootstrap confidence level", "--confidence"),
    ("calibration", "specularity"): ("-", 0.0, 1.0, True, "Johnson & Jackson specularity of the comparison curve",
                                     "--specularity"),
    ("compare", "profile_height"): ("m", 0.0, 10.0, False, "height of the velocity profile and convection cells",
                                    "--profile-height"),
    ("compare", "bubble_threshold"): ("-", 0.0, 1.0, False, "alpha_s below which a cell is bubble",
                                      "--bubble-threshold"),
    ("compare", "min_bubble_cells"): ("-", 1, 10**6, True, "smallest bubble counted [cells]", "--min-bubble-cells",
                                      int),
}
KEYS.update({k: v[:5] for k, v in TOOL_KEYS.items()})
TABLES = sorted({t for t, _ in KEYS})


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
            unit, lo, hi, closed, meaning = KEYS[(table, key)]
            integer = len(TOOL_KEYS.get((table, key), ())) > 6
            number = value if isinstance(value, (int, float)) and not isinstance(value, bool) else None
            if integer and not isinstance(number, int):
                number = None
            if number is None or not math.isfinite(number) or not ((lo <= number) if closed else (lo < number)) \
                    or number > hi:
                problems.append(f"{path}: [{table}] {key} = {value!r}: must be {'an integer' if integer else 'a number'} "
                                f"in {'[' if closed else '('}{lo:g}, {hi:g}]{'' if unit == '-' else ' ' + unit} "
                                f"({meaning})")
                continue
            values[(table, key)] = (number if integer else float(number), path)
    # the two forms of the velocity: one in a file replaces the other of its base
    mine = {k for k in ("U_over_Umf", "superficial_velocity") if k in data.get("fluidization", {})}
    if len(mine) == 2:
        problems.append(f"{path}: [fluidization] gives both U_over_Umf and superficial_velocity; give one")
    elif mine:
        other = ({"U_over_Umf", "superficial_velocity"} - mine).pop()
        values.pop(("fluidization", other), None)
    if problems:
        raise CaseError("\n".join(problems))
    return values


def load(arg):
    """The case as the stages read it: superficialVelocity [m/s], U_over_Umf, restitution,
    frictionAngleDeg, frictionCoefficient, timeStep [s]. Raises CaseError with every problem.
    A reproduction stores this dict as its identity (launcher/reproduce.py): a key added to it
    makes every stored reproduction "another set-up", so a new key needs a migration there."""
    path = resolve(arg)
    values = _read(path, [])
    problems = []
    given = {k: v for (t, k), (v, _) in values.items()}
    for key in ("U_mf", "restitution", "friction_angle", "time_step"):
        if key not in given:
            table = next(t for t, k in KEYS if k == key)
            problems.append(f"{path}: [{table}] {key} missing (nor in its base): {KEYS[(table, key)][4]}, "
                            f"{KEYS[(table, key)][0]}")
    has_ratio, has_velocity = "U_over_Umf" in given, "superficial_velocity" in given
    if not (has_ratio or has_velocity):
        problems.append(f"{path}: [fluidization] needs U_over_Umf or superficial_velocity (nor in its base)")
    lo, hi = given.get("bin_low", 0.05), given.get("bin_high", 0.65)   # ligfoam-calibrate's defaults
    if not lo < hi:
        problems.append(f"{path}: [calibration] bin_low = {lo:g} must be below bin_high = {hi:g}")
    if problems:
        raise CaseError("\n".join(problems))
    u_mf = given["U_mf"]
    ratio = given["U_over_Umf"] if has_ratio else given["superficial_velocity"] / u_mf
    angle = given["friction_angle"]
    return {
        "superficialVelocity": ratio * u_mf if has_ratio else given["superficial_velocity"],
        "U_over_Umf": ratio,
        "restitution": given["restitution"],
        "frictionAngleDeg": angle,
        "frictionCoefficient": math.tan(math.radians(angle)),
        "timeStep": given["time_step"],
    }


def tool_options(arg, tool):
    """The flags of ligfoam-calibrate (tool "calibration") or ligfoam-compare ("compare") that
    the case file sets, e.g. ["--slabs", "6"]; the file must already have loaded cleanly."""
    values = _read(resolve(arg), [])
    flags = []
    for (table, key), spec in TOOL_KEYS.items():
        if table == tool and (table, key) in values:
            flags += [spec[5], repr(values[(table, key)][0])]
    return flags
