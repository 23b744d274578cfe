"""Written ASCII OpenFOAM fields, as the TFM solver tests and bench/tfm_speed.py compare them."""
import os
import re
import sys

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def internal_field_tokens(path):
    """The numbers of a field's internalField (uniform or nonuniform) as written, as text: two
    fields written at full precision are bitwise equal when their tokens are."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"^internalField\s+(.*?);\s*$", text, re.M | re.S)
    if not m:
        sys.exit(f"FAIL: no internalField in {path}")
    return _NUMBER.findall(m.group(1).split("(", 1)[-1])   # after the list's count


def internal_field(path):
    return [float(t) for t in internal_field_tokens(path)]


def max_relative_difference(dir_a, dir_b, field):
    """max |a - b| over the cells of `field` in two time directories, over max |a|; inf when the
    two hold different numbers of values."""
    a, b = internal_field(os.path.join(dir_a, field)), internal_field(os.path.join(dir_b, field))
    if len(a) != len(b):
        return float("inf")
    return max(abs(x - y) for x, y in zip(a, b)) / (max(abs(x) for x in a) or 1.0)
