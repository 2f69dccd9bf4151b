#!/usr/bin/env bash
# The pool learning table on the simulated pool: the paper's LSTM with the "paper" and "body"
# feature sets under the random and trajectory splits, beside the constant predictor and the
# heading shortcut, under each sensor preset given (default: ideal and the default ellipse-rtk).
# Prints a Markdown table; everything else goes to OUT (default out/pool_learning).
#   bash scripts/pool_learning.sh [OUT [PRESET...]]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/pool_learning}
shift $(($# < 1 ? $# : 1))
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(ideal ellipse-rtk)
W=./build/apps/wavedir/wavedir
rm -rf "$out"
source scripts/pool_segments.sh
echo "| sensors | features | split | LSTM angular score (deg) | LSTM MAPE (%) | constant (deg) | heading shortcut (deg) | train/test windows |"
echo "|---|---|---|---|---|---|---|---|"
for preset in "${presets[@]}"; do
  pool_segments "$out/$preset" configs/sim/pool.json --set simulate.sensors.preset="$preset"
  for features in paper body; do
    for split in random trajectory; do
      tag="$preset/$features-$split"
      $W window --config configs/window/paper-n10.json --set window.features=$features --set window.split.method=$split \
        --set window.standardize=train "${inputs[@]}" --out "$out/$tag" >/dev/null
      $W train --config configs/train/paper-lstm.json --data "$out/$tag" --out "$out/$tag.safetensors" >/dev/null
      $W eval --model "$out/$tag.safetensors" --data "$out/$tag/test.safetensors" --report "$out/$tag.eval.json" >/dev/null
      jq -r --arg p "$preset" --arg f "$features" --arg s "$split" --slurpfile w "$out/$tag/report.json" \
        '"| \($p) | \($f) | \($s) | \(.metrics.angular_score_deg*100|round/100) | \(.metrics.mape_pct*100|round/100) | \(.results.baselines.constant.angular_score_deg*100|round/100) | \(.results.baselines.heading_shortcut.angular_score_deg*100|round/100) | \($w[0].counts.windows.train)/\($w[0].counts.windows.test) |"' \
        "$out/$tag.eval.json"
    done
  done
done
