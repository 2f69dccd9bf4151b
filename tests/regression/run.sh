#!/usr/bin/env bash
# The regression suite (ctest label `regression`, docs/regression.md): runs the small pipeline
# (run_pipeline.sh), validates every report against docs/schemas/, and checks each against its
# committed baseline in tests/regression/baselines/ with tests/regression/tolerances.json.
#   bash tests/regression/run.sh WAVEDIR_BINARY VALIDATE_REPORTS_BINARY OUT
set -euo pipefail
W=$1
validate=$2
out=$3
here=$(cd "$(dirname "$0")" && pwd)
bash "$here/run_pipeline.sh" "$W" "$out" 2>"$out.pipeline.log" || { cat "$out.pipeline.log" >&2; exit 1; }
"$validate" "$out"/reports/*.json
failed=0
for report in "$out"/reports/*.json; do
  name=$(basename "$report")
  echo "== $name" >&2
  status=0
  "$W" check --new "$report" --baseline "$here/baselines/$name" --tolerances "$here/tolerances.json" \
    --report "$out/diff_$name" >/dev/null || status=$?
  if [ "$status" -ne 0 ]; then
    echo "regression: $name (exit $status)" >&2
    failed=1
  fi
done
missing=0
for baseline in "$here"/baselines/*.json; do
  [ -f "$out/reports/$(basename "$baseline")" ] || { echo "regression: no report for baseline $(basename "$baseline")" >&2; missing=1; }
done
"$validate" "$out"/diff_*.json
[ "$failed" -eq 0 ] && [ "$missing" -eq 0 ] && echo "regression suite: every report within its baseline's tolerances" >&2
exit $((failed | missing))
