"""A bed's grid: its box in cubes of one size ([mesh] cell_size). Every target's cell counts come
from here: the case-file check, the coupled case and the TFM case."""

AXES = ("width", "height", "thickness")


def whole(ratio):
    """Whether `ratio` is a whole number of at least 1 (to 1e-6 relative)."""
    return abs(ratio - round(ratio)) <= 1e-6 * max(1.0, abs(ratio)) and round(ratio) >= 1


def misfits(box, cell):
    """The axes of `box` (W, H, Z) [m] that are not a whole number of `cell` [m] cubes: (axis,
    length, cells as a fraction) each."""
    return [(axis, length, length / cell) for axis, length in zip(AXES, box) if not whole(length / cell)]


def counts(box, cell):
    """(nx, ny, nz): `box` in `cell` cubes; ValueError naming the first axis that does not fit."""
    bad = misfits(box, cell)
    if bad:
        axis, length, n = bad[0]
        raise ValueError(f"the {axis} {length:g} m is {n:.4g} cells of {cell:g} m; it must be a whole number")
    return tuple(round(length / cell) for length in box)
