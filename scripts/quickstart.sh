#!/usr/bin/env bash
# The main job on a small embedded default: install, build, simulate the pool scenario
# (configs/sim/pool.json: ten two-minute trajectories, seconds to simulate),
# clean and segment every trajectory, window them (heading-free "body" features, whole
# trajectories held out), train the paper's LSTM, evaluate it and print the report.
#   bash scripts/quickstart.sh [OUT_DIR]      (default: out/quickstart)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/quickstart}
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
cmake --build build -j"$(nproc)" --target wavedir >&2
W=./build/apps/wavedir/wavedir
rm -rf "$out" && mkdir -p "$out"
$W simulate --config configs/sim/pool.json --out "$out/sim" >/dev/null
segmented=()
for log in "$out"/sim/traj_*.csv; do
  name=$(basename "$log" .csv)
  $W clean --config configs/clean/pool.json --input "$log" --out "$out/$name.clean.csv" >/dev/null
  $W segment --config configs/segment/pool.json --input "$out/$name.clean.csv" --out "$out/$name.seg.csv" >/dev/null
  segmented+=(--input "$out/$name.seg.csv")
done
$W window --config configs/window/body-trajectory.json "${segmented[@]}" --out "$out/windows" >/dev/null
$W train --config configs/train/paper-lstm.json --data "$out/windows" --out "$out/lstm.safetensors" \
  --report "$out/train.json" >/dev/null
$W eval --model "$out/lstm.safetensors" --data "$out/windows/test.safetensors" --out "$out/eval.json" \
  --predictions "$out/predictions.csv"
