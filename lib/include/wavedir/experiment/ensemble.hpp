#pragma once
// Ensembles (docs/metrics.md "Ensembles"): eval, eval --causal and predict take several
// checkpoints (--model repeated) of one pipeline and answer with one estimate per window,
// combined from the members' on the same window. A von Mises member weighs in by its
// calibrated concentration: the direction is arg sum_i kappa_i u_i (u_i the member's unit
// direction), the concentration and the outlier share are the members' means (their errors are
// not independent: the members saw the same data, so a product of their densities would claim
// far more than they know). Members of the paper's mse loss average their (cos, sin) outputs, so
// that the output's length (its confidence) falls where they disagree. The mean concentration is
// wider than the ensemble's errors (it is more accurate than its members): eval.ensemble.*
// scales it and sets the outlier share, as fitted on held-out seas.
#include <string>
#include <vector>

#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/samples.hpp"
#include "wavedir/models/checkpoint.hpp"

namespace wavedir::experiment {

// One member's answer for one window: (cos, sin) of rel as the model gives it and, for a von
// Mises model, its calibrated concentration and outlier share (kappa NaN without).
struct MemberAnswer {
  double cos_pred = 0.0, sin_pred = 0.0;
  double kappa = 0.0, outlier = 0.0;
};
// The ensemble's answer from `count` members' (count >= 1; one member: its own answer), its
// concentration times calibration.kappa_scale and its outlier share calibration.outlier where
// they are given (von Mises members).
MemberAnswer combine_answers(const MemberAnswer* members, std::size_t count, const metrics::EnsembleCalibration& calibration = {});

// ConfigError naming the key when eval.ensemble.* is given for fewer than two members or for
// members without concentrations (train.loss "mse").
void check_ensemble_calibration(const metrics::EnsembleCalibration& calibration, std::size_t members, bool von_mises);

// DataError naming member k's checkpoint (paths[k]) and the first of n, rate_hz, features,
// standardization, clean, segment and window settings or loss in which it differs from the
// first member's: an ensemble's members must read the same windows.
void check_ensemble(const std::vector<std::string>& paths, const std::vector<models::CheckpointMeta>& metas);

// The ensemble's samples from its members' on the same windows (each member's samples of one
// window set: only the predictions differ).
metrics::EvalSamples combine_samples(const std::vector<metrics::EvalSamples>& members,
                                     const metrics::EnsembleCalibration& calibration = {});

}  // namespace wavedir::experiment
