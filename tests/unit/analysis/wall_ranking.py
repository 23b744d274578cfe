#!/usr/bin/python3
"""analysis/scripts/wall_ranking.py's rule on made-up differences from the DEM, each with a Welch
interval as ligfoam-compare writes it: a condition is closest only when its interval of distance
lies below every other's; overlapping ones tie; an interval that holds 0 is within the DEM's; a
condition without the metric is left out; profiles rank by resolved points.

usage: wall_ranking.py <source dir>
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "support"))
from checks import Checks  # noqa: E402  (tests/support)

check = Checks()


def welch(d, half_width):
    return {"difference": d, "lower": d - half_width, "upper": d + half_width, "degreesOfFreedom": 20,
            "resolved": abs(d) > half_width}


def main():
    sys.path.insert(0, os.path.join(sys.argv[1], "analysis", "scripts"))
    import wall_ranking as w

    # distances: an interval across 0 is [0, max]; a negative one is folded
    lo, hi = w.distance(welch(-0.3, 0.1))
    check(abs(lo - 0.2) < 1e-12 and abs(hi - 0.4) < 1e-12, f"distance of -0.3 +- 0.1: {(lo, hi)}")
    lo, hi = w.distance(welch(0.05, 0.1))
    check(lo == 0.0 and abs(hi - 0.15) < 1e-12, f"distance of 0.05 +- 0.1: {(lo, hi)}")

    # apart: A's distance [0.0, 0.15] is below B's [0.4, 0.6] and C's [0.7, 0.9]
    r = w.rank_scalar({"A": welch(0.05, 0.1), "B": welch(-0.5, 0.1), "C": welch(0.8, 0.1)})
    check(r == ("A", [], ["A"]), f"separated: {r}")
    # overlapping: A [0.1, 0.3] and B [0.2, 0.6] tie; C [0.9, 1.1] does not
    r = w.rank_scalar({"A": welch(0.2, 0.1), "B": welch(-0.4, 0.2), "C": welch(1.0, 0.1)})
    check(r == ("A", ["B"], []), f"overlapping: {r}")
    # the smaller |difference| is closest even when it is negative and the other positive
    r = w.rank_scalar({"A": welch(0.5, 0.05), "B": welch(-0.2, 0.05)})
    check(r == ("B", [], []), f"signs: {r}")
    # a condition without the metric (no bubbles: no difference) is left out; one alone is not ranked
    r = w.rank_scalar({"A": welch(0.5, 0.05), "B": None, "C": {"difference": None, "lower": None, "upper": None,
                                                                "degreesOfFreedom": 0}})
    check(r is None, f"one condition with the metric: {r}")
    r = w.rank_scalar({"A": welch(0.5, 0.05), "B": welch(0.1, 0.05), "C": None})
    check(r == ("B", [], []), f"two of three: {r}")
    # no degrees of freedom (one batch): no interval, left out
    no_df = dict(welch(0.01, 0.1), degreesOfFreedom=0)
    r = w.rank_scalar({"A": welch(0.5, 0.05), "B": welch(0.3, 0.05), "C": no_df})
    check(r == ("B", [], []), f"without degrees of freedom: {r}")

    # profiles: fewer resolved points is closer; equal counts tie; different point counts: not ranked
    r = w.rank_profile({"A": {"compared": 45, "resolved": 10}, "B": {"compared": 45, "resolved": 30}})
    check(r == ("A", []), f"profile: {r}")
    r = w.rank_profile({"A": {"compared": 45, "resolved": 10}, "B": {"compared": 45, "resolved": 10},
                        "C": {"compared": 45, "resolved": 11}})
    check(r == ("A", ["B"]), f"profile tie: {r}")
    r = w.rank_profile({"A": {"compared": 45, "resolved": 10}, "B": {"compared": 40, "resolved": 12}})
    check(r is None, f"profiles of different point counts: {r}")

    # the table of a compare.json: one row per metric, the verdict from the rule
    intervals = {k: welch(0.0, 0.0) for k, *_ in w.SCALARS}
    compare = {"differences": [
        {"source": "TFM new BC", "reference": "DEM",
         "intervals": {**intervals, "surfaceHeight_m": welch(0.004, 0.002), "holdup": {"compared": 45, "resolved": 5}}},
        {"source": "TFM JJ", "reference": "DEM",
         "intervals": {**intervals, "surfaceHeight_m": welch(-0.02, 0.003), "holdup": {"compared": 45, "resolved": 20}}}]}
    conditions, rows = w.table(compare)
    check(conditions == ["TFM new BC", "TFM JJ"], f"conditions {conditions}")
    by_name = {name: v for name, _, v in rows}
    check(by_name["bed surface (difference from the DEM)"] == "TFM new BC closest", f"surface: {by_name}")
    check(by_name["hold-up profile"] == "TFM new BC closest", f"hold-up: {by_name}")
    check(by_name["D_b by height"] == "not ranked", f"D_b by height without records: {by_name}")
    text = w.markdown(compare)
    check(text.startswith("| metric | TFM new BC | TFM JJ | closest to the DEM |") and "+0.40 [+0.20, +0.60] cm" in text,
          f"markdown:\n{text}")
    check(w.markdown({"differences": compare["differences"][:1]}) == "", "a table of one condition")
    check.finish("wall_ranking")


if __name__ == "__main__":
    main()
