#!/usr/bin/python3
"""Another packing of the same bed (`--packing-seed`), on a bed of 1,500 spheres 0.01 m wide:

  1. `ligfoam pack-bed` with and without --packing-seed: two folders, the same spheres, the seed
     recorded in packedBed.json and given to LIGGGHTS' insert/pack, and another packing (the
     settling histories differ: the spheres start elsewhere);
  2. `ligfoam reproduce --packing-seed` runs from the seeded packing, on the case's own width:
     its folder is paper/<case>-seed<N>, its identity holds the seed (a bare command continues
     it, another seed is refused there).

usage: packing_seed.py <build/bin/ligfoam> <work dir>
"""
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys

SEED = 49979687        # a prime > 10000, as LIGGGHTS needs
DEFAULT_SEED = 32452867
COUNT = 1500

errors = []


def check(ok, what):
    if not ok:
        errors.append(what)
        print(f"FAIL: {what}", flush=True)


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main():
    ligfoam, work = sys.argv[1], os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, LIGFOAM_RUN_DIR=work)
    case = os.path.join(work, "seeded_bed.toml")   # case 1's spheres, fewer of them: a bed of its own
    with open(case, "w") as f:
        f.write(f'base = "case1"\n[bed]\nwidth = 0.01\n[particles]\ncount = {COUNT}\n')

    def run(*args, expect_ok=True):
        r = subprocess.run([ligfoam, *args], env=env, capture_output=True, text=True)
        if expect_ok and r.returncode != 0:
            sys.exit(f"FAIL: ligfoam {' '.join(args)} exited {r.returncode}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
        return r

    # 1. two packings of one bed
    run("pack-bed", case, "--np", "1")
    run("pack-bed", case, "--np", "1", "--packing-seed", str(SEED))
    plain, seeded = (os.path.join(work, f"packedBed-seeded_bed{s}") for s in ("", f"-seed{SEED}"))
    reports = []
    for folder, seed in ((plain, DEFAULT_SEED), (seeded, SEED)):
        with open(os.path.join(folder, "packedBed.json")) as f:
            reports.append(json.load(f))
        with open(os.path.join(folder, "log.liggghts")) as f:
            fills = re.findall(r"^fix fill all insert/pack seed (\d+) ", f.read(), re.M)
        check(reports[-1].get("packingSeed") == seed and fills == [str(seed)],
              f"{folder}: packingSeed {reports[-1].get('packingSeed')}, insert/pack seeds {fills}; expected {seed}")
    a, b = reports
    check(a["particles"] == b["particles"] == COUNT, f"particles {a['particles']} and {b['particles']}, expected {COUNT}")
    speeds = [[h["maxSpeed"] for h in r["history"]] for r in reports]
    check(speeds[0] != speeds[1] and sha256(os.path.join(plain, "packedBed.restart"))
          != sha256(os.path.join(seeded, "packedBed.restart")),
          "the seeded packing settled as the default one did: the seed did not change where the spheres start")
    # the same bed all the same: its height within a few sphere layers' randomness (1.14 mm spheres)
    check(abs(a["bedHeight"] - b["bedHeight"]) < 1.14e-3, f"bed heights {a['bedHeight']} and {b['bedHeight']}")

    # 2. a reproduction from the seeded packing
    base = ["reproduce", case, "--np", "1"]
    run(*base, "--packing-seed", str(SEED), "--start-up", "0.01", "--coupled-end-time", "0.02", "--until", "coupled")
    top = os.path.join(work, "paper", f"seeded_bed-seed{SEED}")
    with open(os.path.join(top, "reproduce.json")) as f:
        ident = json.load(f)["identity"]
    check(ident.get("packingSeed") == SEED and ident["packedBed"]["sha256"] == sha256(os.path.join(seeded, "packedBed.restart")),
          f"the seeded reproduction's identity {ident.get('packingSeed')}, {ident['packedBed']}")
    check(not os.path.exists(os.path.join(work, "paper", "seeded_bed")), "the seeded reproduction went to paper/seeded_bed")
    # without --width, the case's own bed: 0.01 m and its 1,500 spheres (not widened to the paper's 0.15 m)
    check(ident["width"] == 0.01 and ident["caseParameters"]["particleCount"] == COUNT
          and not any(n.startswith("packedBed-seeded_bed-w") for n in os.listdir(work)),
          f"the reproduction's bed: width {ident['width']}, packings {sorted(os.listdir(work))}")
    r = run(*base, "--out", top, "--packing-seed", "15485863", "--until", "coupled", expect_ok=False)
    check(r.returncode != 0 and re.search(r"another set-up .*packingSeed", r.stderr),
          f"another seed in the seeded folder: exit {r.returncode}, {r.stderr[-400:]!r}")
    r = run(*base, "--out", top, "--until", "coupled")   # the bare command: the stored seed
    check("coupled: done" in r.stdout or "done to t = 0.02" in r.stdout, f"the bare command did not continue: {r.stdout[-400:]!r}")

    if errors:
        sys.exit(f"FAIL: {len(errors)} check(s) failed")
    print(f"OK: two packings of one bed (seeds {DEFAULT_SEED}, {SEED}), a reproduction from the seeded one")


if __name__ == "__main__":
    main()
