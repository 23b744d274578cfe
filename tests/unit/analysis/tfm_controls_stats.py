#!/usr/bin/python3
"""The statistics of tests/validation/tfm_controls.py against known answers:

- its Student t quantiles against the tables (t_0.975 at 1, 4, 9, 30 degrees of freedom and the
  normal limit; t_0.95 at 4), to 1e-4;
- its Welch check on batch means drawn from normal distributions: with equal means it says
  "within" in 95 % of 4000 trials (binomial SD 0.34 %, so the band 93.5-96.5 % is over 4 SDs
  wide), and with a true difference of 4 standard errors it says "outside" in at least 90 %
  (Welch's power there is about 97 % at 10 batches a run; 90 % leaves room for the t tails).

usage: tfm_controls_stats.py <source root>
"""
import os
import random
import sys


def main():
    sys.path.insert(0, os.path.join(sys.argv[1], "tests", "validation"))
    import tfm_controls as tc

    errors = []
    table = {(0.975, 1): 12.7062, (0.975, 4): 2.7764, (0.975, 9): 2.2622, (0.975, 30): 2.0423,
             (0.975, 100000): 1.9600, (0.95, 4): 2.1318}
    for (p, df), want in table.items():
        got = tc.t_quantile(p, df)
        if abs(got - want) > 1e-4:
            errors.append(f"t_quantile({p}, {df}) = {got:.5f}, the table's {want}")

    rng = random.Random(12)
    k, sd, trials = 10, 1.0, 4000
    se_difference = (2 * sd * sd / k) ** 0.5
    for shift, want in ((0.0, "size"), (4.0 * se_difference, "power")):
        inside = 0
        for _ in range(trials):
            ref = [rng.gauss(0.0, sd) for _ in range(k)]
            cand = [rng.gauss(shift, sd) for _ in range(k)]
            inside += tc.within(ref, cand, 0.95)[2]
        share = inside / trials
        print(f"true difference {shift:.3f} ({shift / se_difference:.0f} SE): within in {share:.1%} of {trials}")
        if want == "size" and not 0.935 <= share <= 0.965:
            errors.append(f"equal means: within in {share:.1%}, not 95 % +- 1.5 %")
        if want == "power" and not share <= 0.10:
            errors.append(f"a 4 SE difference: within in {share:.1%}, more than 10 %")
    if errors:
        sys.exit("FAIL: " + "; ".join(errors))
    print("PASS: the t quantiles match the tables; the Welch check holds its size and has its power")


if __name__ == "__main__":
    main()
