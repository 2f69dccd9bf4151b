#include "wavedir/metrics/eval_params.hpp"

#include <cmath>
#include <string>

#include "wavedir/core/error.hpp"
#include "wavedir/core/param_binder.hpp"

namespace wavedir::metrics {

const params::SectionBinder<EvalConfig>& eval_binder() {
  static const auto& binder = params::declare_section<EvalConfig>(
      "eval", "Scoring of predictions against the true relative direction (docs/metrics.md)",
      [](params::SectionBinder<EvalConfig>& b) {
        b.add("mape_floor", "MAPE denominator floor: each term is |pred - true| / max(|true|, mape_floor); > 0",
              &EvalConfig::mape_floor)
            .check(params::check_positive);
        // At most an hour: longer than any transect, so a larger value is a typo.
        b.add("smooth_s",
              "Trailing circular moving average of the absolute estimate, seconds (the paper's ~16 s); 0 = off",
              &EvalConfig::smooth_s)
            .range(0.0, 3600.0);
        b.add("reference_dir_deg",
              "Reference wave direction (from, clockwise from north) for mean_dir_error_deg; [0, 360); none = no error",
              &EvalConfig::reference_dir_deg)
            .range_below(0.0, 360.0);
        b.add("max_gap_s", "A time step above this restarts the moving average; none = 1.5 x the median time step",
              &EvalConfig::max_gap_s)
            .check(params::check_positive);
        // Added after reports and baselines existed: each stays out of the config while null.
        b.add("fuse.window_s",
              "eval on logs, eval --causal and predict with a von_mises model: also the spectral vessel estimate over "
              "windows of this many seconds (every window_s / 12; trailing windows of the steady rows in a stream) and "
              "each estimate's fusion of the two by their calibrated uncertainties, reported beside them where both "
              "answer (results.fused; predict's wave_dir_spectral_deg, wave_dir_fused_deg; docs/metrics.md \"Fused "
              "estimate\"); null: off",
              &EvalConfig::fuse, &FuseConfig::window_s)
            .range(10.0, 3600.0)
            .omit_when_null();
        b.add("fuse.kappa",
              "the spectral estimate's von Mises concentration in the fusion; null: 70.2, measured on the training seas "
              "of configs/sim/sea-random.json",
              &EvalConfig::fuse, &FuseConfig::kappa)
            .check(params::check_positive)
            .omit_when_null();
        b.add("fuse.outlier",
              "the spectral estimate's outlier share in the fusion, [0, 1); null: 0.152, measured with fuse.kappa's default",
              &EvalConfig::fuse, &FuseConfig::outlier)
            .range_below(0.0, 1.0)
            .omit_when_null();
        b.add("ensemble.kappa_scale",
              "an ensemble of von_mises models (--model repeated): its concentration is this times the members' mean "
              "(their errors are smaller than each member's); fit it with the outlier share on held-out seas "
              "(scripts/ensemble_calibration.sh, docs/metrics.md \"Ensembles\"); null: 1",
              &EvalConfig::ensemble, &EnsembleCalibration::kappa_scale)
            .check(params::check_positive)
            .omit_when_null();
        b.add("ensemble.outlier",
              "an ensemble of von_mises models: its outlier share, [0, 1) (fitted with ensemble.kappa_scale); null: the "
              "members' mean",
              &EvalConfig::ensemble, &EnsembleCalibration::outlier)
            .range_below(0.0, 1.0)
            .omit_when_null();
      });
  return binder;
}

const params::Section& eval_section() { return eval_binder().section(); }

void validate(const EvalConfig& c) {
  auto fail = [](const std::string& what) { throw ConfigError("eval config: " + what); };
  if (!(c.mape_floor > 0.0) || !std::isfinite(c.mape_floor)) fail("mape_floor must be a finite number > 0");
  if (!(c.smooth_s >= 0.0) || !std::isfinite(c.smooth_s)) fail("smooth_s must be a finite number >= 0");
  if (c.reference_dir_deg && !(*c.reference_dir_deg >= 0.0 && *c.reference_dir_deg < 360.0)) {
    fail("reference_dir_deg must be in [0, 360)");
  }
  if (c.max_gap_s && !(*c.max_gap_s > 0.0 && std::isfinite(*c.max_gap_s))) fail("max_gap_s must be a finite number > 0");
}

}  // namespace wavedir::metrics
