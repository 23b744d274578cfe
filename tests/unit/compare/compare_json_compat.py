#!/usr/bin/python3
"""compare.json of an earlier version (snake_case keys) reads as this version's: the file that
ligfoam-compare writes, with its keys turned back to snake_case, loads (analysis/scripts/
compare_json.py) to the same dict, and paper_findings.py decides the same findings from it.

usage: compare_json_compat.py <source dir> <compare.json of ligfoam-compare> <work dir>
"""
import json
import os
import re
import shutil
import sys


def snake(key):
    """camelCase_unit -> snake_case_unit, as ligfoam-compare wrote them before."""
    head, sep, unit = key.partition("_")
    return re.sub(r"([A-Z])", lambda m: "_" + m.group(1).lower(), head) + sep + unit


def snaked(value):
    if isinstance(value, dict):
        return {snake(k): snaked(v) for k, v in value.items()}
    if isinstance(value, list):
        return [snaked(v) for v in value]
    return value


def main():
    source, current, work = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
    sys.path.insert(0, os.path.join(source, "analysis", "scripts"))
    import compare_json
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "compare"))
    with open(current) as f:
        new = json.load(f)
    old = snaked(new)
    if "code_version" not in old or "fieldWindowUsed" in json.dumps(old):
        sys.exit(f"FAIL: the snake_case copy is not in the old style: {sorted(old)[:8]}")
    path = os.path.join(work, "compare", "compare.json")
    with open(path, "w") as f:
        json.dump(old, f)
    same = lambda a, b: json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)   # NaN != NaN as values
    if not same(compare_json.load(path), new):
        sys.exit("FAIL: the old-style file does not load to the current keys")
    if not same(compare_json.load(current), new):
        sys.exit("FAIL: the current file changed on loading")
    print(f"OK: {len(json.dumps(old))} bytes of snake_case compare.json read as the camelCase one")


if __name__ == "__main__":
    main()
