#!/usr/bin/env bash
# Side-by-side benchmark of two builds (docs/performance.md "Before and after a refactor"):
# bench_train (four sizes), bench_models and bench_predict of BASE and NEW, alternating for
# ROUNDS rounds in one run, then the median CPU time of each benchmark and the ratio new/base.
# usage: scripts/bench_ab.sh BASE_BUILD_DIR NEW_BUILD_DIR [ROUNDS] (each configured with
# -DWAVEDIR_BUILD_BENCH=ON and its bench_train, bench_models and bench_predict built)
set -euo pipefail
base=$1 new=$2 rounds=${3:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for round in $(seq "$rounds"); do
  for side in base new; do
    dir=$base; [ "$side" = new ] && dir=$new
    "$dir/tests/bench/bench_train" --benchmark_format=json \
      --benchmark_filter='BM_TrainEpoch/10/20/1$|BM_TrainEpoch/10/100/1$|BM_TrainEpoch/30/20/1$|BM_PredictOne' \
      > "$out/train-$side-$round.json" 2>/dev/null
    "$dir/tests/bench/bench_models" --benchmark_format=json > "$out/models-$side-$round.json" 2>/dev/null
    "$dir/tests/bench/bench_predict" --benchmark_format=json > "$out/predict-$side-$round.json" 2>/dev/null
  done
done
python3 - "$out" <<'PY'
import collections, glob, json, os, statistics, sys
times = collections.defaultdict(lambda: collections.defaultdict(list))
for path in glob.glob(os.path.join(sys.argv[1], "*.json")):
    program, side, _ = os.path.basename(path)[:-5].split("-")
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "aggregate":
            times[(program, b["name"], b["time_unit"])][side].append(b["cpu_time"])
print("| benchmark | unit | base (median) | new (median) | new / base |")
print("|---|---|---|---|---|")
for (program, name, unit), sides in sorted(times.items()):
    b, n = statistics.median(sides["base"]), statistics.median(sides["new"])
    print(f"| {program}: {name} | {unit} | {b:.4g} | {n:.4g} | {n / b:.3f} |")
PY
