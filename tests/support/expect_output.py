#!/usr/bin/python3
"""Run a command and require both its exit status and its output: ctest's PASS_REGULAR_EXPRESSION
alone ignores the exit status, so an error path that printed the right message but exited 0
(or a success that printed it and then crashed) would pass.

usage: expect_output.py --exit N [--regex RE ...] -- COMMAND [ARG ...]
Each RE must match somewhere in stdout + stderr (re.S: '.' spans lines). Exits 0 when all hold.
"""
import argparse
import re
import subprocess
import sys


def main():
    if "--" not in sys.argv:
        sys.exit(__doc__)
    split = sys.argv.index("--")
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exit", type=int, required=True, help="the exit status required")
    ap.add_argument("--regex", action="append", default=[], help="a pattern the output must contain")
    a = ap.parse_args(sys.argv[1:split])
    cmd = sys.argv[split + 1:]
    r = subprocess.run(cmd, capture_output=True, text=True)
    out = r.stdout + r.stderr
    sys.stdout.write(out)
    problems = []
    if r.returncode != a.exit:
        problems.append(f"exit status {r.returncode}, expected {a.exit}")
    problems += [f"no match for /{p}/" for p in a.regex if not re.search(p, out, re.S)]
    for p in problems:
        print(f"expect_output: {p}")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
