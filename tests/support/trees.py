"""A folder's files as bytes, for tests that compare two written cases."""
import os


def tree(top):
    """Every file under `top`: relative path -> bytes, with `top` itself read as X (so that two
    cases written to different folders compare equal when only their paths differ)."""
    out = {}
    for d, _, names in os.walk(top):
        for n in names:
            with open(os.path.join(d, n), "rb") as f:
                out[os.path.relpath(os.path.join(d, n), top)] = f.read().replace(top.encode(), b"X")
    return out
