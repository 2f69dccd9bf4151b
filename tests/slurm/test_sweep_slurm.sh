#!/usr/bin/env bash
# ctest `slurm.sweep` (label slurm): configs/sweep/smoke.json submitted to a real one-node Slurm
# cluster (scripts/slurm/local-cluster.sh) through scripts/slurm/submit-sweep.sh as 3 shards plus
# the merge job; waits for both jobs and checks that the merged table (every row's id, params,
# seeds and metrics) equals an unsharded run's. Exit 77 (skipped) with a message only where
# slurm-wlm and munge cannot be installed. Stops only the daemons it started.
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

eval "$(bash "$src/scripts/slurm/local-cluster.sh" start)"
started=1
ids=$(cd "$tmp" && bash "$src/scripts/slurm/submit-sweep.sh" -n 3 -o "$tmp/cluster-out" -w "$W" -- "${args[@]}")
echo "$ids"
array=$(awk '$1 == "array" {print $2}' <<< "$ids")
merge=$(awk '$1 == "merge" {print $2}' <<< "$ids")
[ -n "$array" ] && [ -n "$merge" ] || { echo "FAIL: submit-sweep.sh did not print both job ids" >&2; exit 1; }

state() { scontrol -o show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n 's/^JobState=//p' | sort -u | tr '\n' ' '; }
for _ in $(seq 1 600); do
  s=$(state "$merge")
  case "$s" in
    *COMPLETED*) break ;;
    *FAILED*|*CANCELLED*|*TIMEOUT*|*NODE_FAIL*|*DEPENDENCY*)
      echo "FAIL: merge job $merge: $s (array $array: $(state "$array"))" >&2
      tail -n 30 "$tmp"/cluster-out/logs/*.log >&2 || true
      exit 1 ;;
  esac
  sleep 0.5
done
[[ "$(state "$merge")" == *COMPLETED* ]] || { echo "FAIL: merge job $merge did not finish in 5 minutes" >&2; exit 1; }
[[ "$(state "$array")" == "COMPLETED " ]] || { echo "FAIL: array job $array: $(state "$array")" >&2; exit 1; }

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
