#!/usr/bin/env python3
"""Drivers of the foam-side/tfm integration tests.

  tfm_case.py mesh  <case template> <work dir>          copy the case, run blockMesh
  tfm_case.py check <test app> <work dir> <check>       run one check of the app; it must print
                                                        "PASS <check>"; for `counters` the log
                                                        line of each write must carry the counts
"""
import os
import shutil
import subprocess
import sys


def run(cmd, cwd, log):
    path = os.path.join(cwd, log)
    with open(path, "w") as out:
        rc = subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
    with open(path) as f:
        text = f.read()
    if rc != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {rc}; see {path}:\n{text[-4000:]}")
    return text


def main():
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    mode = sys.argv[1]
    if mode == "mesh":
        template, work = sys.argv[2:4]
        shutil.rmtree(work, ignore_errors=True)
        shutil.copytree(template, work)
        run(["blockMesh"], work, "log.blockMesh")
        print(f"OK: mesh in {work}")
    elif mode == "check":
        app, work, check = sys.argv[2:5]
        out = run([app, "-check", check], work, f"log.{check}")
        if f"PASS {check}" not in out:
            sys.exit(f"FAIL: no 'PASS {check}' in the output:\n{out[-4000:]}")
        if check == "counters":
            expected = [l.split("EXPECT-LOG ", 1)[1] for l in out.splitlines() if "EXPECT-LOG " in l]
            logged = [l for l in out.splitlines() if l.startswith("calibratedParticleSlip: patch ")]
            if len(expected) != 2:
                sys.exit(f"FAIL: expected 2 EXPECT-LOG lines, got {len(expected)}")
            for e in expected:
                if not any(e in l for l in logged):
                    sys.exit(f"FAIL: no write log line contains '{e}'; log lines: {logged}")
        print("\n".join(l for l in out.splitlines() if l.startswith(("PASS", "FAIL", "kernel"))))
    else:
        sys.exit(f"unknown mode {mode}")


if __name__ == "__main__":
    main()
