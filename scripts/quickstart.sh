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
rm -rf "$out"
source scripts/pool_segments.sh
pool_segments "$out"
$W window --config configs/window/body-trajectory.json "${inputs[@]}" --out "$out/windows" >/dev/null
$W train --config configs/train/paper-lstm.json --data "$out/windows" --out "$out/lstm.safetensors" \
  --report "$out/train.json" >/dev/null
$W eval --model "$out/lstm.safetensors" --data "$out/windows/test.safetensors" --report "$out/eval.json" \
  --predictions "$out/predictions.csv"
# The figures of the run (scripts/plot.py, Debian's matplotlib): loss per epoch, direction over
# time, predicted against true, error by sector, the track coloured by the estimate.
/usr/bin/python3 scripts/plot.py train "$out/train.json" --out "$out/figures" 2>/dev/null
/usr/bin/python3 scripts/plot.py eval "$out/predictions.csv" --report "$out/eval.json" --out "$out/figures" 2>/dev/null
echo "quickstart: figures in $out/figures/ ($(cd "$out/figures" && ls *.png | tr '\n' ' '))" >&2
