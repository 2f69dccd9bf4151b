#!/usr/bin/env bash
# One task of a `wavedir sweep` array job: task K of N runs `--shard K/N` into OUT/shard-K.
# Submitted by scripts/slurm/submit-sweep.sh (which also submits the merge); by hand:
#   sbatch --array=1-N scripts/slurm/sweep-array.sbatch OUT WAVEDIR SWEEP_ARGS...
# OUT and WAVEDIR must be paths every node sees (a shared file system). SWEEP_ARGS are the
# sweep's own arguments (--config, --input or --data, --set ...), without --out, --shard, --jobs.
# One CPU per task: the trials of a shard run one at a time, one thread each (--jobs follows
# SLURM_CPUS_PER_TASK when the site gives a task more). A rerun of a task resumes its shard.
#SBATCH --job-name=wavedir-sweep
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep-array.sbatch: submit as an array job: sbatch --array=1-N $0 OUT WAVEDIR SWEEP_ARGS..." >&2
  exit 2
fi
out=$1
wavedir=$2
shift 2
k=$SLURM_ARRAY_TASK_ID
n=${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}
mkdir -p "$out"
exec "$wavedir" sweep "$@" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k" > "$out/shard-$k.json"
