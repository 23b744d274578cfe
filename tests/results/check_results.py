#!/usr/bin/python3
"""Check committed reproductions (results/paper/<case>/, written by `ligfoam reproduce --export`).

For every folder with a reproduce.json under the given root:
  - the files are there: README.md, reproduce.json, the calibration's calibration.json, bins.csv,
    wallCalibration and figures 1 and 2, and, once reproduce.json says the comparison is done,
    its compare.json, report.md and figures 4-6;
  - the JSON parses with the keys the README and the TFM patch read; the PNGs are PNGs;
  - every commit the stages were run with is in this repository's history (a '-dirty' suffix
    says the tree had uncommitted changes then);
  - the figures block of README.md is the one its files give (frames, particles, A, B, wall
    times: launcher/ligfoam/reproduce_summary.py summary_block), and so is findings.md, the paper's findings next
    to ours (analysis/scripts/paper_findings.py), so the prose cannot claim other numbers;
  - no absolute paths in the text files, and at most 10 MB in all.
And results/paper/figure3, if there: its figures and figure3.json, and its findings.md the table
that analysis/scripts/figure3.py gives from the case folders beside it.

usage: check_results.py <results/paper> [--allow-empty]
Exit 1 with one line per problem. Needs only the Python standard library and git.
"""
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "launcher"))
from ligfoam import reproduce_summary  # noqa: E402  (launcher/ligfoam/reproduce_summary.py)

# by the stage that writes them; an export holds the stages its reproduce.json says are done
REQUIRED = {
    None: ("README.md", "reproduce.json"),
    "calibration": ("calibration/calibration.json", "calibration/bins.csv", "calibration/wallCalibration",
                    "calibration/figures/figure1_scatter.png", "calibration/figures/figure2_hwZ.png"),
    "compare": ("compare/compare.json", "compare/report.md", "compare/fig4_alpha_map.png",
                "compare/fig5_holdup_velocity.png", "compare/fig6_bubbles.png"),
}
FIGURE3 = ("figure3_AB.png", "figure2ab_hwZ.png", "figure3.json", "findings.md")
CALIBRATION_KEYS = ("A", "B", "standardErrorA", "standardErrorB", "zeroCrossingAlpha", "frames", "bins", "bootstrap")
ABSOLUTE = re.compile(r"(?<![\w.<])/(?:root|home|tmp|work|usr/local|var/tmp)/")
MAX_BYTES = 10 * 1024 * 1024


def in_history(commit):
    r = subprocess.run(["git", "-C", ROOT, "merge-base", "--is-ancestor", commit, "HEAD"], capture_output=True)
    return r.returncode == 0


def check_folder(path):
    problems = []
    if not os.path.isfile(os.path.join(path, "reproduce.json")):
        return ["missing reproduce.json"]
    with open(os.path.join(path, "reproduce.json")) as f:
        stages = json.load(f)["stages"]
    if "calibration" not in stages:
        return ["reproduce.json: no calibration (an export holds at least the calibration)"]
    for stage, names in REQUIRED.items():
        if stage is None or stage in stages:
            problems += [f"missing {n}" for n in names if not os.path.isfile(os.path.join(path, n))]
    if problems:
        return problems
    with open(os.path.join(path, "calibration", "calibration.json")) as f:
        cal = json.load(f)
    problems += [f"calibration.json: no '{k}'" for k in CALIBRATION_KEYS if k not in cal]
    if not cal.get("bootstrap", {}).get("done"):
        problems.append(f"calibration.json: the bootstrap did not run ({cal.get('bootstrap', {}).get('note')})")
    include = open(os.path.join(path, "calibration", "wallCalibration")).read()
    for key in ("A", "B", "Z"):
        if not re.search(rf"^{key}\s+\S+;", include, re.M):
            problems.append(f"wallCalibration: no '{key}' entry")
    if "compare" in stages:
        with open(os.path.join(path, "compare", "compare.json")) as f:
            labels = [s.get("label") for s in json.load(f).get("sources", [])]
        if labels != ["DEM", "TFM new BC", "TFM JJ"]:
            problems.append(f"compare.json: sources {labels}, expected DEM, TFM new BC, TFM JJ")
    for root, _, files in os.walk(path):
        for name in files:
            full = os.path.join(root, name)
            with open(full, "rb") as f:
                data = f.read()
            rel = os.path.relpath(full, path)
            if name.endswith(".png"):
                if not data.startswith(b"\x89PNG\r\n\x1a\n"):
                    problems.append(f"{rel}: not a PNG")
                continue
            for m in ABSOLUTE.finditer(data.decode(errors="replace")):
                problems.append(f"{rel}: absolute path {data[m.start():m.start() + 40].decode(errors='replace')!r}")
                break
    size = sum(os.path.getsize(os.path.join(r, n)) for r, _, fs in os.walk(path) for n in fs)
    if size > MAX_BYTES:
        problems.append(f"{size / 1e6:.1f} MB, more than {MAX_BYTES / 1e6:.0f} MB")
    codes = {seg["code"] for rec in stages.values() for seg in rec.get("segments", [])}
    codes |= {rec["code"] for rec in stages.values() if "code" in rec}
    for code in sorted(codes):
        commit = code.removesuffix("-dirty")
        if not re.fullmatch(r"[0-9a-f]{40}", commit) or not in_history(commit):
            problems.append(f"reproduce.json: code {code} is not a commit in this repository's history")
    if "compare" in stages:
        findings = reproduce_summary.paper_findings(ROOT)
        expected = findings.markdown(findings.findings(path))
        have = open(os.path.join(path, "findings.md"), encoding="utf-8").read() \
            if os.path.isfile(os.path.join(path, "findings.md")) else None
        if have != expected:
            problems.append("findings.md: missing, or not the table its files give "
                            "(analysis/scripts/paper_findings.py); export again")
    with open(os.path.join(path, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    expected = reproduce_summary.summary_block(path)
    if expected not in readme:
        have = readme[readme.find(reproduce_summary.BEGIN):readme.find(reproduce_summary.END) + len(reproduce_summary.END)] \
            if reproduce_summary.BEGIN in readme else "(no figures block)"
        diff = [line for line in expected.splitlines() if line not in have.splitlines()]
        problems.append("README.md: its figures block is not the one its files give; differing rows: "
                        + "; ".join(diff[:5]))
    return problems


def check_figure3(path):
    """results/paper/figure3: its files, and findings.md the table the case folders beside it give."""
    problems = [f"missing {n}" for n in FIGURE3 if not os.path.isfile(os.path.join(path, n))]
    if problems:
        return problems
    for name in FIGURE3:
        with open(os.path.join(path, name), "rb") as f:
            if name.endswith(".png") and not f.read(8) == b"\x89PNG\r\n\x1a\n":
                problems.append(f"{name}: not a PNG")
    figure3 = reproduce_summary.analysis_script(ROOT, "figure3")
    cases = figure3.load_cases(os.path.dirname(path))
    with open(os.path.join(path, "figure3.json")) as f:
        stored = sorted(json.load(f).get("cases", {}))
    if stored != sorted(cases):
        problems.append(f"figure3.json: cases {stored}, but the folders beside it hold {sorted(cases)}; export again")
    have = open(os.path.join(path, "findings.md"), encoding="utf-8").read()
    if have != figure3.findings_markdown(os.path.dirname(path)):
        problems.append("findings.md: not the table the case folders give (analysis/scripts/figure3.py); export again")
    return problems


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 1:
        sys.exit(__doc__)
    top = args[0]
    folders = sorted(os.path.join(top, d) for d in (os.listdir(top) if os.path.isdir(top) else [])
                     if os.path.isfile(os.path.join(top, d, "reproduce.json")))
    if not folders:
        print(f"check_results: no reproduction under {top}")
        sys.exit(0 if "--allow-empty" in sys.argv else 1)
    failed = 0
    if os.path.isdir(os.path.join(top, "figure3")):
        problems = check_figure3(os.path.join(top, "figure3"))
        for p in problems:
            print(f"{top}/figure3: {p}")
        failed += bool(problems)
        print(f"{top}/figure3: {'FAILED' if problems else 'ok'}")
    for folder in folders:
        problems = check_folder(folder)
        for p in problems:
            print(f"{folder}: {p}")
        failed += bool(problems)
        print(f"{folder}: {'FAILED' if problems else 'ok'}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
