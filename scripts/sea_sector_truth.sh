#!/usr/bin/env bash
# Where the per-sector bias of docs/generalization.md comes from: eval.fuse (docs/metrics.md
# "Fused estimate") on each test log of the generalization study alone, so that every window's
# log is known, then the mean signed error per relative sector of the spectral, fused and learned
# estimates against each of the simulator's three truths (wave_dir_deg: the dominant system;
# wave_dir_mean_deg: the energy-weighted mean; wave_dir_peak_deg: the peak's system;
# docs/simulator.md), over all logs and split by sea: one system, a swell within 45 deg of the
# wind sea, a swell farther away (one system has one truth: it is printed once). Needs the
# study's OUT (its checkpoints, and its test logs unless LOGS names another simulation folder,
# e.g. configs/sim/sea-test-large.json's: 200 other seas).
#   bash scripts/sea_sector_truth.sh OUT [MODEL_TAG ...]   (default: the three calibrated seeds, as an ensemble)
#   LOGS=OUT/test-large/sim bash scripts/sea_sector_truth.sh OUT
# EVAL_ARGS adds arguments to every eval (its outputs then go to a folder of their own, named by
# TAG): EVAL_ARGS="--config configs/eval/shipped-ensemble.json" TAG=calibrated scores the
# calibrated ensemble. It also prints the learned model's median error and its intervals'
# coverage over every window of the logs.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: sea_sector_truth.sh OUT [MODEL_TAG ...]}
shift
W=${W:-./build/apps/wavedir/wavedir}
logs=${LOGS:-$out/test/sim}
tags=("$@")
[ ${#tags[@]} -gt 0 ] || tags=(lstm-von-mises-cal lstm-von-mises-cal-seed1 lstm-von-mises-cal-seed2)
models=()
for t in "${tags[@]}"; do models+=(--model "$out/$t.safetensors"); done
name=$(IFS=+; echo "${tags[*]}")
[ -z "${EVAL_ARGS:-}" ] || [ -n "${TAG:-}" ] || { echo "sea_sector_truth.sh: EVAL_ARGS needs a TAG" >&2; exit 2; }
dir="$out/sector-truth/$(basename "$(dirname "$logs")")/$name${TAG:+.$TAG}"
mkdir -p "$dir"
for f in "$logs"/traj_*.csv; do
  b=$(basename "$f" .csv)
  [ -f "$dir/$b.csv" ] || $W eval "${models[@]}" --data "$f" --set eval.fuse.window_s=60 ${EVAL_ARGS:-} --report "$dir/$b.json" \
    --predictions "$dir/$b.csv" >/dev/null 2>&1 || echo "$b: no window (too short or never steady)" >&2
done
/usr/bin/python3 - "$dir" "$logs/truth.json" <<'PY'
import csv, glob, json, os, sys
folder, truth = sys.argv[1], json.load(open(sys.argv[2]))["trajectories"]
def wrap(d): return (d + 180.0) % 360.0 - 180.0
sectors = [("head", 0, 22.5), ("bow", 22.5, 67.5), ("beam", 67.5, 112.5), ("quarter", 112.5, 157.5), ("following", 157.5, 180.1)]
def sector(rel): return next(n for n, lo, hi in sectors if lo <= abs(wrap(rel)) < hi)
truths = ("wave_dir_deg", "wave_dir_mean_deg", "wave_dir_peak_deg")
estimates = ("wave_dir_spectral_deg", "wave_dir_fused_deg", "wave_dir_pred_deg")
groups = {}
for k, tr in enumerate(truth):
    path = f"{folder}/traj_{k:02d}.csv"
    if not os.path.exists(path):
        continue
    waves = tr["waves"]
    # The separation is drawn for every log; it matters only where a swell was drawn.
    if "swell" not in waves:
        sea = "one system"
    elif abs(tr["draws"]["waves.swell.separation_deg"]) < 45:
        sea = "swell within 45 deg"
    else:
        sea = "swell 45 deg or more away"
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["wave_dir_spectral_deg"] == "nan":
                continue  # no spectral partner
            yaw = float(r["yaw_deg"])
            for t in truths:
                direction = waves["truth"][t]
                for e in estimates:
                    for g in ("all logs", sea):
                        groups.setdefault((g, t, e), []).append((wrap(float(r[e]) - direction), wrap(yaw - direction), k))
print("| logs | truth | estimate | logs | windows | median abs error (deg) | mean signed error: head / bow / beam / quarter / following (deg, windows) |")
print("|---|---|---|---:|---:|---:|---|")
for g in ("all logs", "one system", "swell within 45 deg", "swell 45 deg or more away"):
    for t in truths[:1] if g == "one system" else truths:
        for e in estimates:
            v = groups.get((g, t, e))
            if not v:
                continue
            by = {n: [] for n, _, _ in sectors}
            for err, rel, _ in v:
                by[sector(rel)].append(err)
            a = sorted(abs(err) for err, _, _ in v)
            signed = " / ".join(f"{sum(x) / len(x):+.2f} ({len(x)})" if x else "-" for x in by.values())
            print(f"| {g} | {t} | {e[len('wave_dir_'):-len('_deg')]} | {len(set(k for _, _, k in v))} | {len(v)} | {a[len(a) // 2]:.2f} | {signed} |")
# The learned model on every window of these logs (paired or not): median absolute error, and its
# intervals' coverage pooled over the logs with a 95 % interval from the logs resampled.
import random
errors, logs = [], []
for path in sorted(glob.glob(f"{folder}/traj_*.json")):
    m = json.load(open(path))["metrics"]
    with open(path[:-len(".json")] + ".csv") as f:
        errors += [abs(wrap(float(r["rel_true_deg"]) - float(r["rel_pred_deg"]))) for r in csv.DictReader(f)]
    if m.get("coverage_68_pct") is not None:
        logs.append((m["samples"], m["coverage_68_pct"], m["coverage_95_pct"]))
errors.sort()
def pooled(sample):
    n = sum(s for s, _, _ in sample)
    return sum(s * a for s, a, _ in sample) / n, sum(s * b for s, _, b in sample) / n
print(f"\nThe learned model on all {len(errors)} windows of {len(glob.glob(f'{folder}/traj_*.json'))} logs: median abs error "
      f"{errors[len(errors) // 2]:.2f} deg, 90th percentile {errors[int(0.9 * (len(errors) - 1))]:.2f}")
if logs:
    rng = random.Random(1)
    boots = [pooled([rng.choice(logs) for _ in logs]) for _ in range(4000)]
    q = lambda v, f: sorted(v)[int(f * (len(v) - 1))]
    c68, c95 = pooled(logs)
    print(f"intervals holding {c68:.1f} % ({q([b[0] for b in boots], 0.025):.1f} to {q([b[0] for b in boots], 0.975):.1f}) "
          f"and {c95:.1f} % ({q([b[1] for b in boots], 0.025):.1f} to {q([b[1] for b in boots], 0.975):.1f}), the logs resampled")
# How well these logs pin a sector's mean on seas of one system: the logs resampled with
# replacement (2,000 times, a fixed seed), the 2.5 and 97.5 percentiles of each sector's mean.
print("\nOne system, against wave_dir_deg: each sector's mean signed error (95 % interval with the logs resampled; logs in it)\n")
print("| estimate | head | bow | beam | quarter | following |")
print("|---|---|---|---|---|---|")
for e in estimates:
    v = groups.get(("one system", "wave_dir_deg", e), [])
    per_log = {}
    for err, rel, k in v:
        cell = per_log.setdefault(k, {}).setdefault(sector(rel), [0.0, 0])
        cell[0] += err
        cell[1] += 1
    logs, rng, cells = sorted(per_log), random.Random(1), []
    for name, _, _ in sectors:
        def mean(sample):
            n = sum(per_log[k].get(name, [0.0, 0])[1] for k in sample)
            return sum(per_log[k].get(name, [0.0, 0])[0] for k in sample) / n if n else None
        m = mean(logs)
        boots = sorted(x for x in (mean([rng.choice(logs) for _ in logs]) for _ in range(2000)) if x is not None)
        held = sum(1 for k in logs if name in per_log[k])
        cells.append("-" if m is None else f"{m:+.2f} ({boots[int(0.025 * len(boots))]:+.1f} to {boots[int(0.975 * len(boots))]:+.1f}; {held})")
    print(f"| {e[len('wave_dir_'):-len('_deg')]} | " + " | ".join(cells) + " |")
PY
