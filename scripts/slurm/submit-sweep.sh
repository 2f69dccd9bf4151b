#!/usr/bin/env bash
# Submits a `wavedir sweep` to Slurm: an array job of N shards (scripts/slurm/sweep-array.sbatch,
# task K runs --shard K/N into OUT/shard-K) and a merge job that starts when every shard has
# succeeded (--dependency=afterok) and writes the combined table to OUT (sweep.json, sweep.csv,
# sweep.md, trials/). Prints both job ids: "array <id>" and "merge <id>".
# Successive halving (sweep.search "halving", read from `wavedir sweep ... --plan`; needs jq):
# per rung R an array job (task K runs --rung R --shard K/N_R into OUT/rung-R/shard-K, N_R the
# smaller of N and the rung's most trials) and a merge job (`sweep merge --rung R`), each array
# after the previous rung's merge, each merge after its array (afterok), all submitted now.
# Prints "rung R array <id>" and "rung R merge <id>" per rung, then "merge <id>", the last one
# (it writes the table).
#   bash scripts/slurm/submit-sweep.sh -n N -o OUT [options] -- SWEEP_ARGS...
#   e.g. bash scripts/slurm/submit-sweep.sh -n 12 -o /shared/sweep -p compute -t 04:00:00 -- \
#          --config configs/sweep/paper-table2.json --input /shared/pool/traj_00.seg.csv ...
# Site options:
#   -n N          shards (array tasks); more shards than trials leaves the extra tasks idle
#   -o OUT        output folder on a file system every node sees (made absolute here)
#   -p PARTITION  partition (default: the cluster's default)
#   -t TIME       time limit per shard task, Slurm format (default: the partition's)
#   -c CPUS       CPUs per shard task (default 1: one trial at a time, one thread each; with
#                 more, the shard runs that many trials at once)
#   -w WAVEDIR    the wavedir binary (default ./build/apps/wavedir/wavedir, made absolute)
#   -A ACCOUNT    account to charge
#   -x "ARGS"     any further sbatch arguments, for every job (e.g. "--qos=short --mem=2G")
# Paths among SWEEP_ARGS are used as given: give absolute paths or submit from a shared folder
# (the jobs start in the submit directory).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
n="" out="" partition="" time_limit="" cpus=1 wavedir=./build/apps/wavedir/wavedir account="" extra=""
usage() { sed -n '2,26p' "$0" >&2; exit 2; }
while getopts "n:o:p:t:c:w:A:x:h" opt; do
  case $opt in
    n) n=$OPTARG ;;
    o) out=$OPTARG ;;
    p) partition=$OPTARG ;;
    t) time_limit=$OPTARG ;;
    c) cpus=$OPTARG ;;
    w) wavedir=$OPTARG ;;
    A) account=$OPTARG ;;
    x) extra=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
[ -n "$n" ] && [ -n "$out" ] || usage
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "submit-sweep: -n must be a positive integer, got '$n'" >&2; exit 2; }
[ -x "$wavedir" ] || { echo "submit-sweep: $wavedir is not an executable wavedir binary (-w)" >&2; exit 2; }
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
wavedir=$(cd "$(dirname "$wavedir")" && pwd)/$(basename "$wavedir")

common=(--parsable)
[ -n "$partition" ] && common+=(--partition="$partition")
[ -n "$time_limit" ] && common+=(--time="$time_limit")
[ -n "$account" ] && common+=(--account="$account")
read -r -a extra_args <<< "$extra"
common+=("${extra_args[@]}")

# The plan: halving is submitted rung by rung (its rungs and their sizes are known now).
plan=$("$wavedir" sweep "$@" --plan) || { echo "submit-sweep: the sweep's config is refused (above)" >&2; exit 2; }
if grep -q '"search": "halving"' <<< "$plan"; then
  command -v jq >/dev/null || { echo "submit-sweep: halving needs jq to read the plan" >&2; exit 2; }
  rungs=$(jq '.rungs | length' <<< "$plan")
  previous=""
  for r in $(seq 1 "$rungs"); do
    trials=$(jq ".rungs[$((r - 1))].trials" <<< "$plan")
    tasks=$((trials < n ? trials : n))
    after=()
    [ -n "$previous" ] && after=(--dependency="afterok:$previous")
    array_id=$(sbatch "${common[@]}" "${after[@]}" --array="1-$tasks" --cpus-per-task="$cpus" \
      --output="$out/logs/rung-$r-shard-%a.log" "$here/sweep-array.sbatch" --rung "$r" "$out" "$wavedir" "$@")
    array_id=${array_id%%;*}
    merge_id=$(sbatch "${common[@]}" --job-name="wavedir-sweep-merge-rung-$r" --cpus-per-task=1 \
      --dependency="afterok:$array_id" --output="$out/logs/merge-rung-$r.log" \
      --wrap "$(printf '%q ' "$wavedir" sweep merge --rung "$r" --out "$out") > $(printf '%q' "$out/merge-rung-$r.json")")
    merge_id=${merge_id%%;*}
    echo "rung $r array $array_id"
    echo "rung $r merge $merge_id"
    previous=$merge_id
  done
  echo "merge $previous"
  exit 0
fi

array_id=$(sbatch "${common[@]}" --array="1-$n" --cpus-per-task="$cpus" --output="$out/logs/shard-%a.log" \
  "$here/sweep-array.sbatch" "$out" "$wavedir" "$@")
array_id=${array_id%%;*}
shards=()
for k in $(seq 1 "$n"); do shards+=("$out/shard-$k"); done
merge_id=$(sbatch "${common[@]}" --job-name=wavedir-sweep-merge --cpus-per-task=1 --dependency="afterok:$array_id" \
  --output="$out/logs/merge.log" --wrap "$(printf '%q ' "$wavedir" sweep merge --out "$out" "${shards[@]}") > $(printf '%q' "$out/merge.json")")
merge_id=${merge_id%%;*}
echo "array $array_id"
echo "merge $merge_id"
