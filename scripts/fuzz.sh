#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, in build-fuzz/ beside the
# Release build) and runs each for a bounded time, printing its executions and what it found.
#   scripts/fuzz.sh [SECONDS_PER_TARGET (default 30)] [TARGET ...]   e.g. scripts/fuzz.sh 300 fuzz_csv
# Targets: fuzz_csv fuzz_csv_format fuzz_format fuzz_safetensors fuzz_checkpoint fuzz_config.
# The corpora grow in build-fuzz/corpus/TARGET (seeded from the repository's fixtures, configs and
# format files); a crash, hang (-timeout), leak or sanitizer report is kept in build-fuzz/findings/.
# Exit status 1 when any target found something. FUZZ_JOBS sets the build's parallelism,
# FUZZ_PARALLEL how many targets fuzz at once (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_csv fuzz_csv_format fuzz_format fuzz_safetensors fuzz_checkpoint fuzz_config)
build=${FUZZ_BUILD_DIR:-$src/build-fuzz}
CXX_FUZZ=${CXX_FUZZ:-$(command -v clang++ || command -v clang++-14 || true)}
if [ -z "$CXX_FUZZ" ]; then
  echo "fuzz.sh: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev, or scripts/install-deps.sh --fuzz)" >&2
  exit 2
fi

# -O1 -g1: fast enough to fuzz, line numbers in the sanitizers' reports. Only the fuzz targets
# and the library areas they link are built (no tests, apps or benchmarks). A FUZZ_BUILD_DIR
# configured with WAVEDIR_FUZZ=ON already (.ci/run's sanitizer build, which also builds the
# tests) is used as it is.
if ! grep -q '^WAVEDIR_FUZZ:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
  cmake -S "$src" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$CXX_FUZZ" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DWAVEDIR_FUZZ=ON -DWAVEDIR_BUILD_TESTS=OFF \
    -DWAVEDIR_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" -j"${FUZZ_JOBS:-$(nproc)}" --target fuzz_make_seeds "${targets[@]}"

# Seeds: the repository's own small files, plus the derived binary ones of make_seeds.
corpus=$build/corpus
findings=$build/findings
mkdir -p "$findings"
seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{csv,csv_format,format,config,safetensors,checkpoint}
"$build/tests/fuzz/fuzz_make_seeds" "$src" "$seeds"
cp "$src"/configs/formats/*.json "$seeds/format/"
for f in "$src"/configs/*/*.json; do cp "$f" "$seeds/config/$(basename "$(dirname "$f")")-$(basename "$f")"; done
printf '{"window": {"n": 10}}\n%%%%%%%%\nwindow.n=20\ntrain.lr=0.001\ntrain.model.type=mlp\n' >"$seeds/config/set.txt"
printf '\n%%%%%%%%\ncompare.models=[{"type": "lstm", "hidden": 8}]\nsweep.grid={"window.n": [10, 20]}\n' >"$seeds/config/set-json.txt"
# A format's seed: its name, then its source files (found among the fixtures) joined by %%%%.
for fmt in "$src"/configs/formats/*.json; do
  name=$(basename "$fmt")
  out="$seeds/csv_format/$name.txt"
  printf '%s\n' "$name" >"$out"
  first=1
  while IFS= read -r file; do
    if [ "$file" = log.csv ]; then path="$seeds/csv/sbg-canonical.csv"; else path=$(find "$src/tests/fixtures" -name "$file" | head -n 1); fi
    if [ -z "$path" ]; then rm -f "$out"; break; fi
    [ $first -eq 1 ] || printf '\n%%%%%%%%\n' >>"$out"
    head -c 4096 "$path" >>"$out"
    first=0
  done < <(jq -r '.sources[]?.file' "$fmt")  # a binary format (a built-in reader) has no sources
done

# run_target TARGET: fuzzes one target and writes its summary line to $build/TARGET.result.
run_target() {
  local target=$1 kind=${1#fuzz_} log=$build/$1.log start rc execs found artifact what
  mkdir -p "$corpus/$kind"
  start=$(date +%s)
  # -timeout: one input running longer than 10 s is a hang; -rss_limit_mb: memory that grows
  # without bound is a finding too. libFuzzer merges new inputs into the first corpus folder.
  set +e
  "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/$target-" "$corpus/$kind" "$seeds/$kind" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  if [ -z "$execs" ]; then execs=$(grep -o '#[0-9]*' "$log" | tail -n 1 | tr -d '#'); fi
  found="nothing"
  if [ $rc -ne 0 ]; then
    artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -n 1)
    what=$(grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|wavedir fuzz:|SUMMARY' "$log" || true)
    found="FINDING (exit $rc): ${what:-see $log}; input: ${artifact:-none}"
  fi
  echo "$target: ${execs:-0} executions in $(( $(date +%s) - start )) s, corpus $(find "$corpus/$kind" -type f | wc -l) inputs, found $found" \
    >"$build/$target.result"
}

# FUZZ_PARALLEL targets at a time (default: one per core), each fuzzing on one core.
parallel=${FUZZ_PARALLEL:-$(nproc)}
running=0
for target in "${targets[@]}"; do
  rm -f "$build/$target.result"
  if [ "$running" -ge "$parallel" ]; then
    wait -n
    running=$((running - 1))
  fi
  run_target "$target" &
  running=$((running + 1))
done
wait
status=0
for target in "${targets[@]}"; do
  if [ -f "$build/$target.result" ]; then cat "$build/$target.result"; else echo "$target: did not run"; status=1; fi
  grep -q 'found nothing$' "$build/$target.result" 2>/dev/null || status=1
done
echo "fuzz.sh: ${#targets[@]} targets, ${seconds} s each; logs in $build/*.log" >&2
exit $status
