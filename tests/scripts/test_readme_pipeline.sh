#!/usr/bin/env bash
# ctest `scripts.readme_pipeline`: the first ```sh block under "## The pipeline" in README.md,
# run as written (only W points at the build being tested) from a copy of the repository's
# configs and datasets, so that the README's commands never drift from the CLI.
#   test_readme_pipeline.sh WAVEDIR SOURCE_DIR WORK_DIR
set -euo pipefail
W=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
ln -s "$src/configs" "$work/configs"
ln -s "$src/datasets" "$work/datasets"
block=$(awk '/^## The pipeline/ { inside = 1 } inside && /^```sh$/ { grab = 1; next } grab && /^```$/ { exit } grab { print }' "$src/README.md")
[ -n "$block" ] || { echo "readme_pipeline: no \`\`\`sh block under '## The pipeline' in README.md"; exit 1; }
grep -q '^W=build/apps/wavedir/wavedir$' <<<"$block" || { echo "readme_pipeline: the block no longer sets W=build/apps/wavedir/wavedir"; exit 1; }
script=$(sed "s|^W=build/apps/wavedir/wavedir\$|W='$W'|" <<<"$block")
cd "$work"
bash -euo pipefail -c "$script" > "$work/stdout.txt" 2> "$work/stderr.txt" || {
  echo "readme_pipeline: the README's pipeline failed:"; tail -20 "$work/stderr.txt"; exit 1; }
for f in data/pool/truth.json data/traj_02.seg.csv data/windows/test.safetensors data/lstm.safetensors data/eval.json \
         data/pred.csv data/raw_eval.json data/spectral.json data/live.csv; do
  [ -s "$f" ] || { echo "readme_pipeline: $f is missing or empty"; exit 1; }
done
# predict wrote its header and one line per row once a window was full.
[ "$(wc -l < data/live.csv)" -gt 100 ] || { echo "readme_pipeline: predict wrote $(wc -l < data/live.csv) lines"; exit 1; }
echo "readme_pipeline: every command of README.md's pipeline block ran"
