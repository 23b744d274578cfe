"""The figures block of an exported reproduction's README, from its files alone, and the analysis
scripts it reads them with (tests/results/check_results.py recomputes the block)."""
import importlib.util
import json
import os

from .paths import ROOT
from .reproduce_files import hms
from .walls import DEFAULT, walls


def analysis_script(root, name):
    """analysis/scripts/<name>.py as a module."""
    spec = importlib.util.spec_from_file_location(name, os.path.join(root, "analysis", "scripts", name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def compare_json(root):
    """analysis/scripts/compare_json.py: compare.json of this version or an earlier one."""
    return analysis_script(root, "compare_json")


def paper_findings(root):
    """analysis/scripts/paper_findings.py: the rules that decide each finding."""
    return analysis_script(root, "paper_findings")


# ---- the figures of an exported reproduction, from its files alone ----------------------------
# The README of an export holds them between these markers; `--export` rewrites that block (the
# text around it is the reader's) and tests/results/check_results.py recomputes it.
BEGIN = "<!-- figures: written by ligfoam reproduce --export from the files beside it -->"
END = "<!-- end of figures -->"


def stage_time(rec):
    """(simulated s, wall s, the solver's CPU s) of a stage's segments; an interrupted one counts
    to the checkpoint the next one resumed from."""
    segs = rec.get("segments", [])
    return (sum(s["to"] - s["from"] for s in segs), sum(s["wallSeconds"] for s in segs),
            sum(s.get("solverCpuSeconds", 0.0) for s in segs))


def case_summary(case):
    """The case's parameters that tell the cases apart, e.g. 'U/U_mf 2, U 1.24 m/s, e 0.9, ...'."""
    shown = (("U_over_Umf", "U/U_mf", ""), ("superficialVelocity", "U", " m/s"), ("restitution", "e", ""),
             ("wallRestitution", "e_w", ""), ("frictionAngleDeg", "friction angle", "°"),
             ("wallFrictionAngleDeg", "wall friction angle", "°"), ("timeStep", "DEM step", " s"),
             ("particleDiameter", "d_p", " m"), ("particleDensity", "ρ_s", " kg/m³"))
    return ", ".join(f"{label} {case[k]:g}{unit}" for k, label, unit in shown if case.get(k) is not None)


def summary_block(dest):
    """The figures block of an export; stages not done yet say so (an export may be taken after
    the calibration, while the TFM reruns still run)."""
    def load(*parts):
        path = os.path.join(dest, *parts)
        if not os.path.isfile(path):
            return None
        with open(path) as f:
            return json.load(f)

    compare_path = os.path.join(dest, "compare", "compare.json")
    st, cal = load("reproduce.json"), load("calibration", "calibration.json")
    cmp_ = compare_json(ROOT).load(compare_path) if os.path.isfile(compare_path) else None
    ident, plan, stages = st["identity"], st["plan"], st["stages"]
    packed = ident["packedBed"].get("report") or {}
    rows = [("case", f"{ident['case']} ({case_summary(ident['caseParameters'])})"),
            ("bed", f"{ident['width']:g} m wide, {packed.get('particles', '?')} particles, packed bed "
                    f"{packed.get('bedHeight', float('nan')):.4f} m high"
                    + (f" (packing seed {ident['packingSeed']})" if ident.get("packingSeed") else "")
                    + f"; coupled run on {ident['np']} rank(s)"),
            ("plan", f"DEM start-up {plan['startUp']:g} s, coupled run to {plan['coupledEndTime']:g} s; TFM runs to "
                     f"{plan['tfmEndTime']:g} s, the first {plan['tfmDiscard']:g} s left out")]
    for name, label in [("coupled", "coupled CFD-DEM")] + [(w.stage, w.title) for w in walls(plan.get("walls"))]:
        rec = stages.get(name, {})
        sim, wall, cpu = stage_time(rec)
        reached = f"t = 0 .. {rec['completedTo']:g} s" if "completedTo" in rec else \
            f"not finished: t = 0 .. {max((s['to'] for s in rec.get('segments', [])), default=0):g} s so far"
        rows.append((label, f"{reached} in {len(rec.get('segments', []))} segment(s): {hms(wall)} wall, "
                            f"{wall / sim:.0f} wall s per simulated s ({cpu / sim:.0f} solver CPU s)"
                     if sim > 0 else "not run yet"))
    for name in ("calibration", "compare"):
        rows.append((name, f"{stages[name]['wallSeconds']:.0f} s wall" if name in stages else "not run yet"))
    if cal is not None:
        boot = cal["bootstrap"]
        rows.append(("particle frames in the calibration window", f"{cal['frames']}"))
        rows.append(("calibration window", f"t = {plan['startUp']:g} .. {stages['calibration']['inputs']['coupledTo']:g} s"))
        interval = (lambda k: f" [{boot[k][0]:.4g}, {boot[k][1]:.4g}]") if boot.get("done") else (lambda k: "")
        rows.append(("A", f"{cal['A']:.4g} ± {cal['standardErrorA']:.2g}{interval('A')}"))
        rows.append(("B", f"{cal['B']:.4g} ± {cal['standardErrorB']:.2g}{interval('B')}"))
        zero = cal.get("zeroCrossingAlpha")
        rows.append(("α₀ = exp(−B/A)", (f"{zero:.4g}" if zero is not None else "none") + interval("zeroCrossingAlpha")))
        rows.append(("bootstrap", f"{boot['resamples']} resamples of {boot['blockFrames']}-frame blocks"
                     if boot.get("done") else boot.get("note", "not done")))
        sweep = boot.get("blockLengthSweep") or []
        if sweep:
            # the spread levels off once blocks outlast the frames' correlation
            rows.append(("bootstrap SE of A (B) against the block length",
                         ", ".join(f"{b['blockFrames']} frames: {b['standardErrorA']:.3g} ({b['standardErrorB']:.3g})"
                                   for b in sweep)))
        batch = cal.get("batchMeans") or {}   # absent in calibrations made before batch means
        if batch.get("done"):
            rows.append((f"batch means ({len(batch['batches'])} batches of {batch['batchFrames']} frames, "
                         f"t({batch['degreesOfFreedom']}) interval)",
                         f"A {batch['meanA']:.4g} [{batch['A'][0]:.4g}, {batch['A'][1]:.4g}], "
                         f"B {batch['meanB']:.4g} [{batch['B'][0]:.4g}, {batch['B'][1]:.4g}]; per batch A "
                         + ", ".join(f"{b['A']:.3g}" for b in batch["batches"])))
        elif batch:
            rows.append(("batch means", batch.get("note", "not done")))
    for estimator in ("paper", "noise-corrected"):   # the same frames with the other estimator
        other = load(f"calibration-{estimator}", "calibration.json")
        if other is not None:
            zero = other.get("zeroCrossingAlpha")
            rows.append((f"A, B with the {estimator} estimator",
                         f"A {other['A']:.4g} ± {other['standardErrorA']:.2g}, B {other['B']:.4g} ± "
                         f"{other['standardErrorB']:.2g}, α₀ " + (f"{zero:.4g}" if zero is not None else "none")
                         + f" ([calibration-{estimator}](calibration-{estimator}/calibration.json))"))
    for source in (cmp_ or {}).get("sources", []):
        used, bubbles = source["fieldWindowUsed"], source["bubbleWindowUsed"]
        text = f"{used['frames']} (t = {used['first_s']:.2f} .. {used['last_s']:.2f} s)"
        if (bubbles["first_s"], bubbles["last_s"]) != (used["first_s"], used["last_s"]):
            text += f"; bubbles {bubbles['frames']} (t = {bubbles['first_s']:.2f} .. {bubbles['last_s']:.2f} s)"
        rows.append((f"{source['label']} frames compared", text))
    parts = st.get("compareSums", {})
    if parts:   # the comparison's parts summed so far (compare-sums/), a run in progress included
        rows.append(("comparison summed so far", "; ".join(
            f"{label} t = {min(p['from'] for p in ps):g} .. {max(p['to'] for p in ps):g} s in {len(ps)} part(s)"
            for label, ps in sorted(parts.items()) if ps)))
    codes = sorted({seg["code"] for rec in stages.values() for seg in rec.get("segments", [])}
                   | {rec["code"] for rec in stages.values() if "code" in rec})
    rows.append(("code", ", ".join(codes)))
    command = (f"ligfoam reproduce {ident['case']} --np {ident['np']}"
               + (f" --width {ident['width']:g}" if ident["width"] != ident["caseParameters"]["box"][0] else "")
               + (f" --packing-seed {ident['packingSeed']}" if ident.get("packingSeed") else "")
               + f" --start-up {plan['startUp']:g} --coupled-end-time {plan['coupledEndTime']:g}"
               + f" --tfm-discard {plan['tfmDiscard']:g} --tfm-end-time {plan['tfmEndTime']:g}"
               + (f" --block-frames {plan['blockFrames']}" if plan.get("blockFrames") else "")
               + (f" --walls {','.join(plan['walls'])}" if tuple(plan.get("walls", DEFAULT)) != DEFAULT else ""))
    figures = [f for f in ("calibration/figures/figure1_scatter.png", "calibration/figures/figure2_hwZ.png",
                           "compare/fig4_alpha_map.png", "compare/fig5_holdup_velocity.png", "compare/fig6_bubbles.png")
               if os.path.isfile(os.path.join(dest, f))]
    lines = [BEGIN, "", "Made, and continued after each stop, by", "", f"    {command}", "",
             "| quantity | value |", "|---|---|"] + [f"| {k} | {v} |" for k, v in rows]
    if figures:
        lines += ["", "Figures: " + ", ".join(f"[{os.path.basename(f)}]({f})" for f in figures)
                  + (". The paper's findings next to ours: [findings.md](findings.md)."
                     if os.path.isfile(os.path.join(dest, "findings.md")) else ".")]
    ranking = analysis_script(ROOT, "wall_ranking").markdown(cmp_) if cmp_ else ""
    if ranking:   # two or more wall conditions compared with intervals
        lines += ["", "Which wall condition is closest to the DEM, metric by metric (the rule: "
                  "analysis/scripts/wall_ranking.py, fixed before these runs):", "", ranking.rstrip("\n")]
    lines += ["", END]
    return "\n".join(lines)


def write_summary(dest, case_name):
    readme = os.path.join(dest, "README.md")
    block = summary_block(dest)
    if os.path.isfile(readme):
        with open(readme, encoding="utf-8") as f:
            text = f.read()
        if BEGIN in text and END in text:
            text = text[:text.index(BEGIN)] + block + text[text.index(END) + len(END):]
        else:
            text = text.rstrip("\n") + "\n\n" + block + "\n"
    else:
        text = f"# {case_name}: the paper's reproduction\n\n{block}\n"
    with open(readme, "w", encoding="utf-8") as f:
        f.write(text)
