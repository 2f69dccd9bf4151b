#!/usr/bin/env bash
# ctest `slurm.sweep` (label slurm): configs/sweep/smoke.json submitted to a real one-node Slurm
# cluster (scripts/slurm/local-cluster.sh) through scripts/slurm/submit-sweep.sh as 3 shards plus
# the merge job; waits for both jobs and checks that the merged table (every row's id, params,
# seeds and metrics) equals an unsharded run's. The same config as successive halving (4 epochs,
# eta 2: 3 rungs), submitted at the same time as 3 rungs of up to 3 shards and their merges,
# chained: the last merge's table (metrics, epochs, partial flags, rungs) equals the one-process
# halving run's. Exit 77 (skipped) with a message only where slurm-wlm and munge cannot be
# installed. Stops only the daemons it started.
#   bash tests/slurm/test_sweep_slurm.sh WAVEDIR_BINARY
set -euo pipefail
W=$(realpath "$1")
src=$(cd "$(dirname "$0")/../.." && pwd)
if ! bash "$src/scripts/slurm/local-cluster.sh" install; then
  echo "SKIP: slurm-wlm and munge cannot be installed here; the Slurm test needs them" >&2
  exit 77
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the one-node cluster runs as root (SlurmUser=root)" >&2
  exit 77
fi
tmp=$(mktemp -d /tmp/wavedir-slurm-test-XXXXXX)
export WAVEDIR_SLURM_DIR=$tmp/cluster
export WAVEDIR_SLURM_PORT=${WAVEDIR_SLURM_PORT:-6937}
started=0
cleanup() {
  [ "$started" = 1 ] && bash "$src/scripts/slurm/local-cluster.sh" stop || true
  rm -rf "$tmp"
}
trap cleanup EXIT

# The segmented pool-small logs.
"$W" simulate --config "$src/configs/sim/pool-small.json" --out "$tmp/sim" >/dev/null 2>&1
inputs=()
for log in "$tmp"/sim/traj_*.csv; do
  name=$(basename "$log" .csv)
  "$W" clean --config "$src/configs/clean/pool.json" --input "$log" --out "$tmp/$name.c.csv" >/dev/null 2>&1
  "$W" segment --config "$src/configs/segment/pool.json" --input "$tmp/$name.c.csv" --out "$tmp/$name.s.csv" >/dev/null 2>&1
  inputs+=(--input "$tmp/$name.s.csv")
done
args=(--config "$src/configs/sweep/smoke.json" "${inputs[@]}")

"$W" sweep "${args[@]}" --out "$tmp/local" >/dev/null 2>&1
halving=("${args[@]}" --set train.epochs=4 --set sweep.search=halving --set sweep.halving.eta=2)
"$W" sweep "${halving[@]}" --out "$tmp/local-halving" >/dev/null 2>&1

eval "$(bash "$src/scripts/slurm/local-cluster.sh" start)"
started=1
ids=$(cd "$tmp" && bash "$src/scripts/slurm/submit-sweep.sh" -n 3 -o "$tmp/cluster-out" -w "$W" -- "${args[@]}")
echo "$ids"
array=$(awk '$1 == "array" {print $2}' <<< "$ids")
merge=$(awk '$1 == "merge" {print $2}' <<< "$ids")
[ -n "$array" ] && [ -n "$merge" ] || { echo "FAIL: submit-sweep.sh did not print both job ids" >&2; exit 1; }
start=$(date +%s.%N)
hids=$(cd "$tmp" && bash "$src/scripts/slurm/submit-sweep.sh" -n 3 -o "$tmp/cluster-halving" -w "$W" -- "${halving[@]}")
echo "$hids"
hmerge=$(awk '$1 == "merge" {print $2}' <<< "$hids")
[ "$(grep -c '^rung [0-9]* array ' <<< "$hids")" -eq 3 ] && [ -n "$hmerge" ] ||
  { echo "FAIL: submit-sweep.sh did not submit 3 rungs and their merges" >&2; exit 1; }

state() { scontrol -o show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n 's/^JobState=//p' | sort -u | tr '\n' ' '; }
# Waits for job $1 (its logs in folder $2) to complete; fails on any other end.
wait_job() {
  local s
  for _ in $(seq 1 600); do
    s=$(state "$1")
    case "$s" in
      *COMPLETED*) return 0 ;;
      *FAILED*|*CANCELLED*|*TIMEOUT*|*NODE_FAIL*|*DEPENDENCY*)
        echo "FAIL: job $1: $s" >&2
        tail -n 30 "$2"/logs/*.log >&2 || true
        exit 1 ;;
    esac
    sleep 0.5
  done
  echo "FAIL: job $1 did not finish in 5 minutes" >&2
  exit 1
}
wait_job "$merge" "$tmp/cluster-out"
[[ "$(state "$array")" == "COMPLETED " ]] || { echo "FAIL: array job $array: $(state "$array")" >&2; exit 1; }
wait_job "$hmerge" "$tmp/cluster-halving"
halving_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
while read -r _ r _ id; do
  [[ "$(state "$id")" == "COMPLETED " ]] || { echo "FAIL: rung $r job $id: $(state "$id")" >&2; exit 1; }
done < <(grep '^rung ' <<< "$hids")

rows() { jq -S '[.results.table[] | {id, params, seeds, metrics}]' "$1"; }
if ! diff <(rows "$tmp/local/sweep.json") <(rows "$tmp/cluster-out/sweep.json") >/dev/null; then
  echo "FAIL: the merged table differs from the unsharded run's" >&2
  diff <(rows "$tmp/local/sweep.json") <(rows "$tmp/cluster-out/sweep.json") | head -20 >&2
  exit 1
fi
n=$(jq '.results.table | length' "$tmp/cluster-out/sweep.json")
[ "$n" -eq 4 ] || { echo "FAIL: $n rows, expected 4" >&2; exit 1; }
for k in 1 2 3; do
  [ -f "$tmp/cluster-out/shard-$k/sweep.json" ] || { echo "FAIL: shard $k wrote no sweep.json" >&2; exit 1; }
done
echo "slurm.sweep: 3 shards (array $array) merged by job $merge = the unsharded table ($n rows)"

hrows() { jq -S '[.results.table[] | {id, params, seeds, metrics, epochs, partial, trials_ok}]' "$1"; }
if ! diff <(hrows "$tmp/local-halving/sweep.json") <(hrows "$tmp/cluster-halving/sweep.json") >/dev/null; then
  echo "FAIL: the halving table of the chained rungs differs from the one-process run's" >&2
  diff <(hrows "$tmp/local-halving/sweep.json") <(hrows "$tmp/cluster-halving/sweep.json") | head -20 >&2
  exit 1
fi
if ! diff <(jq -S .results.halving "$tmp/local-halving/sweep.json") <(jq -S .results.halving "$tmp/cluster-halving/sweep.json") >/dev/null; then
  echo "FAIL: the rungs of the chained halving differ from the one-process run's" >&2
  exit 1
fi
# Rung 3 trains one configuration x 2 seeds: an array of 2 tasks, not 3.
[ -d "$tmp/cluster-halving/rung-3/shard-2" ] && [ ! -d "$tmp/cluster-halving/rung-3/shard-3" ] ||
  { echo "FAIL: rung 3 should have run as 2 shards" >&2; exit 1; }
partial=$(jq '[.results.table[] | select(.partial)] | length' "$tmp/cluster-halving/sweep.json")
echo "slurm.sweep: halving as 3 chained rungs (3, 3, 2 shards) and merges = the one-process table" \
  "(4 rows, $partial stopped early), submitted to done in ${halving_s} s"
