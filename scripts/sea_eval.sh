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
  $W window --config configs/window/paper-n10.json --set window.features=$features --set window.split.method=$split \
    --set window.standardize=$std "${pool_inputs[@]}" --out "$out/pool/$setting" >/dev/null
  $W train --config configs/train/paper-lstm.json --data "$out/pool/$setting" --out "$out/pool/$setting.safetensors" >/dev/null
  $W eval --config configs/eval/sea.json --model "$out/pool/$setting.safetensors" "${sea_raw[@]}" \
    --out "$out/sea-$setting.eval.json" --predictions "$out/sea-$setting.pred.csv" >/dev/null
  row "LSTM, $features features, pool-trained ($split split)" "$out/sea-$setting.eval.json" .metrics
  [ "$features" = body ] && row "constant predictor (pool)" "$out/sea-$setting.eval.json" .results.baselines.constant
  [ "$features" = body ] && row "heading shortcut (pool: 290 deg)" "$out/sea-$setting.eval.json" .results.baselines.heading_shortcut
done

# Training-free: spectral --mode vessel per segmented sea log (per-window series for the figure).
for ((i = 1; i < ${#sea_seg[@]}; i += 2)); do
  log=${sea_seg[$i]}
  name=$(basename "$log" .seg.csv)
  $W spectral --config configs/eval/sea.json --input "$log" --out "$out/sea/$name.spectral.json" \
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
print(f"| spectral --mode vessel (training-free, 60 s windows, {len(rows)} windows) | {m:.2f} | {err(m):.2f} | | | {std:.2f} |")
p = lambda q: abs_err[min(len(abs_err) - 1, math.ceil(q * len(abs_err)) - 1)]
print(f"\nspectral per window: median |error| {p(0.5):.2f} deg, 90th percentile {p(0.9):.2f} deg; "
      f"per transect ({len(transects)}): median {sorted(abs(err(d)) for d in transects)[len(transects)//2]:.2f} deg")
PY

# What is learnable at sea: the LSTM trained on the sea logs, whole trajectories held out.
for features in paper body; do
  $W window --config configs/window/body-trajectory.json --set window.features=$features "${sea_seg[@]}" \
    --out "$out/sea/train-$features" >/dev/null
  $W train --config configs/train/paper-lstm.json --data "$out/sea/train-$features" --out "$out/sea/train-$features.safetensors" >/dev/null
  $W eval --config configs/eval/sea.json --model "$out/sea/train-$features.safetensors" --data "$out/sea/train-$features/test.safetensors" \
    --out "$out/sea/train-$features.eval.json" --predictions "$out/sea/train-$features.pred.csv" >/dev/null
  row "LSTM, $features features, sea-trained (trajectory split, test trajectories)" "$out/sea/train-$features.eval.json" .metrics
  jq -r '"  (angular score \(.metrics.angular_score_deg*100|round/100) deg; constant \(.results.baselines.constant.angular_score_deg*100|round/100), heading shortcut \(.results.baselines.heading_shortcut.angular_score_deg*100|round/100))"' "$out/sea/train-$features.eval.json"
done
