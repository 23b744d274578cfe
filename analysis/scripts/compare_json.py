"""Read ligfoam-compare's compare.json, of this version or an earlier one.

Its keys are camelCase with the unit as a suffix (cellSize_m, fieldWindowUsed, velocityY_m_per_s),
as calibration.json's. Files written before that used snake_case (cell_size_m, field_window_used,
velocity_y_m_per_s); load() renames their keys, so every reader takes both.
"""
import json
import re

UNITS = ("_m_per_s2", "_m_per_s", "_per_s", "_m", "_s")
KEPT = {"alpha_s", "dx_m", "dy_m", "first_s", "last_s", "start_s", "end_s", "height_m", "source_m",
        "reference_m", "difference_m", "gravity_m_per_s2"}   # the same in both styles


def camel(key):
    """snake_case_unit -> snakeCase_unit (the unit suffix kept); other keys as they are."""
    if key in KEPT or "_" not in key or not re.fullmatch(r"[a-z0-9_]+", key):
        return key
    unit = next((u for u in UNITS if key.endswith(u) and len(key) > len(u)), "")
    parts = key[: len(key) - len(unit)].split("_")
    return parts[0] + "".join(p[:1].upper() + p[1:] for p in parts[1:]) + unit


def upgraded(value):
    if isinstance(value, dict):
        return {camel(k): upgraded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [upgraded(v) for v in value]
    return value


def load(path):
    with open(path) as f:
        data = json.load(f)
    return upgraded(data) if "code_version" in data or "command_line" in data else data
