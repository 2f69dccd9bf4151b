#!/usr/bin/env bash
# Peak memory (max RSS, KiB) of window and train as their input grows: one simulated pool log
# repeated K times in time, cleaned, segmented, windowed (the paper's n = 10, 26 features) and
# trained on for one epoch (the paper's LSTM). Both hold their whole input: the figures grow
# with the rows (docs/design.md §4, "Memory").
#   bash scripts/bench_memory_growth.sh [K1 K2 ...]   (default 4 16; needs /usr/bin/time; WAVEDIR_BIN=path)
set -euo pipefail
cd "$(dirname "$0")/.."
W=${WAVEDIR_BIN:-./build/apps/wavedir/wavedir}  # or another build
copies=("$@")
[ $# -eq 0 ] && copies=(4 16)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
$W --log-level error simulate --config configs/sim/pool.json --out "$dir/sim" >/dev/null
python3 - "$dir" "${copies[@]}" <<'PY'
import sys, csv
d, ks = sys.argv[1], [int(k) for k in sys.argv[2:]]
rows = list(csv.reader(open(f"{d}/sim/traj_00.csv")))
header, body = rows[0], rows[1:]
span = float(body[-1][0]) - float(body[0][0]) + 0.025
for k in ks:
    with open(f"{d}/long_{k}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for c in range(k):
            for r in body:
                w.writerow([repr(float(r[0]) + c * span)] + r[1:])
PY
echo "| input rows | windows (train + test) | window max RSS (KiB) | train max RSS (KiB) |"
echo "|---|---|---|---|"
for k in "${copies[@]}"; do
  $W --log-level error clean --config configs/clean/pool.json --input "$dir/long_$k.csv" --out "$dir/c_$k.csv" >/dev/null
  $W --log-level error segment --config configs/segment/pool.json --input "$dir/c_$k.csv" --out "$dir/s_$k.csv" >/dev/null
  rows=$(($(wc -l < "$dir/s_$k.csv") - 1))
  wrss=$( { /usr/bin/time -f "%M" $W --log-level error window --config configs/window/paper-n10.json --input "$dir/s_$k.csv" \
            --out "$dir/w_$k" >"$dir/w_$k.json"; } 2>&1 | tail -1)
  windows=$(/usr/bin/python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['counts']; print(m['windows']['total'])" "$dir/w_$k.json" 2>/dev/null || echo "?")
  trss=$( { /usr/bin/time -f "%M" $W --log-level error train --config configs/train/paper-lstm.json --set train.epochs=1 \
            --data "$dir/w_$k" --out "$dir/m_$k.safetensors" >/dev/null; } 2>&1 | tail -1)
  echo "| $rows | $windows | $wrss | $trss |"
done
