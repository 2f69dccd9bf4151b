#!/usr/bin/env bash
# Peak memory (max RSS) of clean and segment on a simulated pool log repeated 1x and
# 8x in time: memory that does not grow with the log's length shows as equal figures.
#   bash scripts/bench_pipeline_memory.sh   (needs /usr/bin/time from Debian's `time` package)
set -euo pipefail
cd "$(dirname "$0")/.."
W=./build/apps/wavedir/wavedir
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
$W simulate --config configs/sim/pool.json --out "$dir/sim" >/dev/null
# One long log: traj_00 repeated with shifted time, so the length is the only change.
python3 - "$dir" <<'PY'
import sys, csv
d = sys.argv[1]
rows = list(csv.reader(open(f"{d}/sim/traj_00.csv")))
header, body = rows[0], rows[1:]
span = float(body[-1][0]) - float(body[0][0]) + 0.025
for copies in (1, 8):
    with open(f"{d}/long_{copies}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for k in range(copies):
            for r in body:
                w.writerow([repr(float(r[0]) + k * span)] + r[1:])
PY
echo "| rows | clean max RSS (KiB) | segment max RSS (KiB) |"
echo "|---|---|---|"
for copies in 1 8; do
  rows=$(($(wc -l < "$dir/long_$copies.csv") - 1))
  c=$( { /usr/bin/time -f "%M" $W clean --input "$dir/long_$copies.csv" --out "$dir/c.csv" >/dev/null; } 2>&1 | tail -1)
  s=$( { /usr/bin/time -f "%M" $W segment --input "$dir/c.csv" --out "$dir/s.csv" >/dev/null; } 2>&1 | tail -1)
  echo "| $rows | $c | $s |"
done
