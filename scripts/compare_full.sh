#!/usr/bin/env bash
# The full-width Table III (configs/compare/paper-full.json: ResNet-18 at width 1) on the
# simulated pool, in the background: simulate -> clean -> segment -> window -> compare through
# scripts/compare_pool.sh. Prints the process id and the log; the log ends with the wall time,
# which is also written to OUT/wall_time_s. Trials already finished in OUT are reused, so after
# an interruption the same command resumes.
#   bash scripts/compare_full.sh [OUT]        (default out/compare_full)
# Environment as scripts/compare_pool.sh (TABLES default "paper:random", JOBS default 2, W).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/compare_full}
mkdir -p "$out"
export CONFIG=configs/compare/paper-full.json
export TABLES=${TABLES:-"paper:random"}
export JOBS=${JOBS:-2}
nohup bash scripts/compare_pool.sh "$out" > "$out/tables.md" 2> "$out/log.txt" < /dev/null &
echo "compare_full: pid $!, tables in $out/tables.md, progress and wall time in $out/log.txt"
