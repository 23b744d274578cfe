"""The TFM reruns' front and rear wall conditions: one folder of cases/tfm/variants each, described
by its variant.json (tfm_writer.py writes the case from it). A reproduction, the comparison
in parts, the export and the README iterate over these; adding a condition is adding a folder."""
import functools
from dataclasses import dataclass

from .tfm_writer import variants

DEFAULT = ("newBC", "JJ")   # the paper's two


@dataclass(frozen=True)
class Wall:
    name: str        # the case writer's variant (make_case.py --variant), and the reproduction's stage tfm-<name>
    label: str       # the comparison's source ("TFM JJ")
    title: str       # the README's ("TFM, JJ")
    summary: str
    calibrated: bool  # made from the calibration's wallCalibration

    @property
    def stage(self):
        return f"tfm-{self.name}"


@functools.lru_cache(maxsize=None)
def _variants():
    """The variants as the case writer reads them (once a process)."""
    return tuple(Wall(name, v["label"], v["title"], v["summary"], "calibration" in v.get("files", {}).values())
                 for name, v in variants().items())


def all_walls():
    """Every wall condition, in variant.json's order."""
    return list(_variants())


def wall(name):
    """The wall condition `name` (case-insensitive); ValueError naming the known ones."""
    for w in all_walls():
        if w.name.lower() == name.lower():
            return w
    raise ValueError(f"no wall condition {name!r} (known: {', '.join(w.name for w in all_walls())})")


def walls(names=None):
    """The conditions `names`, in that order (None: the paper's two)."""
    return [wall(n) for n in (DEFAULT if names is None else names)]


def by_label(label):
    return next((w for w in all_walls() if w.label == label), None)


def of_wall_bc(wall_bc):
    """The wall condition a --wall-bc value gives: a condition's name ('jj', 'lb'), else the
    calibrated one, whose value is then its wallCalibration file."""
    named = [w for w in all_walls() if not w.calibrated and w.name.lower() == wall_bc.lower()]
    return named[0] if named else next(w for w in all_walls() if w.calibrated)
