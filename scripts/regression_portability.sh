#!/usr/bin/env bash
# How far a portable build (-DWAVEDIR_NATIVE=OFF) lands from a native one on the regression
# suite's pipeline (docs/regression.md): runs tests/regression/run_pipeline.sh with both
# binaries and compares every report at zero tolerance; prints, per report, each number that
# differs (pointer, kind, native, portable, relative change) and the largest changes per kind.
#   bash scripts/regression_portability.sh NATIVE_BUILD_DIR PORTABLE_BUILD_DIR [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
native=$(cd "$1" && pwd)/apps/wavedir/wavedir
portable=$(cd "$2" && pwd)/apps/wavedir/wavedir
mkdir -p "${3:-out/portability}"
out=$(cd "${3:-out/portability}" && pwd)
bash tests/regression/run_pipeline.sh "$native" "$out/native" 2>"$out/native.log"
bash tests/regression/run_pipeline.sh "$portable" "$out/portable" 2>"$out/portable.log"
zero=$out/zero-tolerances.json
echo '{"defaults": {"metric": {"abs": 0, "rel": 0}, "loss": {"abs": 0, "rel": 0}, "value": {"abs": 0, "rel": 0}}}' >"$zero"
for report in "$out"/native/reports/*.json; do
  name=$(basename "$report")
  "$native" check --new "$out/portable/reports/$name" --baseline "$report" --tolerances "$zero" \
    >"$out/diff_$name" 2>/dev/null || true
  jq -r --arg name "$name" '.results.findings[] | select(.verdict != "ok")
    | [$name, .pointer, .kind, (.baseline|tostring), (.new|tostring), (.relative_change|tostring)] | @tsv' "$out/diff_$name"
done
echo "per report and kind: largest |relative change|, largest |change|, numbers that differ / compared:"
for d in "$out"/diff_*.json; do
  jq -r --arg name "$(basename "$d" .json | sed 's/^diff_//')" '.results.findings | group_by(.kind)[]
    | [$name, .[0].kind, ([.[] | (.relative_change // 0) | fabs] | max | tostring),
       ([.[] | (.change // 0) | fabs] | max | tostring),
       ([.[] | select(.verdict != "ok")] | length | tostring) + "/" + (length | tostring)] | @tsv' "$d"
done
