#pragma once
// The `eval` config section (docs/design.md §5): how predictions are scored.
#include <optional>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/core/trailing_circular_mean.hpp"

namespace wavedir::metrics {

// eval.fuse.*: the fused estimate of eval on logs, eval --causal and predict
// (experiment/fused_estimate.hpp, experiment/fused_stream.hpp); off while window_s is null.
struct FuseConfig {
  std::optional<double> window_s;  // the spectral windows' length, s
  std::optional<double> kappa;     // the spectral estimate's concentration (null: measured default)
  std::optional<double> outlier;   // its outlier share, [0, 1) (null: measured default)
};

// eval.ensemble.*: the calibration of an ensemble of von_mises models (--model repeated,
// experiment/ensemble.hpp), fitted on held-out seas (scripts/ensemble_calibration.sh); null:
// the members' mean concentration and outlier share as they are.
struct EnsembleCalibration {
  std::optional<double> kappa_scale;  // the ensemble's concentration = this x the members' mean
  std::optional<double> outlier;      // the ensemble's outlier share, [0, 1)
  bool given() const { return kappa_scale.has_value() || outlier.has_value(); }
};

struct EvalConfig {
  double mape_floor = 0.05;                  // > 0: denominator floor of the MAPE terms
  double smooth_s = kPaperSmoothS;           // trailing moving-average window, s; 0 = off
  std::optional<double> reference_dir_deg;   // true wave direction (from), [0, 360); none = no error
  std::optional<double> max_gap_s;           // time step that restarts smoothing; none = inferred
  FuseConfig fuse;
  EnsembleCalibration ensemble;
};

// Declarations of mape_floor, smooth_s, reference_dir_deg and max_gap_s, bound to EvalConfig
// (core/param_binder.hpp).
const params::SectionBinder<EvalConfig>& eval_binder();
const params::Section& eval_section();


// Checks a config built in code; throws ConfigError naming the first bad field.
void validate(const EvalConfig& config);

}  // namespace wavedir::metrics
