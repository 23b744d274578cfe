#!/usr/bin/python3
"""A bidisperse packed bed from ligfoam-pack-bed: 1.14 and 2.28 mm glass, half the mass each
(eight small spheres to one large), in a 0.01 x 0.2 x 0.01 m column.

usage: bidisperse_packing.py --pack-bed EXE --work DIR

Checks, from packedBed.json:
  - the count of each class within 4 binomial standard deviations of N times its number
    fraction (8/9 and 1/9: mass fraction / d^3, normalised);
  - the classes' solids-fraction profiles sum to the bed's, cell by cell (1e-12: the same sphere
    volumes, summed in another grouping), and the profile holds the spheres' volume,
    sum_k N_k pi d_k^3 / 6, to 1e-6 relative: the sphere-slab volumes are exact, but the
    bottom layer presses into the floor by about its load over k_n (~1.5 um), and those caps
    (~4e-15 m^3 for each of the ~80 floor spheres) lie below y = 0, outside the profile:
    measured 1.3e-7;
Reports (not checked: they are what the packing gives) the bulk solids fraction and the large
spheres' share of the solids in 5 mm bands along the height: the composition by height.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

CLASSES = ((1.14e-3, 0.5), (2.28e-3, 0.5))
COUNT, WIDTH, THICKNESS = 1740, 0.01, 0.01


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pack-bed", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    out = os.path.join(a.work, "packedBed")
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    cmd = [a.pack_bed, "-o", out, "--particles", str(COUNT), "--width", str(WIDTH)]
    for k, (d, w) in enumerate(CLASSES, start=1):
        cmd += ["--dem", f"sizeClass{k}Diameter={d!r}", "--dem", f"sizeClass{k}MassFraction={w!r}"]
    with open(os.path.join(a.work, "log.pack"), "w") as log:
        if subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode != 0:
            sys.exit(f"FAIL: {' '.join(cmd)}: see {a.work}/log.pack")
    with open(os.path.join(out, "packedBed.json")) as f:
        bed = json.load(f)
    ok = True
    weights = [w / d ** 3 for d, w in CLASSES]
    fractions = [x / sum(weights) for x in weights]
    classes = bed.get("sizeClasses", [])
    if len(classes) != len(CLASSES):
        sys.exit(f"FAIL: packedBed.json has {len(classes)} size classes, expected {len(CLASSES)}")
    for (d, _), n, c in zip(CLASSES, fractions, classes):
        expected, sigma = COUNT * n, math.sqrt(COUNT * n * (1 - n))
        good = abs(c["particles"] - expected) <= 4 * sigma
        ok &= good
        print(f"{'PASS' if good else 'FAIL'} class d = {d * 1e3:g} mm: {c['particles']} spheres, expected "
              f"{expected:.1f} +- {4 * sigma:.1f} (4 binomial sigma)")
    total = bed["solidsFractionProfile"]["values"]
    dy = bed["solidsFractionProfile"]["slabHeight"]
    summed = [sum(c["solidsFractionProfile"][s] for c in classes) for s in range(len(total))]
    worst = max(abs(x - y) for x, y in zip(summed, total))
    good = worst <= 1e-12
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} the classes' profiles sum to the bed's: worst difference {worst:.2e} (limit 1e-12)")
    volume = sum(total) * dy * WIDTH * THICKNESS
    spheres = sum(c["particles"] * math.pi * d ** 3 / 6 for (d, _), c in zip(CLASSES, classes))
    good = abs(volume / spheres - 1) <= 1e-6
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} the profile holds the spheres' volume: {volume:.9e} against {spheres:.9e} m^3 "
          f"({volume / spheres - 1:+.2e}; limit 1e-6 relative, the caps below the floor)")
    print(f"bulk solids fraction {bed['bulkSolidsFraction']:.4f} over y = {bed['bulkRegion'][0]:.4f} .. "
          f"{bed['bulkRegion'][1]:.4f} m; bed height {bed['bedHeight']:.4f} m")
    band = round(0.005 / dy)
    rows = []
    for s in range(0, len(total), band):
        solids = sum(total[s:s + band])
        if solids < 0.05 * band:
            break
        large = sum(classes[1]["solidsFractionProfile"][s:s + band])
        rows.append(f"{s * dy * 1e3:.0f}-{(s + band) * dy * 1e3:.0f} mm: alpha_s {solids / band:.3f}, "
                    f"large {large / solids:.3f}")
    print("composition by height (share of the solids in the 2.28 mm class, mass fraction 0.5):\n  "
          + "\n  ".join(rows))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
