#!/usr/bin/env bash
# The two full Table II sweeps (configs/sweep/paper-table2.json: 36 configurations, 50 epochs,
# "paper"/random and body/trajectory) on the simulated pool, in the background, through
# scripts/sweep_pool.sh. Prints the process id and the log; the log ends with the wall times,
# also written to OUT/sweep-<tag>/wall_time_s and OUT/wall_time_s. Finished trials in OUT are
# reused, so after an interruption the same command resumes.
#   bash scripts/sweep_full.sh [OUT]        (default out/sweep_full)
# Environment as scripts/sweep_pool.sh (TABLES, JOBS default 2, SET, W).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sweep_full}
mkdir -p "$out"
export JOBS=${JOBS:-2}
nohup nice -n 10 bash scripts/sweep_pool.sh "$out" > "$out/tables.md" 2> "$out/log.txt" < /dev/null &
echo "sweep_full: pid $!, tables in $out/tables.md, progress and wall times in $out/log.txt"
