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
# One eval per log (a log without a window, too short or never steady, is left out), with outlier
# share 0: each prediction's confidence is then A(mean kappa) alone, which the fit inverts.
for f in "$logs"/traj_*.csv; do
  b=$(basename "$f" .csv)
  [ -f "$out/$b.csv" ] || $W eval "${models[@]}" --data "$f" --set eval.ensemble.outlier=0 --report "$out/$b.json" \
    --predictions "$out/$b.csv" >/dev/null 2>&1 || echo "$b: no window (too short or never steady)" >&2
done
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, sys
import numpy as np
from scipy.special import i0e, i1e
from scipy.stats import vonmises
rows = [r for path in sorted(glob.glob(f"{sys.argv[1]}/traj_*.csv")) for r in csv.DictReader(open(path))]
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
print(f"{len(err)} windows of the logs in {sys.argv[1]}")
print(f"fitted: --set eval.ensemble.kappa_scale={scale:.3g} --set eval.ensemble.outlier={w:.3g}")
print("coverage (68 %% / 95 %% intervals hold), the members' mean kappa without outliers: %.1f / %.1f" % coverage(1.0, 0.0))
print("coverage with the fitted calibration (on these same logs): %.1f / %.1f" % coverage(scale, w))
PY
