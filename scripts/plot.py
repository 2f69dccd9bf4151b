#!/usr/bin/python3
"""Figures of wavedir's studies (Debian python3, python3-matplotlib and numpy only).

  plot.py noise STUDY.json --out DIR [--svg]
      Angular score against the sensor noise scale (mean +- std over seeds) for each setting of
      scripts/noise_study.sh, the constant predictor as a line; DIR/noise.png (or .svg). Prints
      the Markdown table of the same numbers.
"""
import argparse
import json
import os
import sys

import numpy as np


def noise_table(study):
    """Rows (setting, scale, mean, std, constant mean, shortcut mean, n) from the study's runs."""
    rows = []
    settings = sorted({r["setting"] for r in study["runs"]})
    for setting in settings:
        for scale in study["scales"]:
            runs = [r for r in study["runs"] if r["setting"] == setting and r["scale"] == scale]
            if not runs:
                continue
            score = np.array([r["angular_score_deg"] for r in runs])
            rows.append({
                "setting": setting, "scale": scale, "mean": score.mean(), "std": score.std(ddof=1) if len(runs) > 1 else 0.0,
                "constant": np.mean([r["constant_deg"] for r in runs]),
                "shortcut": np.mean([r["heading_shortcut_deg"] for r in runs]), "n": len(runs)})
    return rows


def print_noise_table(rows):
    print("| setting | noise scale | LSTM angular score (deg), mean +- std | constant (deg) | heading shortcut (deg) | useful (< constant / 2) | seeds |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        useful = "yes" if r["mean"] < 0.5 * r["constant"] else "no"
        print(f"| {r['setting']} | {r['scale']:g} | {r['mean']:.2f} +- {r['std']:.2f} | {r['constant']:.2f} | "
              f"{r['shortcut']:.2f} | {useful} | {r['n']} |")


def plot_noise(study, out_dir, svg):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = noise_table(study)
    fig, ax = plt.subplots(figsize=(6.0, 3.8), dpi=100)
    for setting in sorted({r["setting"] for r in rows}):
        rs = [r for r in rows if r["setting"] == setting]
        x = [r["scale"] for r in rs]
        ax.errorbar(x, [r["mean"] for r in rs], yerr=[r["std"] for r in rs], marker="o", capsize=3, label=f"LSTM, {setting}")
    const = np.mean([r["constant"] for r in rows])
    ax.axhline(const, color="grey", linestyle="--", label=f"constant predictor ({const:.0f} deg)")
    ax.axhline(const / 2, color="grey", linestyle=":", label="half the constant predictor")
    ax.set_xlabel(f"sensor noise scale (x {study.get('preset', 'default')})")
    ax.set_ylabel("angular score (deg)")
    # Scales span 0 to tens: linear near 0, logarithmic above 1.
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlim(-0.1, max(study["scales"]) * 1.3)
    ax.set_xticks(study["scales"])
    ax.set_xticklabels([f"{x:g}" for x in study["scales"]])
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "noise." + ("svg" if svg else "png"))
    fig.savefig(path)
    print(f"plot.py: wrote {path}", file=sys.stderr)
    return rows


def plot_sea(args):
    """The sea evaluation's figure: each estimate's absolute direction over time against the truth.

    args.study is a manifest JSON written by scripts/sea_eval.sh: {"truth_deg": 335,
    "lines": [{"label", "csv", "time", "dir", "points": bool, "offset_s" or "offsets_s" (one per log
    a CSV concatenates), "lw", "alpha"}], "constants": [{"label", "deg"}]};
    each CSV's rows with an empty `dir` cell (a flagged spectral window) are left out. Writes
    DIR/sea.png (or .svg)."""
    import csv

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(args.study) as f:
        manifest = json.load(f)
    base = os.path.dirname(os.path.abspath(args.study))
    truth = manifest["truth_deg"]

    def unwrap_near_truth(d):  # plotted within +-180 of the truth, so 355 and 5 stay together
        return truth + ((np.asarray(d) - truth + 180.0) % 360.0 - 180.0)

    fig, ax = plt.subplots(figsize=(11, 4.5))
    for line in manifest.get("lines", []):
        path = line["csv"] if os.path.isabs(line["csv"]) else os.path.join(base, line["csv"])
        # Logs concatenated in one CSV restart their time: the k-th log is shifted by offsets_s[k].
        offsets = line.get("offsets_s", [line.get("offset_s", 0.0)])
        times, dirs, log, last = [], [], 0, None
        with open(path) as f:
            for row in csv.DictReader(f):
                t_row = float(row[line["time"]])
                if last is not None and t_row < last:
                    log += 1
                last = t_row
                if row.get(line["dir"], "") in ("", "nan"):
                    continue
                times.append(t_row + offsets[min(log, len(offsets) - 1)])
                dirs.append(float(row[line["dir"]]))
        if not times:
            continue
        t = np.asarray(times)
        order = np.argsort(t)
        t, d = t[order], unwrap_near_truth(np.asarray(dirs)[order])
        if line.get("points"):
            ax.plot(t / 60.0, d, "o", ms=3, label=line["label"])
        else:
            d = np.where(np.abs(np.diff(d, prepend=d[0])) > 90.0, np.nan, d)  # no vertical strokes across a wrap
            ax.plot(t / 60.0, d, lw=line.get("lw", 0.8), alpha=line.get("alpha", 1.0), label=line["label"])
    for constant in manifest.get("constants", []):
        ax.axhline(unwrap_near_truth(constant["deg"]), ls=":", lw=1.2, color="grey")
        ax.annotate(constant["label"], (0.005, unwrap_near_truth(constant["deg"])), xycoords=("axes fraction", "data"),
                    fontsize=8, va="bottom", color="grey")
    ax.axhline(truth, color="k", lw=1.5, label=f"truth {truth:g} deg")
    ax.set_xlabel("time (min)")
    ax.set_ylabel("wave direction from (deg, clockwise from north)")
    ax.set_ylim(truth - 180, truth + 180)
    ax.legend(fontsize=8, loc="lower right", ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "sea." + ("svg" if args.svg else "png"))
    fig.savefig(path, dpi=130)
    print(f"plot.py: wrote {path}", file=sys.stderr)
    return 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("noise", help="angular score against the noise scale")
    p.add_argument("study")
    p.add_argument("--out", required=True)
    p.add_argument("--svg", action="store_true")
    p = sub.add_parser("sea", help="the sea evaluation: direction over time of each estimate against the truth")
    p.add_argument("study", help="manifest JSON written by scripts/sea_eval.sh")
    p.add_argument("--out", required=True)
    p.add_argument("--svg", action="store_true")
    p.set_defaults(func=plot_sea)
    args = parser.parse_args(argv)
    if args.command == "sea":
        return plot_sea(args)
    with open(args.study) as f:
        study = json.load(f)
    if args.command == "noise":
        rows = plot_noise(study, args.out, args.svg)
        print_noise_table(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
