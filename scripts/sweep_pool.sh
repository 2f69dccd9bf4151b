#!/usr/bin/env bash
# The paper's Table II (`wavedir sweep`, configs/sweep/paper-table2.json) on the simulated pool,
# for the "paper" features under the random split and the "body" features under the trajectory
# split: simulates, cleans and segments as scripts/pool_learning.sh does, then runs one sweep per
# table on the segmented logs (the sweep windows them once per n) and prints the Markdown
# tables; the wall time of each table goes to stderr and OUT/sweep-<tag>/wall_time_s, the whole
# run's to OUT/wall_time_s.
#   bash scripts/sweep_pool.sh [OUT]
# Environment: CONFIG (default configs/sweep/paper-table2.json), JOBS (default 2),
#   TABLES (default "paper:random body:trajectory"), SET (extra --set arguments for sweep),
#   W (the wavedir binary, default ./build/apps/wavedir/wavedir).
# A rerun with the same OUT reuses the simulated logs, the window sets and the finished trials.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sweep_pool}
W=${W:-./build/apps/wavedir/wavedir}
CONFIG=${CONFIG:-configs/sweep/paper-table2.json}
JOBS=${JOBS:-2}
TABLES=${TABLES:-"paper:random body:trajectory"}
read -r -a set_args <<< "${SET:-}"
start=$(date +%s)
source scripts/pool_segments.sh
pool_segments "$out"
for table in $TABLES; do
  features=${table%%:*}
  split=${table##*:}
  tag="$features-$split"
  t0=$(date +%s)
  $W sweep --config "$CONFIG" --set window.features="$features" --set window.split.method="$split" \
    --set window.standardize=train "${set_args[@]}" "${inputs[@]}" --out "$out/sweep-$tag" --jobs "$JOBS" >/dev/null
  echo "## features \"$features\", split $split"
  echo
  sed -n '/^| Sequence size/,/^$/p' "$out/sweep-$tag/sweep.md"
  wall=$(( $(date +%s) - t0 ))
  echo "$wall" > "$out/sweep-$tag/wall_time_s"
  echo "$tag: $wall s" >&2
done
wall=$(( $(date +%s) - start ))
echo "$wall" > "$out/wall_time_s"
echo "wall time: $wall s" >&2
