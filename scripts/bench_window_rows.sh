#!/usr/bin/env bash
# Input rows per second of `wavedir window` as a whole process (docs/performance.md, "Data
# pipeline"), two builds side by side in one run: the randomized sea logs of
# configs/sim/sea-random.json (TRAJECTORIES of them), cleaned and segmented with the sea presets
# as scripts/sea_generalization.sh does, then windowed as that study does (body features, 10 s
# windows at 5 Hz, gap_factor 3) with the index layout. BASE and NEW alternate for ROUNDS rounds
# and the best round of each counts (the least disturbed by other jobs on a shared machine): wall
# time and CPU time (user + sys). The window files of the two builds are compared byte for byte,
# and their reports' inputs (paths, SHA-256, rows) and results too (their timings differ).
# usage: bash scripts/bench_window_rows.sh BASE_BUILD_DIR NEW_BUILD_DIR [ROUNDS] [TRAJECTORIES]
#   each build dir with apps/wavedir/wavedir; ROUNDS default 5, TRAJECTORIES default 60 (of
#   the config's 220: about 0.43 M segmented rows, 290 MB). DATA=DIR keeps the logs there and
#   reuses them on the next run (default: a temporary folder, removed at the end).
set -euo pipefail
cd "$(dirname "$0")/.."
base=$1 new=$2 rounds=${3:-5} trajectories=${4:-60}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
data=${DATA:-$dir/data}
W=$new/apps/wavedir/wavedir
if [ ! -f "$data/sim/truth.json" ]; then
  rm -rf "$data/sim"
  "$W" simulate --config configs/sim/sea-random.json --set simulate.randomize.trajectories="$trajectories" \
    --out "$data/sim" >/dev/null 2>&1
fi
inputs=()
for log in "$data"/sim/traj_*.csv; do
  b=$(basename "$log" .csv)
  if [ ! -f "$data/$b.seg.csv" ]; then
    # A trajectory that keeps no row (station keeping: stationary throughout) has no segments.
    "$W" clean --config configs/clean/sea.json --input "$log" --out "$data/$b.clean.csv" >/dev/null 2>&1 &&
      "$W" segment --config configs/segment/sea.json --input "$data/$b.clean.csv" --out "$data/$b.seg.csv" \
        --report "$data/$b.seg.json" >/dev/null 2>&1 || continue
  fi
  inputs+=(--input "$data/$b.seg.csv")
done
keys=(--config configs/window/body-trajectory.json --set window.duration_s=10 --set window.rate_hz=5
  --set window.gap_factor=3 --set window.layout=index)
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "logs: $((${#inputs[@]} / 2)) segmented logs of configs/sim/sea-random.json ($trajectories trajectories), $(du -ch "$data"/*.seg.csv | tail -1 | cut -f1)"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
TIMEFORMAT='%3R %3U %3S'  # bash's time: wall, user, sys in ms
for round in $(seq "$rounds"); do
  for side in base new; do
    b=$base; [ "$side" = new ] && b=$new
    { time "$b/apps/wavedir/wavedir" window "${keys[@]}" "${inputs[@]}" --out "$dir/w-$side" >"$dir/r-$side.json" 2>/dev/null; } \
      2>"$dir/t-$side-$round"
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
for f in train test; do
  cmp -s "$dir/w-base/$f.safetensors" "$dir/w-new/$f.safetensors" && echo "$f.safetensors: byte-identical" ||
    echo "$f.safetensors: DIFFERS"
done
python3 - "$dir" "$rounds" "$data" <<'PY'
import glob, json, sys
d, rounds, data = sys.argv[1], int(sys.argv[2]), sys.argv[3]
reports = {side: json.load(open(f"{d}/r-{side}.json")) for side in ("base", "new")}
for key in ("inputs", "results"):
    same = reports["base"][key] == reports["new"][key]
    print(f"report {key}: {'the same' if same else 'DIFFER'}")
# The window stage's input rows: the segmented rows (its report counts the rows after resampling).
rows = 0
for path in glob.glob(f"{data}/*.seg.csv"):
    with open(path, "rb") as f:
        rows += sum(1 for _ in f) - 1
print()
print("| build | input rows | best wall s | best CPU s (user + sys) | rows/s (CPU) | CPU s, every round | load_s (last round) |")
print("|---|---:|---:|---:|---:|---|---:|")
for side in ("base", "new"):
    wall, cpu = [], []
    for r in range(1, rounds + 1):
        e, u, s = map(float, open(f"{d}/t-{side}-{r}").read().split()[-3:])
        wall.append(e)
        cpu.append(u + s)
    load = reports[side]["timings"].get("load_s", 0.0)
    print(f"| {side} | {rows:,} | {min(wall):.3f} | {min(cpu):.3f} | {rows / min(cpu):,.0f} | "
          f"{', '.join(f'{c:.3f}' for c in cpu)} | {load:.2f} |")
PY
