#!/usr/bin/env python3
"""Drivers of the foam-side/tfm integration tests (mesh and check also serve the coupled
solver's ligfoamReconstructTest).

  tfm_case.py mesh  <case template> <work dir>          copy the case, run blockMesh
  tfm_case.py run <make_case.py> <variant> <work dir> <lib dir> <np> <steps> <solver>
                                                        make the bed case on a 15 x 20 x 3 mesh,
                                                        run <solver> for <steps> steps of
                                                        2e-4 s (serial or mpirun -np <np>); it must
                                                        end, load its libraries and (newBC) log
                                                        the bound counts at each write
  tfm_case.py check <test app> <work dir> <check>       run one check of the app; it must print
                                                        "PASS <check>"; for `counters` the log
                                                        line of each write must carry the counts
"""
import os
import re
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
    elif mode == "run":
        make_case, variant, work, lib_dir, np, steps, solver = sys.argv[2:9]
        np, steps = int(np), int(steps)
        dt = 2e-4
        end = steps * dt
        subprocess.check_call([sys.executable, make_case, "--variant", variant, "--out", work,
                               "--cells", "15x20x3", "--end-time", repr(end), "--delta-t", repr(dt),
                               "--fixed-step", "--write-interval", repr(end / 2),
                               "--lib-dir", lib_dir, "--np", str(np), "--prepare"])
        cmd = [solver]
        if np > 1:
            cmd = ["mpirun", "--allow-run-as-root", "-np", str(np)] + cmd + ["-parallel"]
        out = run(cmd, work, "log.twoPhaseEulerFoam")
        errors = []
        if not out.rstrip().endswith("End") and "Finalising parallel run" not in out[-200:]:
            errors.append("the solver did not reach End")
        n_steps = len(re.findall(r"^Time = ", out, re.M))
        if n_steps != steps:
            errors.append(f"{n_steps} time steps, expected {steps}")
        for lib in ("libligfoamTfmWallSlip.so", "libligfoamTfmBeetstraDrag.so",
                    "libligfoamTfmJohnsonJackson.so") + (("libligfoamTfmLiBenyahia.so",) if variant == "LB" else ()):
            if f"{lib}" not in open(os.path.join(work, "system", "controlDict")).read():
                errors.append(f"{lib} is not in libs")
        if "Could not load" in out:
            errors.append("a library did not load")
        logs = re.findall(r"^calibratedParticleSlip: patch (\w+) of U.particles at time (\S+): "
                          r"last update (\d+) faces", out, re.M)
        if variant == "newBC":
            patches = {p for p, _, _ in logs}
            if patches != {"frontWall", "rearWall"} or len(logs) != 4:
                errors.append(f"expected the bound log of frontWall and rearWall at 2 writes, got {logs}")
            # 15 x 20 cells per wall; the freeboard (alpha_s < 0.01) is 14 of the 20 rows at
            # the start, so the counts must lie in [0, 300] and be reported as whole faces
            if any(not 0 <= int(n) <= 300 for _, _, n in logs):
                errors.append(f"face counts outside [0, 300]: {logs}")
        elif logs:
            errors.append(f"{variant} run logged calibratedParticleSlip lines")
        if errors:
            sys.exit("FAIL: " + "; ".join(errors) + f" (see {work}/log.twoPhaseEulerFoam)")
        print(f"OK: {variant} on {np} rank(s), {n_steps} steps; bound logs {logs}")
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
        print("\n".join(l for l in out.splitlines() if l.startswith(("PASS", "FAIL", "kernel:", "K:", "uniform:"))))
    else:
        sys.exit(f"unknown mode {mode}")


if __name__ == "__main__":
    main()
