"""Edits of OpenFOAM dictionary files in a case being written (tfm_writer.py): each replaces an
entry that must be there as often as it says, and otherwise says where it expected it; and the
writers' one error (coupled_writer.py raises it too)."""
import os
import re
import subprocess


class CaseWriteError(Exception):
    """A case that cannot be written: what, where, and what is allowed."""


def read(path):
    with open(path) as f:
        return f.read()


def write_text(path, text):
    with open(path, "w") as f:
        f.write(text)


def set_entry(path, key, value):
    """Replace the value of the one top-level `key value;` line."""
    text, n = re.subn(rf"^({re.escape(key)}\s+)[^;]*;", lambda m: m.group(1) + value + ";", read(path), flags=re.M)
    if n != 1:
        raise CaseWriteError(f"expected one '{key}' entry in {path}, found {n}")
    write_text(path, text)


def set_keyword(path, key, value, count, old=r"[^;\s]+"):
    """Replace the value of every `key <old>;` line at any depth (`old` a pattern of the value
    replaced: default one word or number); `count` of them must be there."""
    text, n = re.subn(rf"^(\s*{re.escape(key)}\s+){old};", lambda m: m.group(1) + value + ";", read(path),
                      flags=re.M)
    if n != count:
        raise CaseWriteError(f"expected {count} '{key}' entries in {path}, found {n}")
    write_text(path, text)


def set_braced(path, outer, inner, value):
    """Replace the value of `inner` in the one-line `outer { inner <value>; ... }`."""
    text, n = re.subn(rf"^(\s*{re.escape(outer)}\s*\{{\s*{re.escape(inner)}\s+)[^;\s]+;",
                      lambda m: m.group(1) + value + ";", read(path), flags=re.M)
    if n != 1:
        raise CaseWriteError(f"expected one '{outer} {{ {inner} ... }}' entry in {path}, found {n}")
    write_text(path, text)


def replace_once(path, old, new):
    """Replace the `old` text, which must be there once."""
    text = read(path)
    if text.count(old) != 1:
        raise CaseWriteError(f"expected one '{old.strip()}' in {path}, found {text.count(old)}")
    write_text(path, text.replace(old, new, 1))


def has_entry(path, key):
    return re.search(rf"^\s*{re.escape(key)}\s", read(path), re.M) is not None


def run(cmd, cwd):
    log = os.path.join(cwd, "log." + os.path.basename(cmd[0]))
    with open(log, "w") as out:
        if subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT) != 0:
            raise CaseWriteError(f"{' '.join(cmd)} failed; see {log}")
