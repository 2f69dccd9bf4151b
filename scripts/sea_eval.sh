#!/usr/bin/env bash
# The paper's sea evaluation (configs/eval/sea.json, docs/sea.md): the paper's LSTM trained on
# the simulated pool with the "paper" features (random split, as the paper) and with the
# heading-free "body" features (trajectory split), each evaluated on the six simulated sea logs
# (truth 335 deg, 16 s moving average) beside the constant predictor and the heading shortcut;
# `spectral --mode vessel` on the same (segmented) logs; and the LSTM trained on the sea logs
# themselves with whole trajectories held out. Prints a Markdown table; files go to OUT.
#   nice -n 10 bash scripts/sea_eval.sh [OUT]        (default out/sea_eval)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sea_eval}
W=./build/apps/wavedir/wavedir
mkdir -p "$out/sea"
source scripts/pool_segments.sh
pool_segments "$out/pool" configs/sim/pool.json
pool_inputs=("${inputs[@]}")

# The sea logs: simulated once, cleaned and segmented with the sea presets.
if [ ! -f "$out/sea/sim/truth.json" ]; then
  rm -rf "$out/sea/sim"
  $W simulate --config configs/sim/sea.json --out "$out/sea/sim" >/dev/null
fi
sea_raw=() sea_seg=()
for log in "$out"/sea/sim/traj_*.csv; do
  name=$(basename "$log" .csv)
  if [ ! -f "$out/sea/$name.seg.csv" ]; then
    $W clean --config configs/clean/sea.json --input "$log" --out "$out/sea/$name.clean.csv" >/dev/null
    $W segment --config configs/segment/sea.json --input "$out/sea/$name.clean.csv" --out "$out/sea/$name.seg.csv" >/dev/null
  fi
  sea_raw+=(--data "$log")
  sea_seg+=(--input "$out/sea/$name.seg.csv")
done

row() {  # label, eval report, metrics object path (.metrics or .results.baselines.X)
  jq -r --arg l "$1" "$3 as \$m | \"| \(\$l) | \(\$m.circ_mean_dir_deg*100|round/100) | \(\$m.mean_dir_error_deg*100|round/100) | \(\$m.smoothed.circ_mean_dir_deg*100|round/100) | \(\$m.smoothed.mean_dir_error_deg*100|round/100) | \(\$m.smoothed.circ_std_deg*100|round/100) |\"" "$2"
}

echo "| estimate | mean dir (deg) | mean error (deg) | smoothed mean dir (deg) | smoothed mean error (deg) | smoothed std (deg) |"
echo "|---|---|---|---|---|---|"
echo "| paper (LSTM, pool-trained, real sea) | 314.64 | 20.36 | | | 13.78 |"
for setting in paper-random body-trajectory; do
  features=${setting%-*} split=${setting#*-}
  std=$([ "$features" = paper ] && echo per_split || echo train)
  if [ ! -f "$out/pool/$setting.safetensors" ]; then
    $W window --config configs/window/paper-n10.json --set window.features=$features --set window.split.method=$split \
      --set window.standardize=$std "${pool_inputs[@]}" --out "$out/pool/$setting" >/dev/null
    $W train --config configs/train/paper-lstm.json --data "$out/pool/$setting" --out "$out/pool/$setting.safetensors" >/dev/null
  fi
  $W eval --config configs/eval/sea.json --model "$out/pool/$setting.safetensors" "${sea_raw[@]}" \
    --report "$out/sea-$setting.eval.json" --predictions "$out/sea-$setting.pred.csv" >/dev/null
  row "LSTM, $features features, pool-trained ($split split)" "$out/sea-$setting.eval.json" .metrics
done
# The training-free rows from the yaw of the same windows: the constant predictor's absolute
# estimate is yaw - (training mean relative direction, from the checkpoint), the heading
# shortcut's is the training mean wave direction (290 deg) whatever the heading.
/usr/bin/python3 - "$out/pool/body-trajectory.safetensors" "$out/sea-body-trajectory.pred.csv" "$out/sea-baselines.csv" <<'PY'
import csv, json, math, struct, sys
import numpy as np
with open(sys.argv[1], "rb") as f:
    n = struct.unpack("<Q", f.read(8))[0]
    meta = json.loads(f.read(n))["__metadata__"]
mean_rel, mean_dir = float(meta["training_mean_rel_deg"]), float(meta["training_mean_wave_dir_deg"])
rows = list(csv.DictReader(open(sys.argv[2])))
t = np.array([float(r["time"]) for r in rows]); yaw = np.array([float(r["yaw_deg"]) for r in rows])
# The CSV concatenates the six logs, each from time 0: the average runs within each log.
log = np.concatenate([[0], np.cumsum(np.diff(t) < 0)])
key = t + log * 1e6  # increasing across logs, and never within 16 s of another log
def stats(d, smooth_s=16.0):
    z = np.exp(1j * np.radians(d)); mean = math.degrees(np.angle(z.mean())) % 360
    c = np.concatenate([[0], np.cumsum(z)]); lo = np.searchsorted(key, key - smooth_s, side="right")
    s = (c[1:] - c[lo]) / (np.arange(len(t)) + 1 - lo)
    sm = np.angle(s); zs = np.exp(1j * sm); r = abs(zs.mean())
    return mean, (mean - 335 + 180) % 360 - 180, math.degrees(np.angle(zs.mean())) % 360, math.degrees(math.sqrt(-2 * math.log(min(r, 1.0))))
with open(sys.argv[3], "w") as f:
    f.write("time,constant_deg,heading_shortcut_deg\n")
    for k in range(len(t)): f.write(f"{t[k]},{(yaw[k] - mean_rel) % 360},{mean_dir % 360}\n")
for label, d in ((f"constant predictor (yaw - {mean_rel:.1f} deg)", (yaw - mean_rel) % 360), (f"heading shortcut (pool: {mean_dir:.1f} deg)", np.full_like(yaw, mean_dir))):
    m, e, sm, sd = stats(d)
    print(f"| {label} | {m:.2f} | {e:.2f} | {sm:.2f} | {(sm - 335 + 180) % 360 - 180:.2f} | {abs(sd):.2f} |")
PY

# Training-free: spectral --mode vessel per segmented sea log (per-window series for the figure).
for ((i = 1; i < ${#sea_seg[@]}; i += 2)); do
  log=${sea_seg[$i]}
  name=$(basename "$log" .seg.csv)
  $W spectral --config configs/eval/sea.json --input "$log" --report "$out/sea/$name.spectral.json" \
    --series "$out/sea/$name.spectral.csv" >/dev/null
done
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, json, math, sys
out = sys.argv[1]
rows, transects = [], []
for path in sorted(glob.glob(f"{out}/sea/traj_*.spectral.json")):
    report = json.load(open(path))
    transects += [t["dir_from_deg"] for t in report["results"]["transects"] if not t["flag"]]
    with open(path.replace(".json", ".csv")) as f:
        rows += [float(r["dir_from_deg"]) for r in csv.DictReader(f) if not r["flag"]]
def err(d): return (d - 335 + 180) % 360 - 180
def circ_mean(ds):
    s = sum(math.sin(math.radians(d)) for d in ds); c = sum(math.cos(math.radians(d)) for d in ds)
    return math.degrees(math.atan2(s, c)) % 360, math.hypot(s, c) / len(ds)
m, r = circ_mean(rows)
std = math.degrees(math.sqrt(-2 * math.log(r)))
abs_err = sorted(abs(err(d)) for d in rows)
print(f"| spectral --mode vessel (training-free; {len(rows)} unflagged 60 s windows, std over windows) | {m:.2f} | {err(m):.2f} | | | {std:.2f} |")
p = lambda q: abs_err[min(len(abs_err) - 1, math.ceil(q * len(abs_err)) - 1)]
print(f"\nspectral per window: median |error| {p(0.5):.2f} deg, 90th percentile {p(0.9):.2f} deg; "
      f"per transect ({len(transects)}): median {sorted(abs(err(d)) for d in transects)[len(transects)//2]:.2f} deg")
PY

# What is learnable at sea: the LSTM trained on the sea logs, whole trajectories held out.
for features in paper body; do
  if [ ! -f "$out/sea/train-$features.safetensors" ]; then
    $W window --config configs/window/body-trajectory.json --set window.features=$features "${sea_seg[@]}" \
      --out "$out/sea/train-$features" >/dev/null
    $W train --config configs/train/paper-lstm.json --data "$out/sea/train-$features" --out "$out/sea/train-$features.safetensors" >/dev/null
  fi
  $W eval --config configs/eval/sea.json --model "$out/sea/train-$features.safetensors" --data "$out/sea/train-$features/test.safetensors" \
    --report "$out/sea/train-$features.eval.json" --predictions "$out/sea/train-$features.pred.csv" >/dev/null
  row "LSTM, $features features, sea-trained (trajectory split, test trajectories)" "$out/sea/train-$features.eval.json" .metrics
  jq -r '"  (angular score \(.metrics.angular_score_deg*100|round/100) deg; constant \(.results.baselines.constant.angular_score_deg*100|round/100), heading shortcut \(.results.baselines.heading_shortcut.angular_score_deg*100|round/100))"' "$out/sea/train-$features.eval.json"
done

# The figure: direction over time of each estimate against the truth (scripts/plot.py sea).
/usr/bin/python3 - "$out" <<'PY'
import glob, json, os, sys
out = sys.argv[1]
# The six logs one after the other on one time axis: log k starts where log k - 1 ended.
durations = [t["duration_s"] for t in json.load(open(f"{out}/sea/sim/report.json"))["results"]["trajectories"]]
offsets = [sum(durations[:k]) for k in range(len(durations))]
lines = [{"label": "constant predictor", "csv": "sea-baselines.csv", "time": "time", "dir": "constant_deg", "offsets_s": offsets, "lw": 0.5, "alpha": 0.35},
         {"label": "LSTM paper features, pool (16 s avg)", "csv": "sea-paper-random.pred.csv", "time": "time", "dir": "wave_dir_smooth_deg", "offsets_s": offsets},
         {"label": "LSTM body features, pool (16 s avg)", "csv": "sea-body-trajectory.pred.csv", "time": "time", "dir": "wave_dir_smooth_deg", "offsets_s": offsets, "alpha": 0.7}]
for k, path in enumerate(sorted(glob.glob(f"{out}/sea/traj_*.spectral.csv"))):
    lines.append({"label": "spectral vessel (60 s windows)" if k == 0 else "_", "csv": os.path.relpath(path, out), "time": "time",
                  "dir": "dir_from_deg", "points": True, "offset_s": offsets[k]})
json.dump({"truth_deg": 335, "lines": lines, "constants": [{"label": "heading shortcut (290)", "deg": 290}]}, open(f"{out}/sea_figure.json", "w"), indent=1)
PY
/usr/bin/python3 scripts/plot.py sea "$out/sea_figure.json" --out "$out" >&2
