#!/usr/bin/env bash
# Streaming prediction latency per row (tests/bench/bench_predict.cpp) beside the PyTorch peer's
# one-window latency of the same LSTM (n 10, H 20, L 1), one after the other in one run, both
# pinned to one core (docs/predict.md, docs/performance.md). Needs Debian's python3-torch,
# python3-numpy and libopenblas0-pthread for the peer:
#
#   cmake --build build --target bench_predict
#   scripts/bench_predict.sh [BUILD_DIR]          # default BUILD_DIR: build
#
# Environment: CORE (the core to pin to, default 0), PEER (path of torch_bench.py), OUT
# (folder for peer.json, predict.json and table.md; default a new temporary folder), BENCH (the
# bench_predict binary, e.g. a cross build's run under qemu: BENCH="qemu-aarch64 ... bench").
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
bench="${BENCH:-$build/tests/bench/bench_predict}"
peer="${PEER:-$here/../shared/peers/torch_bench.py}"
core="${CORE:-0}"
out="${OUT:-$(mktemp -d)}"
mkdir -p "$out"
[[ -f "$peer" ]] || { echo "no PyTorch peer at $peer (set PEER)" >&2; exit 2; }

echo "== PyTorch peer, LSTM n10 H20 L1, one thread on core $core -> $out/peer.json" >&2
taskset -c "$core" /usr/bin/python3 "$peer" --models lstm --threads 1 --batch 32 --train 3200 --epochs 1 \
  --max-epoch-s 1 --max-warmup-s 1 --max-infer-s 1 --lat-iters 3000 --max-lat-s 5 \
  > "$out/peer.json" 2> "$out/peer.log"

echo "== wavedir bench_predict on core $core -> $out/predict.json" >&2
taskset -c "$core" $bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/predict.json" --benchmark_out_format=json > "$out/predict.log"

/usr/bin/python3 - "$out/peer.json" "$out/predict.json" <<'PY' | tee "$out/table.md"
import json, sys

peer = json.load(open(sys.argv[1]))
ours = json.load(open(sys.argv[2]))
single = stream = None
for r in peer["results"]:
    if r.get("infer") and (r.get("n"), r.get("H"), r.get("L")) == (10, 20, 1):
        single = r["infer"]["single"]["median_ms"] * 1e3
        if "stream_step" in r["infer"]:
            stream = r["infer"]["stream_step"]["median_ms"] * 1e3
scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}
rows, wall = {}, {}
for b in ours["benchmarks"]:
    if b.get("aggregate_name") == "median":
        name = b["run_name"].split("/")[0]
        rows[name] = b["cpu_time"] * scale[b["time_unit"]]
        wall[name] = b["real_time"] * scale[b["time_unit"]]
# CPU time: on a shared, loaded machine the wall time also counts the time other processes
# held the core (both are printed; the peer's latency is wall time).
print("| per row (median of 3) | wavedir us (CPU) | wavedir us (wall) | target us |")
print("|---|---|---|---|")
labels = [("BM_ModelRow", "model (row's projection + window recurrence and head from stored projections)", "2"),
          ("BM_PredictRow", "Predictor::push (+ causal cleaning, features, standardization, steady, smoothing)", ""),
          ("BM_PredictRowCsv", "with CSV parsing", "4"),
          ("BM_PredictRowCsvOut", "with CSV parsing and the output line", ""),
          ("BM_ForwardSingle", "forward_single on a whole window (no reuse), for reference", "")]
for key, label, target in labels:
    if key in rows:
        print(f"| {label} | {rows[key]:.2f} | {wall[key]:.2f} | {target} |")
print()
print(f"PyTorch one-window latency (same run, same core, wall time): {single:.1f} us" if single else "PyTorch: no latency in peer.json")
if stream:
    print(f"PyTorch one streaming step (carried state, not the window semantics): {stream:.1f} us")
if single and "BM_PredictRow" in rows:
    print(f"ratio PyTorch one window / wavedir per row (wall / wall): {single / wall['BM_PredictRow']:.0f}x")
PY
