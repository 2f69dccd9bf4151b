#!/usr/bin/env bash
# One task of a `wavedir sweep` array job: task K of N runs `--shard K/N` into OUT/shard-K; with
# --rung R (successive halving across jobs), shard K/N of rung R, which wavedir writes into
# OUT/rung-R/shard-K (OUT holds the merges of the earlier rungs).
# Submitted by scripts/slurm/submit-sweep.sh (which also submits the merges); by hand:
#   sbatch --array=1-N scripts/slurm/sweep-array.sbatch [--rung R] OUT WAVEDIR SWEEP_ARGS...
# OUT and WAVEDIR must be paths every node sees (a shared file system). SWEEP_ARGS are the
# sweep's own arguments (--config, --input or --data, --set ...), without --out, --shard, --jobs.
# One CPU per task: the trials of a shard run one at a time, one thread each (--jobs follows
# SLURM_CPUS_PER_TASK when the site gives a task more). A rerun of a task resumes its shard.
#SBATCH --job-name=wavedir-sweep
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
set -euo pipefail
rung=""
if [ "${1:-}" = "--rung" ]; then
  rung=$2
  shift 2
fi
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep-array.sbatch: submit as an array job: sbatch --array=1-N $0 [--rung R] OUT WAVEDIR SWEEP_ARGS..." >&2
  exit 2
fi
out=$1
wavedir=$2
shift 2
k=$SLURM_ARRAY_TASK_ID
n=${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}
mkdir -p "$out"
if [ -n "$rung" ]; then
  mkdir -p "$out/rung-$rung"
  exec "$wavedir" sweep "$@" --rung "$rung" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out" \
    > "$out/rung-$rung/shard-$k.json"
fi
exec "$wavedir" sweep "$@" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k" > "$out/shard-$k.json"
