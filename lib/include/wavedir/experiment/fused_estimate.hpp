#pragma once
// The fused estimate of eval (eval.fuse.*, docs/metrics.md "Fused estimate"): each window's
// learned direction and the latest unflagged `spectral --mode vessel` estimate of the same log
// that ends at or before the window's target row, combined by their calibrated uncertainties.
// Each is a mixture (1 - w) VonMises(mu, kappa) + w Uniform (the learned one's kappa and w from
// the checkpoint's calibration, the spectral one's from eval.fuse.kappa and .outlier); the fused
// direction is where the product of the two densities is largest (a flat prior), so that two
// estimates that agree sharpen and one that is far off (an outlier of either) yields to the
// other instead of dragging the mean between them.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/metrics.hpp"
#include "wavedir/metrics/predictions.hpp"
#include "wavedir/metrics/samples.hpp"
#include "wavedir/nn/loss.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/spectral_params.hpp"

namespace wavedir::experiment {

// One unflagged spectral window of a log: where it ends (s, the log's time) and its direction
// (from, rad, clockwise from north).
struct SpectralDirection {
  double end_s = 0.0;
  double dir_from_rad = 0.0;
};

// A spectral window's direction, or nullopt when it is flagged (docs/spectral.md "Flags"): the
// windows that fuse, batch and stream alike.
std::optional<SpectralDirection> spectral_direction(const spectral::WindowEstimate& window, double window_s);

// The spectral windows' step for `config`: window_s / 12 (5 s for 60 s windows).
inline double fused_step_s(const metrics::FuseConfig& config) { return *config.window_s / 12.0; }

// The fusion weighs the learned estimate by its concentration: ConfigError naming
// eval.fuse.window_s unless the model was trained with train.loss "von_mises".
void require_fusable(nn::Loss loss);

// The spectral config of the fusion: `spectral --mode vessel` at its defaults with
// spectral.window_s = config.window_s and spectral.step_s = fused_step_s(config). ConfigError
// naming eval.fuse.window_s when the spectral estimate cannot take it.
spectral::SpectralConfig fuse_spectral_config(const metrics::FuseConfig& config);

// The unflagged spectral windows of a segmented log under fuse_spectral_config(config), ordered
// by end time. A log with no estimate (too short for one window) gives none.
std::vector<SpectralDirection> spectral_directions(const std::string& segmented_csv, const metrics::FuseConfig& config);

// The pairing rule of every fused estimate, batch and stream: a learned estimate of target time
// `t` pairs with the latest spectral window that ends at or before t (nothing after t is used),
// when it ended less than `max_age_s` before t.
inline bool spectral_pairs(double end_s, double t, double max_age_s) { return end_s <= t + 1e-9 && t - end_s < max_age_s; }
// The latest of `windows` (SpectralDirection, ordered by end time, random access) that ends at
// or before `t`, or nullptr: the candidate spectral_pairs() judges.
template <class Windows>
const SpectralDirection* latest_window(const Windows& windows, double t) {
  const auto after = std::upper_bound(windows.begin(), windows.end(), t + 1e-9,
                                      [](double time, const SpectralDirection& w) { return time < w.end_s; });
  return after == windows.begin() ? nullptr : &*(after - 1);
}

// One window's fused absolute direction (rad): the learned estimate (rel = yaw - dir as
// atan2(sin_pred, cos_pred), docs/design.md §3, with its concentration and outlier share) and the
// spectral direction `spectral_dir` with config's (or the measured defaults'), by fuse_directions.
double fuse_window(double yaw, double cos_pred, double sin_pred, double kappa, double outlier, double spectral_dir,
                   const metrics::FuseConfig& config);

// The direction (rad, (-pi, pi]) where the product of the mixtures (1 - w_a) VM(a, kappa_a) + w_a U
// and (1 - w_b) VM(b, kappa_b) + w_b U is largest: over a 0.5-degree grid and the three
// candidates a, b and the product of the von Mises parts' mode, the first largest.
double fuse_directions(double a, double kappa_a, double w_a, double b, double kappa_b, double w_b);

// The three rows on the windows where both answer: the learned estimate alone, the spectral one
// alone (its direction as a prediction of rel = yaw - dir) and the fused one. `spectral[k]` is
// log k's (trajectory k of `learned`); a spectral window pairs with a learned window whose target
// time t satisfies end_s <= t < end_s + `max_age_s`.
struct FusedRows {
  metrics::EvalSamples learned, spectral, fused;
  std::vector<std::size_t> windows;  // the paired windows' indices into the learned samples
};
// The spectral and fused absolute directions (deg, [0, 360)) of every learned window, NaN where
// it has no spectral partner: the predictions CSV's wave_dir_spectral_deg, wave_dir_fused_deg.
std::vector<metrics::ExtraColumn> fused_columns(const FusedRows& rows, std::size_t learned_windows);
FusedRows fuse_samples(const metrics::EvalSamples& learned, const std::vector<std::vector<SpectralDirection>>& spectral,
                       double max_age_s, const metrics::FuseConfig& config);

// The results.fused block of an eval report: window_s, kappa, outlier, windows, and the
// summary metrics of each row.
nlohmann::json fused_results(const FusedRows& rows, const metrics::FuseConfig& config, const metrics::EvalConfig& eval);

// eval.fuse.kappa and .outlier when unset: spectral vessel's 60 s windows measured against the
// truth of 62 training logs of configs/sim/sea-random.json (scripts/spectral_fuse_kappa.sh).
constexpr double kSpectralKappa = 70.2;
constexpr double kSpectralOutlier = 0.152;

}  // namespace wavedir::experiment
