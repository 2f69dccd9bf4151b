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


def plot_sweep(args):
    """`plot.py sweep SWEEP_JSON --out DIR [--by KEY] [--svg]`: the paper's sequence-size figures,
    boxplots of MAPE and of the angular score by n (or another varied key, --by) over the rows
    of a `wavedir sweep` table (each row's mean over its seeds; one box per value, spread by the
    other hyperparameters). Writes DIR/sweep_by_<key>.png (or .svg) and prints the Markdown table
    of each box's median, quartiles and row count."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(args.sweep) as f:
        report = json.load(f)
    if report.get("command") != "sweep":
        raise SystemExit(f"plot.py sweep: {args.sweep} is not the report of `wavedir sweep`")
    key = args.by
    metrics = [("mape_pct", "MAPE (%)"), ("angular_score_deg", "angular score (deg)")]
    boxes = {}  # value of the key -> metric -> row means
    for row in report["results"]["table"]:
        if key not in row["params"]:
            raise SystemExit(f"plot.py sweep: the sweep does not vary {key} (varied: {', '.join(row['params'])})")
        values = boxes.setdefault(row["params"][key], {m: [] for m, _ in metrics})
        for m, _ in metrics:
            mean = row["metrics"].get(m, {}).get("mean")
            if mean is not None:
                values[m].append(mean)
    if not boxes:
        raise SystemExit(f"plot.py sweep: {args.sweep} has no rows")
    order = sorted(boxes, key=lambda v: (not isinstance(v, (int, float)), v if isinstance(v, (int, float)) else str(v)))
    label = "sequence size n" if key == "window.n" else key
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8), dpi=100)
    for ax, (m, title) in zip(axes, metrics):
        ax.boxplot([boxes[v][m] for v in order], labels=[str(v) for v in order])
        ax.set_xlabel(label)
        ax.set_ylabel(title)
        ax.set_title(f"{title} by {label}")
        ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, f"sweep_by_{key.split('.')[-1]}." + ("svg" if args.svg else "png"))
    fig.savefig(path)
    print(f"plot.py: wrote {path}", file=sys.stderr)
    print(f"| {label} | rows | MAPE median (%) | MAPE quartiles | angular score median (deg) | angular score quartiles |")
    print("|---|---:|---:|---|---:|---|")
    for v in order:
        cells = []
        for m, _ in metrics:
            x = boxes[v][m]
            if x:
                q1, med, q3 = np.percentile(x, [25, 50, 75])
                cells += [f"{med:.2f}", f"{q1:.2f} to {q3:.2f}"]
            else:
                cells += ["–", "–"]
        print(f"| {v} | {len(boxes[v][metrics[0][0]])} | " + " | ".join(cells) + " |")
    return 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("noise", help="angular score against the noise scale")
    p.add_argument("study")
    p.add_argument("--out", required=True)
    p.add_argument("--svg", action="store_true")
    p = sub.add_parser("sweep", help="boxplots of MAPE and angular score by n over a sweep's rows")
    p.add_argument("sweep", metavar="SWEEP_JSON")
    p.add_argument("--out", required=True)
    p.add_argument("--by", default="window.n", help="the varied key of the boxes (default window.n)")
    p.add_argument("--svg", action="store_true")
    p.set_defaults(func=plot_sweep)
    args = parser.parse_args(argv)
    with open(args.study) as f:
        study = json.load(f)
    if args.command == "noise":
        rows = plot_noise(study, args.out, args.svg)
        print_noise_table(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
