#!/usr/bin/env python3
"""Checks the paper's four Table II observations on a `wavedir sweep` report of its grid.

    scripts/sweep_observations.py SWEEP.json [--metric mape_pct|angular_score_deg|...]

The paper (section "Hyperparameters tuning") reads its Table II as: n = 10 and n = 30 ahead of
n = 20; 20 hidden units best; one layer not worse than five; lr 0.001 ahead of 0.0001 except at
100 hidden units. Each is tested here with paired comparisons: two rows of the table that differ
only in the key under test, the other three keys equal, so the other hyperparameters cancel.
Prints a Markdown table (observation, the evidence, holds: yes, no, or tied when H 20 shares
the most wins) and, per key, the median of
the metric over the rows with each value. Lower is better for every metric the sweep reports.
Needs only Python's standard library.
"""
import argparse
import json
import statistics
import sys

N, HIDDEN, LAYERS, LR = "window.n", "train.model.hidden", "train.model.layers", "train.lr"
KEYS = (N, HIDDEN, LAYERS, LR)


def load_rows(path, metric):
    with open(path, encoding="utf-8") as f:
        report = json.load(f)
    if report.get("command") != "sweep":
        sys.exit(f"sweep_observations.py: {path} is not the report of `wavedir sweep`")
    rows = {}
    for row in report["results"]["table"]:
        params = row["params"]
        missing = [k for k in KEYS if k not in params]
        if missing:
            sys.exit(f"sweep_observations.py: {path} does not vary {', '.join(missing)}: not the paper's grid")
        value = row["metrics"].get(metric, {}).get("mean")
        if value is not None:
            rows[tuple(params[k] for k in KEYS)] = value
    if not rows:
        sys.exit(f"sweep_observations.py: {path} has no rows with metric {metric}")
    return rows


def pairs(rows, key, a, b, where=lambda cfg: True):
    """Paired values (metric at key=a, metric at key=b) over configurations equal elsewhere."""
    i = KEYS.index(key)
    out = []
    for cfg, value in rows.items():
        if cfg[i] != a or not where(dict(zip(KEYS, cfg))):
            continue
        other = cfg[:i] + (b,) + cfg[i + 1:]
        if other in rows:
            out.append((value, rows[other]))
    return out


def wins(pair_list):
    """How many pairs the first value wins (strictly lower), and of how many."""
    return sum(1 for x, y in pair_list if x < y), len(pair_list)


def best_counts(rows, key):
    """For every combination of the other keys, which value of key scores lowest."""
    i = KEYS.index(key)
    groups = {}
    for cfg, value in rows.items():
        groups.setdefault(cfg[:i] + cfg[i + 1:], []).append((value, cfg[i]))
    counts = {}
    for members in groups.values():
        if len(members) > 1:
            winner = min(members)[1]
            counts[winner] = counts.get(winner, 0) + 1
    return counts, sum(1 for m in groups.values() if len(m) > 1)


def medians(rows, key):
    i = KEYS.index(key)
    by = {}
    for cfg, value in rows.items():
        by.setdefault(cfg[i], []).append(value)
    return {v: statistics.median(x) for v, x in sorted(by.items())}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("sweep")
    p.add_argument("--metric", default="mape_pct")
    args = p.parse_args()
    rows = load_rows(args.sweep, args.metric)
    m = args.metric
    lines = []

    w10, t10 = wins(pairs(rows, N, 10, 20))
    w30, t30 = wins(pairs(rows, N, 30, 20))
    lines.append(("n = 10 and n = 30 ahead of n = 20",
                  f"n 10 beats n 20 in {w10} of {t10} pairs, n 30 beats n 20 in {w30} of {t30}",
                  w10 * 2 > t10 and w30 * 2 > t30))

    counts, groups = best_counts(rows, HIDDEN)
    spread = ", ".join(f"H {h}: {c}" for h, c in sorted(counts.items()))
    top = max(counts.values())
    leaders = [h for h, c in counts.items() if c == top]
    lines.append(("20 hidden units best", f"lowest {m} among H 10/20/100 in {groups} groups: {spread}",
                  "tied" if 20 in leaders and len(leaders) > 1 else 20 in leaders))

    w1, t1 = wins(pairs(rows, LAYERS, 1, 5))
    not_worse = sum(1 for x, y in pairs(rows, LAYERS, 1, 5) if x <= y)
    lines.append(("1 layer not worse than 5", f"1 layer at or below 5 layers in {not_worse} of {t1} pairs "
                  f"(strictly below in {w1})", not_worse * 2 >= t1))

    small = pairs(rows, LR, 0.001, 0.0001, where=lambda c: c[HIDDEN] != 100)
    large = pairs(rows, LR, 0.001, 0.0001, where=lambda c: c[HIDDEN] == 100)
    ws, ts = wins(small)
    wl, tl = wins(large)
    lines.append(("lr 0.001 ahead of 0.0001 except at H 100",
                  f"0.001 wins {ws} of {ts} pairs at H 10/20 and {wl} of {tl} at H 100",
                  ws * 2 > ts and wl * 2 <= tl))

    print(f"Paired comparisons on {m} (each pair differs only in the key under test; lower is better):")
    print()
    print("| paper's observation | evidence | holds |")
    print("|---|---|---|")
    for text, evidence, holds in lines:
        verdict = holds if isinstance(holds, str) else ("yes" if holds else "no")
        print(f"| {text} | {evidence} | {verdict} |")
    print()
    for key in KEYS:
        med = ", ".join(f"{v}: {x:.3g}" for v, x in medians(rows, key).items())
        print(f"- median {m} by {key}: {med}")


if __name__ == "__main__":
    main()
