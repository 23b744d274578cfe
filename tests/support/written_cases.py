"""Checks of the case writers' output: a folder's files as bytes, and a refusal that writes nothing."""
import os
import shutil


def tree(top):
    """Every file under `top`: relative path -> bytes, with `top` itself read as X (so that two
    cases written to different folders compare equal when only their paths differ)."""
    out = {}
    for d, _, names in os.walk(top):
        for n in names:
            with open(os.path.join(d, n), "rb") as f:
                out[os.path.relpath(os.path.join(d, n), top)] = f.read().replace(top.encode(), b"X")
    return out


def refused(check, write, case, out, says, error):
    """`write(case, out)` must raise `error` saying `says`, and leave nothing at `out`."""
    try:
        write(case, out)
        check(False, f"{case} written")
        shutil.rmtree(out, ignore_errors=True)   # so that the next refusal is judged on its own
    except error as e:
        check(says in str(e), f"refusal says {says!r}: {e}")
    check(not os.path.exists(out), f"nothing written for a refused case: {says}")
