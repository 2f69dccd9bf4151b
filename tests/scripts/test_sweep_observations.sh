#!/usr/bin/env bash
# scripts/sweep_observations.py on a hand-built 36-row Table II whose answers are known: the
# metric is a sum of one term per key (n: 10 -> 1, 20 -> 2, 30 -> 1.5; hidden: 10 -> 2, 20 -> 1,
# 100 -> 3; layers: 1 -> 0, 5 -> 0.5) plus the lr term (H 10/20: 0.001 -> 0, 0.0001 -> 1; H 100
# the other way round), so every observation holds, with every pair won; then the lr term
# flipped at every H, so the fourth one fails. The medians by n (12 rows each: 1 + {3, 4, 3.5,
# 4.5, 2, 3, 2.5, 3.5, 5, 4, 5.5, 4.5}) are 3.75, 4.75 and 4.25.
#   test_sweep_observations.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
make_table() {  # $1: 1 when lr 0.001 should win at H 100 too
  /usr/bin/python3 - "$1" <<'PY'
import itertools, json, sys
flip = sys.argv[1] == "1"
rows = []
for n, h, l, lr in itertools.product([10, 20, 30], [10, 20, 100], [1, 5], [0.001, 0.0001]):
    lr_term = (0 if lr == 0.001 else 1) if (h != 100 or flip) else (1 if lr == 0.001 else 0)
    v = {10: 1, 20: 2, 30: 1.5}[n] + {10: 2, 20: 1, 100: 3}[h] + {1: 0, 5: 0.5}[l] + lr_term
    rows.append({"params": {"window.n": n, "train.model.hidden": h, "train.model.layers": l, "train.lr": lr},
                 "metrics": {"mape_pct": {"mean": v, "std": 0, "values": [v]}}})
print(json.dumps({"command": "sweep", "results": {"table": rows}}))
PY
}
make_table 0 > "$work/paper.json"
make_table 1 > "$work/flipped.json"
/usr/bin/python3 "$src/scripts/sweep_observations.py" "$work/paper.json" > "$work/paper.md"
/usr/bin/python3 "$src/scripts/sweep_observations.py" "$work/flipped.json" > "$work/flipped.md"
expect() {  # file, fixed string
  grep -qF -- "$2" "$1" || { echo "FAIL: $1 lacks: $2"; cat "$1"; exit 1; }
}
expect "$work/paper.md" "| n = 10 and n = 30 ahead of n = 20 | n 10 beats n 20 in 12 of 12 pairs, n 30 beats n 20 in 12 of 12 | yes |"
expect "$work/paper.md" "| 20 hidden units best | lowest mape_pct among H 10/20/100 in 12 groups: H 20: 12 | yes |"
expect "$work/paper.md" "| 1 layer not worse than 5 | 1 layer at or below 5 layers in 18 of 18 pairs (strictly below in 18) | yes |"
expect "$work/paper.md" "| lr 0.001 ahead of 0.0001 except at H 100 | 0.001 wins 12 of 12 pairs at H 10/20 and 0 of 6 at H 100 | yes |"
expect "$work/paper.md" "- median mape_pct by window.n: 10: 3.75, 20: 4.75, 30: 4.25"
expect "$work/flipped.md" "| lr 0.001 ahead of 0.0001 except at H 100 | 0.001 wins 12 of 12 pairs at H 10/20 and 6 of 6 at H 100 | no |"
# Not a sweep report: one clear error, non-zero exit.
echo '{"command": "train"}' > "$work/train.json"
if /usr/bin/python3 "$src/scripts/sweep_observations.py" "$work/train.json" 2> "$work/err.txt"; then
  echo "FAIL: a train report was accepted"; exit 1
fi
expect "$work/err.txt" "is not the report of \`wavedir sweep\`"
echo "sweep_observations: all checks passed"
