#!/usr/bin/env python3
"""Layering test: coupling/, analysis/ and numerics/ use neither OpenFOAM nor LIGGGHTS.

Two checks, each of which fails with the file and line at fault:
 1. no file under coupling/, analysis/ or numerics/ includes a header that OpenFOAM (any .H of the v1912
    source tree, or a <...lnInclude...> path) or LIGGGHTS (any header of /usr/include/liggghts)
    provides, unless the project itself has a file of that name in the same folder tree;
 2. in compile_commands.json, no translation unit under coupling/, analysis/, numerics/ or tests/unit/
    sees an OpenFOAM or LIGGGHTS include path (the unit targets build without them).

usage: check_layering.py <source dir> <compile_commands.json> <liggghts include dir> [openfoam src]
       check_layering.py --self-test <...same...>   (plants a bad include and expects a failure)
"""
import json
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
# LIGGGHTS ships error.h and memory.h, names the C library has too: <error.h> is the system's.
SYSTEM_DIRS = ("/usr/include", "/usr/include/x86_64-linux-gnu")
GUARDED = ("coupling", "analysis", "numerics")


def third_party_headers(liggghts_dir, openfoam_src):
    lig = {f for f in os.listdir(liggghts_dir)} if os.path.isdir(liggghts_dir) else set()
    foam = set()
    if openfoam_src and os.path.isdir(openfoam_src):
        for root in ("src", "applications"):
            for dirpath, _, files in os.walk(os.path.join(openfoam_src, root)):
                foam.update(f for f in files if f.endswith(".H"))
    return lig, foam


def check_includes(source_dir, lig, foam):
    problems = []
    for top in GUARDED:
        base = os.path.join(source_dir, top)
        own = set()
        for dirpath, _, files in os.walk(base):
            own.update(files)
        for dirpath, _, files in os.walk(base):
            for f in files:
                path = os.path.join(dirpath, f)
                try:
                    text = open(path, encoding="utf-8", errors="replace").read()
                except OSError:
                    continue
                for m in INCLUDE.finditer(text):
                    inc = m.group(2)
                    if m.group(1) == "<" and any(os.path.exists(os.path.join(d, inc)) for d in SYSTEM_DIRS):
                        continue
                    name = os.path.basename(inc)
                    line = text.count("\n", 0, m.start()) + 1
                    where = f"{os.path.relpath(path, source_dir)}:{line}"
                    if "lnInclude" in inc or "liggghts" in inc.lower():
                        problems.append(f"{where}: includes '{inc}' (OpenFOAM/LIGGGHTS path)")
                    elif name in own:
                        continue
                    elif name in lig:
                        problems.append(f"{where}: includes '{inc}', a LIGGGHTS header")
                    elif name in foam:
                        problems.append(f"{where}: includes '{inc}', an OpenFOAM header")
    return problems


def check_compile_commands(source_dir, db_path, liggghts_dir):
    problems = []
    with open(db_path) as f:
        db = json.load(f)
    guarded = [os.path.join(source_dir, d) + os.sep for d in GUARDED + ("tests/unit",)]
    for entry in db:
        src = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
        if not any(src.startswith(g) for g in guarded):
            continue
        cmd = entry.get("command") or " ".join(entry.get("arguments", []))
        for bad in ("_openfoam", "lnInclude", liggghts_dir, "OpenFOAM-v1912"):
            if bad in cmd:
                problems.append(f"{os.path.relpath(src, source_dir)}: compiled with '{bad}' on its include path")
                break
    return problems


def run(source_dir, db, liggghts_dir, openfoam_src):
    lig, foam = third_party_headers(liggghts_dir, openfoam_src)
    if not lig:
        return [f"no LIGGGHTS headers found in {liggghts_dir}: cannot check"]
    problems = check_includes(source_dir, lig, foam)
    problems += check_compile_commands(source_dir, db, liggghts_dir)
    return problems


def main(argv):
    self_test = argv[:1] == ["--self-test"]
    args = argv[1:] if self_test else argv
    if len(args) < 3:
        sys.exit(__doc__)
    source_dir, db, liggghts_dir = (os.path.abspath(args[0]), args[1], args[2])
    openfoam_src = args[3] if len(args) > 3 else ""
    if self_test:
        # A copy of the guarded tree with one planted include of each kind must fail twice.
        with tempfile.TemporaryDirectory() as tmp:
            for top in GUARDED:
                os.makedirs(os.path.join(tmp, top))
            with open(os.path.join(tmp, "coupling", "bad.cpp"), "w") as f:
                f.write('#include "atom.h"\n#include <vector>\n')
            with open(os.path.join(tmp, "analysis", "bad.hpp"), "w") as f:
                f.write('#include "fvCFD.H"\n')
            lig, foam = third_party_headers(liggghts_dir, openfoam_src)
            found = check_includes(tmp, lig, foam)
            want = 2 if foam else 1
            if len(found) != want:
                sys.exit(f"FAIL: self-test expected {want} problems, got {found}")
            print(f"OK: self-test caught {found}")
        return
    problems = run(source_dir, db, liggghts_dir, openfoam_src)
    if problems:
        sys.exit("FAIL: layering broken:\n  " + "\n  ".join(problems))
    print("OK: coupling/, analysis/ and numerics/ include no OpenFOAM or LIGGGHTS header; "
          "unit targets compile without their include paths")


if __name__ == "__main__":
    main(sys.argv[1:])
