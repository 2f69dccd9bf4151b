#!/usr/bin/env bash
# Noise sensitivity on the simulated pool: the paper's LSTM in the honest setting (body features,
# trajectory split) and in the paper's (paper features, random split), trained and evaluated at
# sensor noise scales 0, 0.5, 1, 2 and 4 of the default preset (ellipse-rtk), 3 seeds each (the
# simulation's and the training's), with the constant predictor and the heading shortcut beside
# them. Writes OUT/study.json, prints the Markdown table (scripts/plot.py noise) and draws
# OUT/noise.png.
#   bash scripts/noise_study.sh [OUT]      (about 30 trainings of ~15 s each)
# SCALES and SETTINGS (environment) choose other scales or one setting, e.g.
#   SCALES="8 16 32" SETTINGS=body-trajectory bash scripts/noise_study.sh out/noise_high
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/noise_study}
W=./build/apps/wavedir/wavedir
source scripts/pool_segments.sh
mkdir -p "$out"
runs="$out/runs.jsonl"
: >"$runs"
scales=${SCALES:-0 0.5 1 2 4}
settings=${SETTINGS:-body-trajectory paper-random}
for scale in $scales; do
  for seed in 1 2 3; do
    dir="$out/scale$scale-seed$seed"
    pool_segments "$dir" configs/sim/pool.json --set simulate.sensors.noise_scale=$scale --set simulate.seed=$seed
    for setting in $settings; do
      if [ $setting = body-trajectory ]; then cfg=configs/window/body-trajectory.json; else cfg=configs/window/paper-n10.json; fi
      $W window --config $cfg "${inputs[@]}" --out "$dir/$setting" >/dev/null
      $W train --config configs/train/paper-lstm.json --set train.seed=$seed --data "$dir/$setting" \
        --out "$dir/$setting.safetensors" >/dev/null
      $W eval --model "$dir/$setting.safetensors" --data "$dir/$setting/test.safetensors" --report "$dir/$setting.eval.json" >/dev/null
      jq -c --argjson scale $scale --argjson seed $seed --arg setting $setting \
        '{scale: $scale, seed: $seed, setting: $setting, angular_score_deg: .metrics.angular_score_deg,
          mape_pct: .metrics.mape_pct, constant_deg: .results.baselines.constant.angular_score_deg,
          heading_shortcut_deg: .results.baselines.heading_shortcut.angular_score_deg}' \
        "$dir/$setting.eval.json" >>"$runs"
    done
  done
done
jq -s --argjson scales "[$(echo $scales | tr ' ' ',')]" '{preset: "ellipse-rtk", scales: $scales, seeds: [1, 2, 3], runs: .}' \
  "$runs" >"$out/study.json"
# Debian's python3 (with python3-matplotlib), not whatever python3 comes first on the PATH.
"${PYTHON:-/usr/bin/python3}" scripts/plot.py noise "$out/study.json" --out "$out"
