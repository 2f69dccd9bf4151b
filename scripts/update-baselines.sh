#!/usr/bin/env bash
# Regenerates the regression suite's baselines (tests/regression/baselines/) from this build,
# recording REASON in each (wavedir check --update), and shows what changed.
#   bash scripts/update-baselines.sh "REASON" [BUILD_DIR]     (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
reason=${1:?usage: update-baselines.sh "REASON" [BUILD_DIR]}
build=${2:-build}
W=$build/apps/wavedir/wavedir
out=$build/regression-update
bash tests/regression/run_pipeline.sh "$PWD/$W" "$PWD/$out" 2>"$out.log"
mkdir -p tests/regression/baselines
for report in "$out"/reports/*.json; do
  name=$(basename "$report")
  # Prints the table of what moved against the old baseline (stderr), then rewrites it.
  echo "== $name" >&2
  $W check --new "$report" --baseline "tests/regression/baselines/$name" --tolerances tests/regression/tolerances.json \
    --update --reason "$reason" >/dev/null
done
git --no-pager diff --stat -- tests/regression/baselines/
