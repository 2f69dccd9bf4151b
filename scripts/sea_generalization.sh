#!/usr/bin/env bash
# The generalization study, first rows (docs/generalization.md): the paper's LSTM with the
# heading-free body features on 10 s windows resampled to 5 Hz, trained on the randomized seas of
# configs/sim/sea-random.json (220 trajectories, 22.7 h), tested on seas it has never seen
# (configs/sim/sea-test.json: other seeds, 40 trajectories), beside `spectral --mode vessel` on the
# same test logs (60 s windows every 30 s) and the constant predictor. Cleaned and segmented with
# the sea presets; every window's truth is its log's `wave_dir_deg` (the dominant system).
# SEEDS (default "0"): the LSTM is trained once per seed, a row each and their mean and spread;
# VON_MISES=1 adds the same LSTM trained with train.loss von_mises (seed 0) and its interval
# coverage on the unseen seas, once as trained and once calibrated on held-out training logs
# (train.kappa_calibration); LONG_WINDOWS (e.g. "30 60") adds the seed-0 LSTM on windows of that
# many seconds; CAL_HIDDEN (e.g. "40") the calibrated model with that hidden size; SPECTRAL_WINDOWS
# (e.g. "30 60") the MLP on spectral features of such windows; OTHER_MODELS (e.g. "cnn
# transformer") those baselines on the 10 s windows; CAL_SEEDS (e.g. "1 2") the calibrated model
# with more seeds and their ensemble; SPECTRAL_SEEDS (e.g. "1 2") the spectral MLPs with more
# seeds; FUSE=1 eval.fuse's rows; STREAM_FUSE=1 the fused estimate in a stream (eval --causal).
# The randomized model is also scored on the pool
# (configs/sim/pool.json, the paper's setting). Prints Markdown tables; files go to OUT (5.9 GB
# by du -sh after a run: the logs, their cleaned and segmented copies, the windows).
#   nice -n 10 bash scripts/sea_generalization.sh [OUT]     (default out/sea_generalization)
#   SEEDS="0 1 2" VON_MISES=1 nice -n 10 bash scripts/sea_generalization.sh OUT
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sea_generalization}
W=${W:-./build/apps/wavedir/wavedir}
epochs=${EPOCHS:-50}

prepare() {  # NAME CONFIG: simulate, clean, segment; sets segs (--input pairs) and seg_files
  local name=$1 config=$2
  mkdir -p "$out/$name"
  if [ ! -f "$out/$name/sim/truth.json" ]; then
    rm -rf "$out/$name/sim"
    $W simulate --config "$config" --out "$out/$name/sim" >/dev/null
  fi
  segs=() seg_files=()
  for log in "$out/$name"/sim/traj_*.csv; do
    local base
    base=$(basename "$log" .csv)
    if [ ! -f "$out/$name/$base.seg.csv" ]; then
      # A trajectory that keeps no row (station keeping: stationary throughout) has no segments.
      if $W clean --config configs/clean/sea.json --input "$log" --out "$out/$name/$base.clean.csv" >/dev/null 2>&1 &&
        $W segment --config configs/segment/sea.json --input "$out/$name/$base.clean.csv" --out "$out/$name/$base.seg.csv" >/dev/null 2>&1; then
        :
      else
        echo "skipped $name/$base (nothing left after clean or segment)" >&2
        continue
      fi
    fi
    segs+=(--input "$out/$name/$base.seg.csv")
    seg_files+=("$out/$name/$base.seg.csv")
  done
}

prepare train configs/sim/sea-random.json
train_inputs=("${segs[@]}")
prepare test configs/sim/sea-test.json
test_inputs=("${segs[@]}")
test_files=("${seg_files[@]}")

window_keys=(--config configs/window/body-trajectory.json --set window.duration_s=10 --set window.rate_hz=5
  --set window.gap_factor=3)
[ -f "$out/train-windows/train.safetensors" ] || $W window "${window_keys[@]}" "${train_inputs[@]}" --out "$out/train-windows" >/dev/null
# model TAG TRAIN_ARGS...: train the paper's LSTM (OUT/TAG.safetensors) on the train split and
# score every window of the unseen seas with it. The window stage's trajectory split holds out
# 20 % of the randomized trajectories; train reads the train split only (no validation, no early
# stopping: the paper's 50 epochs). eval takes the raw test logs through the checkpoint's own
# clean, segment and window settings (its training statistics standardize them), one log at a
# time: a log where no 10 s window survives (too short, never steady) is refused by eval, and
# skipped here (counted in the table).
# A tag's checkpoints as eval's arguments: its own, or an ensemble's members (models_of[TAG]).
declare -A models_of
model_args() { echo "${models_of[$1]:---model $out/$1.safetensors}"; }
model() {  # model TAG WINDOWS_DIR TRAIN_ARGS...
  local tag=$1 windows=$2
  shift 2
  [ -f "$out/$tag.safetensors" ] ||
    $W train --config configs/train/paper-lstm.json --set train.epochs="$epochs" "$@" --data "$windows" \
      --out "$out/$tag.safetensors" --report "$out/$tag.train.json" >/dev/null
  for f in "${test_files[@]}"; do
    base=$(basename "$f" .seg.csv)
    [ -f "$out/test/$base.$tag.eval.json" ] ||
      $W eval --set eval.smooth_s=16 --model "$out/$tag.safetensors" --data "$out/test/sim/$base.csv" \
        --report "$out/test/$base.$tag.eval.json" --predictions "$out/test/$base.$tag.pred.csv" >/dev/null 2>&1 ||
      echo "eval: no window in test/$base" >&2
  done
}
tags=()
for seed in ${SEEDS:-0}; do
  tag=lstm
  [ "$seed" = 0 ] || tag=lstm-seed$seed
  model "$tag" "$out/train-windows" --set train.seed="$seed"
  tags+=("$tag")
done
vm_tag="" cal_tag=""
if [ "${VON_MISES:-0}" = 1 ]; then
  vm_tag=lstm-von-mises
  model "$vm_tag" "$out/train-windows" --set train.loss=von_mises
  # Calibrated: a fifth of the training trajectories held out whole, the concentrations' scale
  # fitted on them (train.kappa_calibration, docs/metrics.md "Calibration").
  cal_tag=lstm-von-mises-cal
  model "$cal_tag" "$out/train-windows" --set train.loss=von_mises --set train.val_fraction=0.2 \
    --set train.val_split=trajectories --set train.kappa_calibration=validation
fi
# CAL_SEEDS (e.g. "1 2"): the calibrated von Mises LSTM again with those seeds, and the ensemble of
# it and them (eval and predict take --model repeated: docs/metrics.md "Ensembles"), scored per
# test log as the others, on sea.json and on the pool.
cal_seed_tags=() ens_tag=""
if [ -n "$cal_tag" ] && [ -n "${CAL_SEEDS:-}" ]; then
  members="--model $out/$cal_tag.safetensors"
  for s in $CAL_SEEDS; do
    model "$cal_tag-seed$s" "$out/train-windows" --set train.loss=von_mises --set train.val_fraction=0.2 \
      --set train.val_split=trajectories --set train.kappa_calibration=validation --set train.seed="$s"
    cal_seed_tags+=("$cal_tag-seed$s")
    members+=" --model $out/$cal_tag-seed$s.safetensors"
  done
  ens_tag=$cal_tag-ensemble
  models_of[$ens_tag]=$members
  for f in "${test_files[@]}"; do
    base=$(basename "$f" .seg.csv)
    # shellcheck disable=SC2046  # the members' flags, split on purpose
    [ -f "$out/test/$base.$ens_tag.eval.json" ] ||
      $W eval --set eval.smooth_s=16 $(model_args "$ens_tag") --data "$out/test/sim/$base.csv" \
        --report "$out/test/$base.$ens_tag.eval.json" --predictions "$out/test/$base.$ens_tag.pred.csv" >/dev/null 2>&1 ||
      echo "eval: no window in test/$base ($ens_tag)" >&2
  done
fi
# CAL_HIDDEN (e.g. "40"): the calibrated von Mises LSTM again with that hidden size.
cal_wide_tags=()
for h in ${CAL_HIDDEN:-}; do
  model "lstm-von-mises-cal-h$h" "$out/train-windows" --set train.loss=von_mises --set train.val_fraction=0.2 \
    --set train.val_split=trajectories --set train.kappa_calibration=validation --set train.model.hidden="$h"
  cal_wide_tags+=("lstm-von-mises-cal-h$h:$h")
done
# LONG_WINDOWS (e.g. "30 60"): the seed-0 LSTM on windows of that many seconds at 5 Hz, in the
# index layout (each log's rows once: a dense 60 s set would be about 1.8 GB).
long_tags=()
for s in ${LONG_WINDOWS:-}; do
  [ -f "$out/train-windows-${s}s/train.safetensors" ] ||
    $W window "${window_keys[@]}" --set window.duration_s="$s" --set window.layout=index "${train_inputs[@]}" \
      --out "$out/train-windows-${s}s" >/dev/null
  model "lstm-${s}s" "$out/train-windows-${s}s"
  long_tags+=("lstm-${s}s:$s")
done

# OTHER_MODELS (e.g. "cnn transformer"): the paper's baselines at their defaults on the same 10 s
# body-feature windows, trained as the seed-0 LSTM is (mse, 50 epochs).
other_tags=()
for type in ${OTHER_MODELS:-}; do
  model "$type" "$out/train-windows" --set train.model.type="$type"
  other_tags+=("$type")
done
# SPECTRAL_WINDOWS (e.g. "30 60"): the MLP on the spectral features of windows of that many
# seconds (train.model.input "spectral", docs/spectral.md "Spectral features"), von Mises and
# calibrated as above, 20 epochs with weight decay 1e-3 (without, it learns the 176 training seas
# by heart within a few epochs: its validation loss rises from the first). 30 s windows resolve
# bins 1/30 Hz apart, so their lowest band starts at 0.1 Hz.
spectral_tags=()
for s in ${SPECTRAL_WINDOWS:-}; do
  [ -f "$out/train-windows-${s}s/train.safetensors" ] ||
    $W window "${window_keys[@]}" --set window.duration_s="$s" --set window.layout=index "${train_inputs[@]}" \
      --out "$out/train-windows-${s}s" >/dev/null
  bands="[0.07,0.1,0.13,0.16,0.2,0.25,0.3,0.36,0.44,0.55,0.7]"
  [ "$s" -ge 60 ] || bands="[0.1,0.13,0.16,0.2,0.25,0.3,0.36,0.44,0.55,0.7]"
  # SPECTRAL_SEEDS (e.g. "1 2"): the same again with those seeds.
  for seed in 0 ${SPECTRAL_SEEDS:-}; do
    tag=mlp-spectral-${s}s
    [ "$seed" = 0 ] || tag=$tag-seed$seed
    model "$tag" "$out/train-windows-${s}s" --set train.model.type=mlp --set train.model.input=spectral \
      --set "train.model.bands_hz=$bands" --set train.epochs=20 --set train.weight_decay=0.001 --set train.loss=von_mises \
      --set train.val_fraction=0.2 --set train.val_split=trajectories --set train.kappa_calibration=validation \
      --set train.seed="$seed"
    spectral_tags+=("$tag:$s:$seed")
  done
done

for f in "${test_files[@]}"; do
  base=$(basename "$f" .seg.csv)
  [ -f "$out/test/$base.spectral.csv" ] ||
    $W spectral --set spectral.mode=vessel --set spectral.window_s=60 --set spectral.step_s=30 --input "$f" \
      --report "$out/test/$base.spectral.json" --series "$out/test/$base.spectral.csv" >/dev/null 2>&1 || true
done

# The paper's own question for the randomized model: the six logs of configs/sim/sea.json
# (waves from 335 deg), scored as docs/sea.md scores the pool-trained models.
if [ ! -f "$out/sea/sim/truth.json" ]; then
  rm -rf "$out/sea/sim"
  $W simulate --config configs/sim/sea.json --out "$out/sea/sim" >/dev/null
fi
sea_raw=()
for log in "$out"/sea/sim/traj_*.csv; do sea_raw+=(--data "$log"); done
# The seed-0 LSTM and, with VON_MISES=1, the calibrated one (the shipped model).
paper_tags=(lstm ${cal_tag:+"$cal_tag"} ${ens_tag:+"$ens_tag"})
for tag in "${paper_tags[@]}"; do
  [ -f "$out/sea.$tag.eval.json" ] ||
    $W eval --config configs/eval/sea.json $(model_args "$tag") "${sea_raw[@]}" --report "$out/sea.$tag.eval.json" >/dev/null
done
# And on the pool (the paper's setting: regular waves from 290 deg, the heading-free features):
# how a model of the randomized seas does where the paper's LSTM was trained.
if [ ! -f "$out/pool/sim/truth.json" ]; then
  rm -rf "$out/pool/sim"
  $W simulate --config configs/sim/pool.json --out "$out/pool/sim" >/dev/null
fi
# One log at a time, as the test logs: a pool log with no steady stretch under the model's own
# clean and segment settings (the sea presets) gives no window and is skipped.
for tag in "${paper_tags[@]}"; do
  for log in "$out"/pool/sim/traj_*.csv; do
    base=$(basename "$log" .csv)
    [ -f "$out/pool/$base.$tag.eval.json" ] ||
      $W eval $(model_args "$tag") --data "$log" --report "$out/pool/$base.$tag.eval.json" \
        --predictions "$out/pool/$base.$tag.pred.csv" >/dev/null 2>&1 || echo "eval: no window in pool/$base ($tag)" >&2
  done
done

# FUSE=1: eval.fuse (docs/metrics.md "Fused estimate") with the calibrated model, with CAL_SEEDS
# the ensemble, with SPECTRAL_WINDOWS the spectral MLPs: every test log that gives windows in one eval, whose results.fused
# holds the learned, spectral and fused rows on the windows where both answer.
fuse_tags=()
if [ "${FUSE:-0}" = 1 ] && [ -n "$cal_tag" ]; then
  for tag in "$cal_tag" ${ens_tag:+"$ens_tag"} $(for t in "${spectral_tags[@]}"; do echo "${t%%:*}"; done); do
    logs=()
    for f in "${test_files[@]}"; do
      base=$(basename "$f" .seg.csv)
      [ -f "$out/test/$base.$tag.eval.json" ] && logs+=(--data "$out/test/sim/$base.csv")
    done
    [ -f "$out/test.$tag.fused.csv" ] ||
      $W eval --set eval.fuse.window_s=60 $(model_args "$tag") "${logs[@]}" --report "$out/test.$tag.fused.json" \
        --predictions "$out/test.$tag.fused.csv" >/dev/null
    fuse_tags+=("$tag")
  done
fi

# STREAM_FUSE=1: the same models' fused estimate in a stream (eval --causal with eval.fuse.window_s:
# trailing spectral windows of each stream's steady rows, as predict fuses), all 40 raw test logs
# in one eval per model.
stream_fuse_tags=()
if [ "${STREAM_FUSE:-0}" = 1 ] && [ -n "$cal_tag" ]; then
  raw=()
  for f in "$out"/test/sim/traj_*.csv; do raw+=(--data "$f"); done
  for tag in "$cal_tag" ${ens_tag:+"$ens_tag"} $(for t in "${spectral_tags[@]}"; do echo "${t%%:*}"; done); do
    [ -f "$out/test.$tag.stream-fused.json" ] ||
      $W eval --causal --set eval.fuse.window_s=60 $(model_args "$tag") "${raw[@]}" \
        --report "$out/test.$tag.stream-fused.json" --predictions "$out/test.$tag.stream-fused.csv" >/dev/null 2>&1
    stream_fuse_tags+=("$tag")
  done
fi

PAPER_TAGS="${paper_tags[*]}" CAL_TAG="$cal_tag" STREAM_FUSE_TAGS="${stream_fuse_tags[*]}" LONG_TAGS="${long_tags[*]}" SPECTRAL_TAGS="${spectral_tags[*]}" CAL_SEED_TAGS="${cal_seed_tags[*]}" ENS_TAG="$ens_tag" FUSE_TAGS="${fuse_tags[*]}" OTHER_TAGS="${other_tags[*]}" CAL_WIDE_TAGS="${cal_wide_tags[*]}" /usr/bin/python3 - "$out" "$vm_tag" "${tags[@]}" <<'PY'
import bisect, csv, glob, json, math, os, sys
out, vm_tag, tags = sys.argv[1], sys.argv[2], sys.argv[3:]
cal_tag = os.environ.get("CAL_TAG", "")
long_tags = [(t.split(":")[0], float(t.split(":")[1])) for t in os.environ.get("LONG_TAGS", "").split()]
spectral_tags = [(t.split(":")[0], float(t.split(":")[1]), int(t.split(":")[2])) for t in os.environ.get("SPECTRAL_TAGS", "").split()]
other_tags = os.environ.get("OTHER_TAGS", "").split()
cal_seed_tags = os.environ.get("CAL_SEED_TAGS", "").split()
ens_tag = os.environ.get("ENS_TAG", "")
fuse_tags = os.environ.get("FUSE_TAGS", "").split()
stream_fuse_tags = os.environ.get("STREAM_FUSE_TAGS", "").split()
cal_wide_tags = [(t.split(":")[0], t.split(":")[1]) for t in os.environ.get("CAL_WIDE_TAGS", "").split()]
def wrap(d): return (d + 180.0) % 360.0 - 180.0
def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, max(0, math.ceil(q * len(v)) - 1))] if v else float("nan")
sectors = [("head", 0, 22.5), ("bow", 22.5, 67.5), ("beam", 67.5, 112.5), ("quarter", 112.5, 157.5), ("following", 157.5, 180.1)]
def sector(rel): 
    a = abs(wrap(rel))
    return next(name for name, lo, hi in sectors if lo <= a < hi)
def row(label, errs, rels, extra=""):
    by = {name: [] for name, _, _ in sectors}
    for e, r in zip(errs, rels): by[sector(r)].append(e)
    signed = " / ".join(f"{sum(v)/len(v):+.2f} ({len(v)})" if v else "-" for v in by.values())
    a = [abs(e) for e in errs]
    print(f"| {label} | {len(errs)} | {pct(a, 0.5):.2f} | {pct(a, 0.9):.2f} | {signed} |{extra}")

print("| estimate | windows | median abs error (deg) | 90th pct (deg) | mean signed error by relative sector: head / bow / beam / quarter / following (deg, windows) |")
print("|---|---:|---:|---:|---|")
# The LSTMs: eval's predictions (absolute error = relative error: the yaw is known).
def lstm_errors(tag):
    errs, rels, constant, shortcut, logs = [], [], [], [], 0
    # An ensemble has no training report of its own: its members share the training windows.
    train = json.load(open(f"{out}/{cal_tag if tag == ens_tag else tag}.train.json"))["results"]
    mean_rel, mean_dir = train["training_mean_rel_deg"], train["training_mean_wave_dir_deg"]
    for path in sorted(glob.glob(f"{out}/test/traj_*.{tag}.pred.csv")):
        logs += 1
        with open(path) as f:
            for r in csv.DictReader(f):
                rel_true, rel_pred, yaw = float(r["rel_true_deg"]), float(r["rel_pred_deg"]), float(r["yaw_deg"])
                errs.append(wrap(rel_true - rel_pred))  # estimate minus truth of the absolute direction
                rels.append(rel_true)
                constant.append(wrap(rel_true - mean_rel))  # yaw - mean rel against yaw - rel_true
                shortcut.append(wrap(mean_dir - (yaw - rel_true)))  # the training sets' mean direction
    return errs, rels, constant, shortcut, logs, mean_rel, mean_dir
def angular(errs): return math.degrees(math.sqrt(sum(math.radians(e) ** 2 for e in errs) / len(errs)))
medians, scores = [], []
for tag in tags:
    errs, rels, constant, shortcut, logs, mean_rel, mean_dir = lstm_errors(tag)
    seed = json.load(open(f"{out}/{tag}.train.json"))["seed"]
    medians.append(pct([abs(e) for e in errs], 0.5)); scores.append(angular(errs))
    row(f"LSTM, body features, 10 s at 5 Hz, trained on sea-random, seed {seed} ({logs} test logs)", errs, rels,
        f" angular score {scores[-1]:.2f} deg")
    if tag == "lstm":
        lstm_rels, lstm_constant, lstm_shortcut, lstm_mean_rel, lstm_mean_dir = rels, constant, shortcut, mean_rel, mean_dir
def von_mises_row(tag, label):
    errs, rels, *_ , logs, _, _ = lstm_errors(tag)
    cover, n = [0.0, 0.0], 0
    for path in sorted(glob.glob(f"{out}/test/traj_*.{tag}.eval.json")):
        m = json.load(open(path))["metrics"]
        cover[0] += m["coverage_68_pct"] * m["samples"]; cover[1] += m["coverage_95_pct"] * m["samples"]; n += m["samples"]
    extra = ""
    k = None if tag == ens_tag else json.load(open(f"{out}/{tag}.train.json"))["results"].get("kappa_calibration")
    if k:
        extra = (f"; scale {k['scale']:.3f} and outlier share {k['outlier']:.3f} fitted on {k['validation_windows']} windows of held-out training logs "
                 f"(their coverage {k['validation_coverage_68_pct']['before']:.1f} -> {k['validation_coverage_68_pct']['after']:.1f} %, "
                 f"{k['validation_coverage_95_pct']['before']:.1f} -> {k['validation_coverage_95_pct']['after']:.1f} %)")
    row(f"{label} ({logs} test logs)", errs, rels,
        f" angular score {angular(errs):.2f} deg; coverage of the 68 % interval {cover[0] / n:.1f} %, of the 95 % {cover[1] / n:.1f} %{extra}")
if vm_tag:
    von_mises_row(vm_tag, "LSTM, von Mises loss, seed 0")
if cal_tag:
    von_mises_row(cal_tag, "LSTM, von Mises loss, calibrated (kappa_calibration on 20 % of the trajectories), seed 0")
cal_medians = []
for tag in ([cal_tag] if cal_tag else []) + cal_seed_tags:
    errs, *_ = lstm_errors(tag)
    cal_medians.append(pct([abs(e) for e in errs], 0.5))
    if tag != cal_tag:
        seed = json.load(open(f"{out}/{tag}.train.json"))["seed"]
        von_mises_row(tag, f"LSTM, von Mises loss, calibrated, seed {seed}")
if ens_tag:
    von_mises_row(ens_tag, f"ensemble of the {1 + len(cal_seed_tags)} calibrated LSTMs (seeds 0 and {', '.join(t.split('seed')[-1] for t in cal_seed_tags)})")
for tag, hidden in cal_wide_tags:
    von_mises_row(tag, f"LSTM hidden {hidden}, von Mises loss, calibrated, seed 0")
for tag in other_tags:
    errs, rels, *_ , logs, _, _ = lstm_errors(tag)
    row(f"{tag}, body features, 10 s at 5 Hz, trained on sea-random, seed 0 ({logs} test logs)", errs, rels,
        f" angular score {angular(errs):.2f} deg")
spectral_medians = {}
for tag, length, seed in spectral_tags:
    von_mises_row(tag, f"MLP on spectral features, {length:.0f} s at 5 Hz, von Mises loss, calibrated, seed {seed}")
    errs, *_ = lstm_errors(tag)
    spectral_medians.setdefault(length, []).append(pct([abs(e) for e in errs], 0.5))
for tag, length in long_tags:
    errs, rels, *_ , logs, _, _ = lstm_errors(tag)
    row(f"LSTM, body features, {length:.0f} s at 5 Hz (index layout), seed 0 ({logs} test logs)", errs, rels,
        f" angular score {angular(errs):.2f} deg")
# spectral vessel: each unflagged 60 s window against its log's truth at the window's centre.
errs, rels, spectral_windows = [], [], []  # spectral_windows: (log, start, truth, rel, estimate)
for path in sorted(glob.glob(f"{out}/test/traj_*.spectral.csv")):
    seg = path.replace(".spectral.csv", ".seg.csv")
    t, truth, yaw = [], [], []
    with open(seg) as f:
        for r in csv.DictReader(f):
            t.append(float(r["time"])); truth.append(float(r["wave_dir_deg"])); yaw.append(math.degrees(float(r["yaw"])))
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["flag"] or not r["dir_from_deg"]:
                continue
            i = min(len(t) - 1, bisect.bisect_left(t, float(r["time"]) + 30.0))
            errs.append(wrap(float(r["dir_from_deg"]) - truth[i]))
            rels.append(wrap(yaw[i] - truth[i]))
            spectral_windows.append((os.path.basename(seg)[:-len(".seg.csv")], float(r["time"]), truth[i], rels[-1],
                                     float(r["dir_from_deg"])))
row("spectral --mode vessel, unflagged 60 s windows (training-free)", errs, rels)
# Like for like: a learned model's predictions whose own window lies inside an unflagged spectral
# window (target time from its start + the model's window length to its end), as one 60 s
# estimate (their resultant, each weighted by its confidence): the same 60 s of motion.
def window_means(tag, length=10.0):
    preds, means = {}, []
    for log, start, truth, rel, est in spectral_windows:
        if log not in preds:
            path = f"{out}/test/{log}.{tag}.pred.csv"
            with open(path) if os.path.exists(path) else open(os.devnull) as f:
                preds[log] = [(float(r["time"]), float(r["wave_dir_pred_deg"]), float(r["confidence"])) for r in csv.DictReader(f)]
        c = s = 0.0
        for t, d, w in preds[log]:
            if start + length - 0.1 <= t <= start + 60.0 + 0.1:
                c += w * math.cos(math.radians(d)); s += w * math.sin(math.radians(d))
        means.append(math.degrees(math.atan2(s, c)) if c or s else None)
    return means
def like_for_like(label, tag, length=10.0):
    means = window_means(tag, length)
    kept = [(m, w) for m, w in zip(means, spectral_windows) if m is not None]
    row(label, [wrap(m - w[2]) for m, w in kept], [w[3] for m, w in kept],
        f" {len(kept)} of the {len(spectral_windows)} spectral windows hold a prediction")
    return means
# The fused estimate: the spectral and a learned 60 s estimate, each weighted by the inverse of
# its mean squared error (radians) on the other test logs' windows (cross-fitted by log, so no
# log's own errors set its weights): arg(w_s e^{i theta_s} + w_l e^{i theta_l}).
def fused_row(label, means):
    pairs = [(w, m) for w, m in zip(spectral_windows, means) if m is not None]
    fused, frels, weights = [], [], []
    for w, m in pairs:
        others = [(o, om) for o, om in pairs if o[0] != w[0]]
        if not others:
            continue
        ws = 1.0 / max(1e-6, sum(math.radians(wrap(o[4] - o[2])) ** 2 for o, _ in others) / len(others))
        wl = 1.0 / max(1e-6, sum(math.radians(wrap(om - o[2])) ** 2 for o, om in others) / len(others))
        c = ws * math.cos(math.radians(w[4])) + wl * math.cos(math.radians(m))
        s = ws * math.sin(math.radians(w[4])) + wl * math.sin(math.radians(m))
        fused.append(wrap(math.degrees(math.atan2(s, c)) - w[2])); frels.append(w[3]); weights.append(ws / (ws + wl))
    if fused:
        row(label, fused, frels, f" spectral weight {sum(weights) / len(weights):.2f} on average")
like_for_like("LSTM seed 0, its predictions over each unflagged spectral window (60 s)", "lstm")
for tag, length in long_tags:
    like_for_like(f"LSTM {length:.0f} s, its predictions inside each unflagged spectral window", tag, length)
if vm_tag:
    vm_means = like_for_like(f"LSTM von Mises{' calibrated' if cal_tag else ''}, its predictions over each unflagged spectral window (60 s)",
                             cal_tag or vm_tag)
    fused_row("fused: spectral and the von Mises LSTM's 60 s estimate, weights cross-fitted by log", vm_means)
if ens_tag:
    means = like_for_like("ensemble of the calibrated LSTMs, its predictions over each unflagged spectral window (60 s)", ens_tag)
    fused_row("fused: spectral and the ensemble's 60 s estimate, weights cross-fitted by log", means)
for tag, length, seed in spectral_tags:
    means = like_for_like(f"MLP spectral {length:.0f} s seed {seed}, its predictions inside each unflagged spectral window", tag, length)
    fused_row(f"fused: spectral and the spectral MLP {length:.0f} s seed {seed}, weights cross-fitted by log", means)
row(f"constant predictor (yaw - {lstm_mean_rel:.1f} deg), the LSTM's windows", lstm_constant, lstm_rels)
row(f"heading shortcut ({lstm_mean_dir:.1f} deg), the LSTM's windows", lstm_shortcut, lstm_rels)
mean = lambda v: sum(v) / len(v)
for length, values in spectral_medians.items():
    if len(values) > 1:
        sd_s = math.sqrt(sum((x - mean(values)) ** 2 for x in values) / (len(values) - 1))
        print(f"\nOver {len(values)} seeds of the {length:.0f} s spectral MLP: median abs error {mean(values):.2f} +- {sd_s:.2f} deg")
if len(cal_medians) > 1:
    sd_cal = math.sqrt(sum((x - mean(cal_medians)) ** 2 for x in cal_medians) / (len(cal_medians) - 1))
    print(f"\nOver {len(cal_medians)} seeds of the calibrated von Mises LSTM: median abs error {mean(cal_medians):.2f} +- {sd_cal:.2f} deg")
for tag in fuse_tags:
    f = json.load(open(f"{out}/test.{tag}.fused.json"))["results"]["fused"]
    print(f"\neval.fuse with {tag} (window_s {f['window_s']:.0f}, spectral kappa {f['kappa']}, outlier {f['outlier']}): "
          f"{f['windows']} windows of the test logs with a spectral partner (the latest unflagged 60 s window ending at most 5 s before):\n")
    print("| estimate | windows | median abs error (deg) | 90th pct (deg) | mean signed error by relative sector: head / bow / beam / quarter / following (deg, windows) |")
    print("|---|---:|---:|---:|---|")
    errs = {"learned": [], "spectral": [], "fused": []}
    rels = []
    with open(f"{out}/test.{tag}.fused.csv") as fc:
        for r in csv.DictReader(fc):
            if r["wave_dir_fused_deg"] == "nan":
                continue
            truth = float(r["yaw_deg"]) - float(r["rel_true_deg"])
            errs["learned"].append(wrap(float(r["wave_dir_pred_deg"]) - truth))
            errs["spectral"].append(wrap(float(r["wave_dir_spectral_deg"]) - truth))
            errs["fused"].append(wrap(float(r["wave_dir_fused_deg"]) - truth))
            rels.append(float(r["rel_true_deg"]))
    for name in ("learned", "spectral", "fused"):
        row(f"{name} ({tag})", errs[name], rels, f" angular score {f[name]['angular_score_deg']:.2f} deg")
if stream_fuse_tags:
    print("\nThe fused estimate in a stream (eval --causal, eval.fuse.window_s 60, the 40 raw test logs):\n")
    print("| learned model | steady estimates | pairs | spectral windows (skipped) | learned | spectral | fused (median abs error, deg; angular score) |")
    print("|---|---:|---:|---:|---|---|---|")
for tag in stream_fuse_tags:
    r = json.load(open(f"{out}/test.{tag}.stream-fused.json"))["results"]
    f, streams = r["fused"], r["causal"]["streams"]
    cells = [f"{f[k]['median_abs_err_deg']:.2f}; {f[k]['angular_score_deg']:.2f}" if k in f else "-" for k in ("learned", "spectral", "fused")]
    print(f"| {tag} | {r['windows']:,} | {f['windows']:,} | {sum(s['fuse']['windows'] for s in streams):,} "
          f"({sum(s['fuse']['windows_skipped'] for s in streams):,}) | " + " | ".join(cells) + " |")
if len(tags) > 1:
    sd = lambda v: math.sqrt(sum((x - mean(v)) ** 2 for x in v) / (len(v) - 1))
    print(f"\nOver {len(tags)} seeds of the LSTM: median abs error {mean(medians):.2f} +- {sd(medians):.2f} deg, "
          f"angular score {mean(scores):.2f} +- {sd(scores):.2f} deg (mean +- sample std)")
def coverage_text(metrics_list):
    n = sum(m["samples"] for m in metrics_list)
    if not n or "coverage_68_pct" not in metrics_list[0]:
        return ""
    c68 = sum(m["coverage_68_pct"] * m["samples"] for m in metrics_list) / n
    c95 = sum(m["coverage_95_pct"] * m["samples"] for m in metrics_list) / n
    return f", intervals holding {c68:.1f} % (68 %) and {c95:.1f} % (95 %)"
for tag in os.environ.get("PAPER_TAGS", "lstm").split():
    m = json.load(open(f"{out}/sea.{tag}.eval.json"))["metrics"]
    print(f"\nThe paper's sea question, {tag} (configs/sim/sea.json, waves from 335 deg, {m['samples']} windows; paper: 314.64, "
          f"error 20.36, smoothed std 13.78): mean {m['circ_mean_dir_deg']:.2f} deg (error {m['mean_dir_error_deg']:+.2f}), "
          f"smoothed mean {m['smoothed']['circ_mean_dir_deg']:.2f} (error {m['smoothed']['mean_dir_error_deg']:+.2f}), "
          f"smoothed std {m['smoothed']['circ_std_deg']:.2f}, angular score {m['angular_score_deg']:.2f}, "
          f"median abs error {m['median_abs_err_deg']:.2f}{coverage_text([m])}")
    pool = sorted(glob.glob(f"{out}/pool/traj_*.{tag}.pred.csv"))
    if pool:
        errs = []
        for path in pool:
            with open(path) as f:
                errs += [wrap(float(r["rel_true_deg"]) - float(r["rel_pred_deg"])) for r in csv.DictReader(f)]
        reports = [json.load(open(p.replace(".pred.csv", ".eval.json")))["metrics"] for p in pool]
        print(f"\n{tag} on the pool (configs/sim/pool.json, waves from 290 deg; {len(pool)} of "
              f"{len(glob.glob(f'{out}/pool/sim/traj_*.csv'))} logs give windows, {len(errs)} windows): "
              f"median abs error {pct([abs(e) for e in errs], 0.5):.2f} deg, 90th pct {pct([abs(e) for e in errs], 0.9):.2f}, "
              f"angular score {angular(errs):.2f} deg{coverage_text(reports)}")
# How far a coverage measured on these few logs can be trusted: the logs resampled with
# replacement (4,000 times, a fixed seed), the pooled coverage's 2.5 and 97.5 percentiles.
import random
boot_tags = [t for t in [cal_tag, *cal_seed_tags, ens_tag, *[t[0] for t in spectral_tags]] if t]
rows = []
for tag in boot_tags:
    logs = []
    for p in sorted(glob.glob(f"{out}/test/traj_*.{tag}.eval.json")):
        m = json.load(open(p))["metrics"]
        if m.get("coverage_68_pct") is not None:
            logs.append((m["samples"], m["coverage_68_pct"], m["coverage_95_pct"]))
    if len(logs) < 2:
        continue
    def pooled(sample):
        n = sum(s for s, _, _ in sample)
        return sum(s * a for s, a, _ in sample) / n, sum(s * b for s, _, b in sample) / n
    rng = random.Random(1)
    boots = [pooled([rng.choice(logs) for _ in logs]) for _ in range(4000)]
    c68, c95 = pooled(logs)
    q = lambda v, f: sorted(v)[int(f * (len(v) - 1))]
    rows.append(f"| {tag} | {len(logs)} | {c68:.1f} ({q([b[0] for b in boots], 0.025):.1f} to {q([b[0] for b in boots], 0.975):.1f}) "
                f"| {c95:.1f} ({q([b[1] for b in boots], 0.025):.1f} to {q([b[1] for b in boots], 0.975):.1f}) |")
if rows:
    print("\nCoverage on the test logs with the logs resampled (95 % bootstrap intervals over logs):\n")
    print("| model | logs | 68 % interval holds (%) | 95 % interval holds (%) |")
    print("|---|---:|---|---|")
    print("\n".join(rows))
PY
