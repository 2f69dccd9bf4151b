#!/usr/bin/env bash
# What bounds LSTM training at H 100: the products of one batch alone (bench_lstm_gemm, through
# nn::gemm and through Eigen's own product), one large square product (the CPU's practical
# single-core float GEMM peak) and the training epochs (bench_train) at the same shapes, in one
# run on one core, three repetitions each, medians (docs/performance.md).
#   bash scripts/bench_lstm_gemm.sh [BUILD_DIR] [CORE]     (default build, core 0)
# Build first: cmake --build BUILD_DIR --target bench_lstm_gemm bench_train
set -euo pipefail
build=${1:-build}
core=${2:-0}
bench="$build/tests/bench"
for b in bench_lstm_gemm bench_train; do
  [ -x "$bench/$b" ] || { echo "bench_lstm_gemm.sh: $bench/$b not built" >&2; exit 2; }
done
flags=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true)
{
  taskset -c "$core" "$bench/bench_lstm_gemm" "${flags[@]}"
  taskset -c "$core" "$bench/bench_train" --benchmark_filter='BM_TrainEpoch/(10|30)/(20|100)/(1|5)' "${flags[@]}"
} 2>/dev/null | grep '_median' | sed 's/  */ /g'
