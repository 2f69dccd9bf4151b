#!/usr/bin/env bash
# The regression suite's pipeline (docs/regression.md): simulate pool-small, clean and segment
# every trajectory, window with body features and the trajectory split, train the paper's LSTM
# for a few epochs, evaluate it, compare all six models with one epoch, score the shipped model
# on one unseen randomized sea (shipped_model_eval.json) and its fused estimate in a stream on
# another (shipped_stream_fused.json). Every report lands
# in OUT/reports/<name>.json, the names the committed baselines in tests/regression/baselines/ use.
#   bash tests/regression/run_pipeline.sh WAVEDIR_BINARY OUT
set -euo pipefail
W=$(realpath "$1")
out=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
mkdir -p "$out/reports"
# Paths relative to OUT from here on: the reports (and so the committed baselines) name files
# as sim/traj_00.csv, never by a machine's absolute path.
cd "$out"
r=reports
$W simulate --config "$src/configs/sim/pool-small.json" --out sim >"$r/simulate.json"
inputs=()
for log in sim/traj_*.csv; do
  name=$(basename "$log" .csv)
  $W clean --config "$src/configs/clean/pool.json" --input "$log" --out "$name.clean.csv" >"$r/clean_$name.json"
  $W segment --config "$src/configs/segment/pool.json" --input "$name.clean.csv" --out "$name.seg.csv" \
    >"$r/segment_$name.json"
  inputs+=(--input "$name.seg.csv")
done
$W window --config "$src/configs/window/body-trajectory.json" "${inputs[@]}" --out windows >"$r/window.json"
# A few epochs: enough that the LSTM's loss has moved well away from its start, so a broken
# optimiser or model shows in the metrics, and short enough for CI.
$W train --config "$src/configs/train/paper-lstm.json" --set train.epochs=5 --data windows \
  --out lstm.safetensors >"$r/train.json"
$W eval --model lstm.safetensors --data windows/test.safetensors --report eval_file.json >"$r/eval.json"
$W compare --config "$src/configs/compare/paper-table3.json" --set train.epochs=1 --set 'compare.seeds=[0]' \
  --data windows --out compare >"$r/compare.json"
# The shipped model (datasets/models/README.md) on a small held-out sea: the first trajectory of
# configs/sim/sea-test.json (a randomized sea the model never saw; the first six simulated, each
# the same log as when simulated alone).
cp "$src/datasets/models/lstm-vm-body-10s-sea-random.safetensors" shipped.safetensors
$W simulate --config "$src/configs/sim/sea-test.json" --set simulate.randomize.trajectories=6 --out sea-test >/dev/null
$W eval --model shipped.safetensors --data sea-test/traj_00.csv --report shipped_eval_file.json >"$r/shipped_model_eval.json"
# Its fused estimate in a stream (eval --causal with eval.fuse, as predict fuses) on the sixth,
# the first whose spectral windows are not all flagged.
$W eval --causal --model shipped.safetensors --data sea-test/traj_05.csv --set eval.fuse.window_s=60 \
  --report shipped_stream_fused_file.json >"$r/shipped_stream_fused.json"
