#!/usr/bin/env bash
# The spectral estimate's concentration for eval.fuse (docs/metrics.md "Fused estimate"): runs
# `spectral --mode vessel` (60 s windows every 30 s) on the first 80 segmented TRAINING logs of
# the generalization study (scripts/sea_generalization.sh OUT: OUT/train/traj_*.seg.csv, never
# the test logs), takes each unflagged window's error against its log's wave_dir_deg at the
# window's centre and fits (1 - w) VonMises(0, kappa) + w Uniform by EM (the concentration by
# bisection on A(kappa) = I1/I0), printing kappa and w: the defaults of eval.fuse.kappa and
# eval.fuse.outlier.
#   bash scripts/spectral_fuse_kappa.sh OUT [WAVEDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
W=${2:-build/apps/wavedir/wavedir}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for f in $(ls "$out"/train/traj_*.seg.csv | head -80); do
  b=$(basename "$f" .seg.csv)
  $W spectral --set spectral.mode=vessel --set spectral.window_s=60 --set spectral.step_s=30 --input "$f" \
    --report "$tmp/$b.json" --series "$tmp/$b.csv" >/dev/null 2>&1 || true  # a log too short for one segment has none
  [ -f "$tmp/$b.csv" ] && echo "$f $tmp/$b.csv"
done >"$tmp/pairs"
/usr/bin/python3 - "$tmp/pairs" <<'PY'
import bisect, csv, math, sys
import numpy as np
errs, logs = [], 0
for line in open(sys.argv[1]):
    seg, series = line.split()
    t, truth = [], []
    for r in csv.DictReader(open(seg)):
        t.append(float(r["time"])); truth.append(float(r["wave_dir_deg"]))
    logs += 1
    for r in csv.DictReader(open(series)):
        if r["flag"] or not r["dir_from_deg"]:
            continue
        i = min(len(t) - 1, bisect.bisect_left(t, float(r["time"]) + 30.0))
        errs.append(math.radians((float(r["dir_from_deg"]) - truth[i] + 180.0) % 360.0 - 180.0))
e = np.array(errs)
theta = np.linspace(0.0, np.pi, 20001)
def mean_resultant(k):  # A(k) = I1(k) / I0(k), by quadrature of exp(k (cos - 1))
    w = np.exp(k * (np.cos(theta) - 1.0)); return np.trapz(w * np.cos(theta), theta) / np.trapz(w, theta)
def log_i0(k):
    return k + math.log(np.trapz(np.exp(k * (np.cos(theta) - 1.0)), theta) / math.pi)
k, w = 5.0, 0.1
for _ in range(300):
    vm = np.exp(k * np.cos(e) - math.log(2 * math.pi) - log_i0(k))
    r = (1 - w) * vm / ((1 - w) * vm + w / (2 * math.pi))
    w = 1.0 - r.mean()
    target = (r * np.cos(e)).sum() / r.sum()
    lo, hi = 1e-3, 1e4
    for _ in range(80):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if mean_resultant(mid) < target else (lo, mid)
    k = math.sqrt(lo * hi)
print(f"{len(e)} unflagged windows on {logs} logs with a series; median abs error {math.degrees(np.median(np.abs(e))):.2f} deg")
print(f"kappa {k:.1f}, outlier share {w:.3f}")
PY
