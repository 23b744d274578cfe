#!/usr/bin/python3
"""Which TFM wall condition is closest to the DEM, metric by metric, from a comparison's
compare.json (ligfoam-compare: each TFM source's difference from the DEM with its Welch interval,
docs/compare.md). The rule is fixed here, before the runs it judges:

- a scalar metric (bed surface, bubbles per frame, mean D_b, ...; not the solids height, which
  the solids' conservation makes the same in every run): each condition's distance from
  the DEM is |Δ|, known to lie in [d_lo, d_hi], the |·| of its Welch interval (d_lo = 0 when
  the interval holds 0). The condition of smallest |Δ| is **closest** when its d_hi is below every
  other condition's d_lo: the two intervals of distance do not overlap. Otherwise it **ties** with
  each condition whose distance interval overlaps its own. (The runs are independent, so the
  separate intervals are conservative against a paired test.) A condition whose interval holds 0
  is also said to be **within the DEM's interval**;
- a profile (hold-up, velocity at the profile height, D_b by height, rise velocity by D_b): the
  count of points where the difference from the DEM is resolved (its interval excludes 0), of
  those compared. Fewer is closer; equal counts tie; a profile compared at different point counts
  is not ranked;
- a metric that a condition lacks (no bubbles to measure, no interval) leaves that condition out
  of it; a metric with fewer than two conditions is not ranked.

usage: wall_ranking.py COMPARE_JSON   (prints the table as markdown)
"""
import json
import sys

SCALARS = [
    ("surfaceHeight_m", "bed surface", 100.0, "cm"),
    ("bubblesPerFrame", "bubbles per frame", 1.0, ""),
    ("bubbleAreaFraction", "bubble area fraction", 100.0, "%"),
    ("lowestBubbleHeight_m", "lowest bubble", 100.0, "cm"),
    ("meanBubbleDiameter_m", "mean D_b", 100.0, "cm"),
    ("meanRiseVelocity_m_per_s", "mean rise velocity", 100.0, "cm/s"),
]
PROFILES = [
    ("holdup", "hold-up profile"),
    ("profileVelocityY_m_per_s", "solids velocity at the profile height"),
    ("diameterByHeight_m", "D_b by height"),
    ("riseVelocityByDiameter_m_per_s", "rise velocity by D_b"),
]


def distance(w):
    """[d_lo, d_hi] of |Δ| from a Welch record {difference, lower, upper}."""
    lo, hi = w["lower"], w["upper"]
    if lo is None or hi is None:
        return None
    if lo <= 0.0 <= hi:
        return 0.0, max(-lo, hi)
    return min(abs(lo), abs(hi)), max(abs(lo), abs(hi))


def rank_scalar(records):
    """records: {condition: Welch record or None}. Returns (closest, ties, within) or None: the
    condition of smallest |Δ|, the others it cannot be told from, and those within the DEM's
    interval."""
    known = {c: (w, distance(w)) for c, w in records.items()
             if w is not None and w.get("degreesOfFreedom", 0) >= 1 and w.get("difference") is not None
             and distance(w) is not None}
    if len(known) < 2:
        return None
    best = min(known, key=lambda c: abs(known[c][0]["difference"]))
    hi = known[best][1][1]
    ties = sorted(c for c in known if c != best and known[c][1][0] <= hi)
    within = sorted(c for c in known if known[c][1][0] == 0.0)
    return best, ties, within


def rank_profile(records):
    """records: {condition: {compared, resolved} or None}. Returns (closest, ties) or None."""
    known = {c: r for c, r in records.items() if r is not None and r.get("compared", 0) > 0}
    if len(known) < 2 or len({r["compared"] for r in known.values()}) != 1:
        return None
    best = min(known, key=lambda c: known[c]["resolved"])
    ties = sorted(c for c in known if c != best and known[c]["resolved"] == known[best]["resolved"])
    return best, ties


def table(compare):
    """Rows (metric, each condition's figure, verdict) of a compare.json with intervals."""
    diffs = {d["source"]: d.get("intervals") for d in compare.get("differences", []) if d.get("source") != "DEM"}
    conditions = [c for c in diffs if diffs[c] is not None]
    rows = []
    for key, name, scale, unit in SCALARS:
        recs = {c: diffs[c].get(key) for c in conditions}
        figures = {c: (f"{scale * w['difference']:+.2f} [{scale * w['lower']:+.2f}, {scale * w['upper']:+.2f}] {unit}".strip()
                       if w and w.get("difference") is not None and w.get("lower") is not None else "n/a")
                   for c, w in recs.items()}
        rows.append((name + " (difference from the DEM)", figures, verdict(rank_scalar(recs))))
    for key, name in PROFILES:
        recs = {c: diffs[c].get(key) for c in conditions}
        figures = {c: (f"{r['resolved']} of {r['compared']} points differ" if r else "n/a") for c, r in recs.items()}
        rows.append((name, figures, verdict(rank_profile(recs))))
    return conditions, rows


def verdict(ranked):
    if ranked is None:
        return "not ranked"
    best, ties = ranked[0], ranked[1]
    text = f"{best}, tied with {', '.join(ties)}" if ties else f"{best} closest"
    if len(ranked) > 2 and ranked[2]:
        text += f"; within the DEM's interval: {', '.join(ranked[2])}"
    return text


def markdown(compare):
    conditions, rows = table(compare)
    if len(conditions) < 2:
        return ""
    lines = ["| metric | " + " | ".join(conditions) + " | closest to the DEM |",
             "|---|" + "---|" * len(conditions) + "---|"]
    for name, figures, v in rows:
        lines.append(f"| {name} | " + " | ".join(figures[c] for c in conditions) + f" | {v} |")
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        sys.stdout.write(markdown(json.load(f)) or "fewer than two TFM conditions with intervals\n")


if __name__ == "__main__":
    main()
