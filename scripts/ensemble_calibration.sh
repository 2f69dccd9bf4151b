#!/usr/bin/env bash
# The calibration of an ensemble of von_mises models (docs/metrics.md "Ensembles"): eval of the
# ensemble over held-out logs (seas none of its members trained or was calibrated on, e.g.
# configs/sim/sea-test-large.json's, never the test set the result is reported on), then the
# concentration scale and outlier share that maximize the likelihood of its errors under
# (1 - w) VonMises(scale x the members' mean kappa) + w Uniform; prints the two --set values for
# eval and predict and the coverage before and after on these logs. Needs python3-scipy.
#   bash scripts/ensemble_calibration.sh OUT LOGS_DIR MODEL.safetensors MODEL.safetensors ...
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: ensemble_calibration.sh OUT LOGS_DIR MODEL MODEL ...}
logs=${2:?usage: ensemble_calibration.sh OUT LOGS_DIR MODEL MODEL ...}
shift 2
[ $# -ge 2 ] || { echo "ensemble_calibration.sh: an ensemble needs two models or more" >&2; exit 2; }
W=${W:-./build/apps/wavedir/wavedir}
mkdir -p "$out"
models=()
for m in "$@"; do models+=(--model "$m"); done
# Logs without a window (too short, never steady) are left out, one eval each to find them.
data=()
for f in "$logs"/traj_*.csv; do
  b=$(basename "$f" .csv)
  [ -f "$out/$b.ok" ] || { $W eval "${models[@]}" --data "$f" --report "$out/$b.json" >/dev/null 2>&1 && touch "$out/$b.ok" || true; }
  [ -f "$out/$b.ok" ] && data+=(--data "$f")
done
# Outlier share 0: each prediction's confidence is then A(mean kappa) alone, which the fit inverts.
[ -f "$out/ensemble.csv" ] || $W eval "${models[@]}" "${data[@]}" --set eval.ensemble.outlier=0 --report "$out/ensemble.json" \
  --predictions "$out/ensemble.csv" >/dev/null
/usr/bin/python3 - "$out/ensemble.csv" <<'PY'
import csv, json, sys
import numpy as np
from scipy.special import i0e, i1e
from scipy.stats import vonmises
rows = list(csv.DictReader(open(sys.argv[1])))
err = np.radians(np.array([float(r["rel_pred_deg"]) - float(r["rel_true_deg"]) for r in rows]))
err = (err + np.pi) % (2 * np.pi) - np.pi
conf = np.array([float(r["confidence"]) for r in rows])
# A(kappa) = I1 / I0 is increasing: invert it on a grid.
grid = np.exp(np.linspace(np.log(1e-4), np.log(1e5), 20000))
kappa = np.interp(np.clip(conf, 0.0, i1e(grid[-1]) / i0e(grid[-1])), i1e(grid) / i0e(grid), grid)
def loglik(scale, w):
    k = scale * kappa
    vm = np.exp(k * (np.cos(err) - 1.0)) / (2 * np.pi * i0e(k))
    return np.log((1 - w) * vm + w / (2 * np.pi)).sum()
def fit(scales, ws):
    return max((loglik(s, w), s, w) for s in scales for w in ws)
_, s0, w0 = fit(np.exp(np.linspace(np.log(0.2), np.log(5.0), 41)), np.linspace(0.0, 0.5, 26))
_, scale, w = fit(s0 * np.exp(np.linspace(-0.1, 0.1, 21)), np.clip(np.linspace(w0 - 0.02, w0 + 0.02, 21), 0.0, 0.999))
def coverage(scale, w):
    k = scale * kappa
    inside = (1 - w) * (vonmises.cdf(np.abs(err), k) - vonmises.cdf(-np.abs(err), k)) + w * np.abs(err) / np.pi
    return 100 * np.mean(inside <= 0.68), 100 * np.mean(inside <= 0.95)
print(f"{len(err)} windows of {sys.argv[1]}")
print(f"fitted: --set eval.ensemble.kappa_scale={scale:.3g} --set eval.ensemble.outlier={w:.3g}")
print("coverage (68 %% / 95 %% intervals hold), the members' mean kappa without outliers: %.1f / %.1f" % coverage(1.0, 0.0))
print("coverage with the fitted calibration (on these same logs): %.1f / %.1f" % coverage(scale, w))
PY
