#include "wavedir/experiment/fused_estimate.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/von_mises.hpp"
#include "wavedir/metrics/metric_table.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/record.hpp"
#include "wavedir/spectral/spectral_params.hpp"

namespace wavedir::experiment {

void require_fusable(nn::Loss loss) {
  if (loss != nn::Loss::VonMises)
    throw ConfigError("/eval/fuse/window_s: fuses by the model's concentrations; this model was trained with train.loss \"" +
                      nn::loss_name(loss) + "\": use a von_mises model (calibrated: train.kappa_calibration)");
}

std::optional<SpectralDirection> spectral_direction(const spectral::WindowEstimate& window, double window_s) {
  if (!window.estimate.flags.empty()) return std::nullopt;
  return SpectralDirection{window.start_s + window_s, deg_to_rad(window.estimate.band.dir_from_deg)};
}

spectral::SpectralConfig fuse_spectral_config(const metrics::FuseConfig& fuse) {
  try {
    return spectral::spectral_binder().read_checked(
        nlohmann::json{{"mode", "vessel"}, {"window_s", *fuse.window_s}, {"step_s", fused_step_s(fuse)}}, "eval.fuse");
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("eval.fuse.window_s: the spectral estimate cannot use it (") + e.what() + ")");
  }
}

std::vector<SpectralDirection> spectral_directions(const std::string& segmented_csv, const metrics::FuseConfig& fuse) {
  const auto config = fuse_spectral_config(fuse);
  const double window_s = config.window_s;
  std::vector<SpectralDirection> out;
  spectral::Analysis analysis;
  try {
    analysis = spectral::analyse(spectral::load_record(segmented_csv, "", config), config);
  } catch (const DataError& e) {
    // A log too short for one spectral segment: it has no spectral estimate to fuse.
    spdlog::warn("eval.fuse: no spectral estimate on a log ({})", e.what());
    return out;
  }
  for (const auto& w : analysis.windows)
    if (const auto d = spectral_direction(w, window_s)) out.push_back(*d);
  std::sort(out.begin(), out.end(), [](const SpectralDirection& a, const SpectralDirection& b) { return a.end_s < b.end_s; });
  return out;
}

namespace {

double log_mixture(double theta, double mu, double kappa, double outlier) {
  const double von_mises = std::exp(kappa * (std::cos(theta - mu) - 1.0) + kappa - std::log(2.0 * kPi) - vonmises::log_bessel_i0(kappa));
  return std::log((1.0 - outlier) * von_mises + outlier / (2.0 * kPi));
}

}  // namespace

double fuse_window(double yaw, double cos_pred, double sin_pred, double kappa, double outlier, double spectral_dir,
                   const metrics::FuseConfig& config) {
  // rel = yaw - dir (docs/design.md §3): the learned absolute direction is yaw - rel_pred.
  const double learned_dir = yaw - std::atan2(sin_pred, cos_pred);
  return fuse_directions(learned_dir, kappa, outlier, spectral_dir, config.kappa.value_or(kSpectralKappa),
                         config.outlier.value_or(kSpectralOutlier));
}

double fuse_directions(double a, double kappa_a, double w_a, double b, double kappa_b, double w_b) {
  const double product_mode = std::atan2(kappa_a * std::sin(a) + kappa_b * std::sin(b), kappa_a * std::cos(a) + kappa_b * std::cos(b));
  std::vector<double> candidates = {a, b, product_mode};
  for (int k = 0; k < 720; ++k) candidates.push_back(-kPi + kPi * k / 360.0);
  double best = candidates.front(), best_density = -INFINITY;
  for (const double theta : candidates) {
    const double d = log_mixture(theta, a, kappa_a, w_a) + log_mixture(theta, b, kappa_b, w_b);
    if (d > best_density) {
      best_density = d;
      best = theta;
    }
  }
  return wrap_pi(best);
}

FusedRows fuse_samples(const metrics::EvalSamples& learned, const std::vector<std::vector<SpectralDirection>>& spectral,
                       double max_age_s, const metrics::FuseConfig& config) {
  std::vector<std::size_t> kept;
  std::vector<double> spectral_dir;
  for (std::size_t i = 0; i < learned.size(); ++i) {
    const auto k = static_cast<std::size_t>(learned.trajectory_of(i));
    if (k >= spectral.size()) continue;
    // The latest window that ends at or before the target row: nothing after it is used.
    const auto* w = latest_window(spectral[k], learned.time[i]);
    if (!w || !spectral_pairs(w->end_s, learned.time[i], max_age_s)) continue;
    kept.push_back(i);
    spectral_dir.push_back(w->dir_from_rad);
  }
  auto subset = [&](const metrics::EvalSamples& s) {
    metrics::EvalSamples out;
    auto pick = [&](const auto& from, auto& to) {
      if (from.empty()) return;
      for (const auto i : kept) to.push_back(from[i]);
    };
    pick(s.cos_pred, out.cos_pred);
    pick(s.sin_pred, out.sin_pred);
    pick(s.cos_true, out.cos_true);
    pick(s.sin_true, out.sin_true);
    pick(s.yaw, out.yaw);
    pick(s.time, out.time);
    pick(s.transect, out.transect);
    pick(s.trajectory, out.trajectory);
    pick(s.lat, out.lat);
    pick(s.lon, out.lon);
    pick(s.north_m, out.north_m);
    pick(s.east_m, out.east_m);
    pick(s.kappa, out.kappa);
    out.outlier = s.outlier;
    return out;
  };
  FusedRows rows{subset(learned), {}, {}, kept};
  rows.spectral = rows.learned;
  rows.fused = rows.learned;
  rows.spectral.kappa.clear();  // the rows without a calibrated concentration of their own state none
  rows.fused.kappa.clear();
  for (std::size_t j = 0; j < kept.size(); ++j) {
    const double yaw = rows.learned.yaw[j];
    const double fused_dir = fuse_window(yaw, rows.learned.cos_pred[j], rows.learned.sin_pred[j], rows.learned.kappa[j],
                                         rows.learned.outlier, spectral_dir[j], config);
    rows.spectral.cos_pred[j] = std::cos(yaw - spectral_dir[j]);
    rows.spectral.sin_pred[j] = std::sin(yaw - spectral_dir[j]);
    rows.fused.cos_pred[j] = std::cos(yaw - fused_dir);
    rows.fused.sin_pred[j] = std::sin(yaw - fused_dir);
  }
  return rows;
}

std::vector<metrics::ExtraColumn> fused_columns(const FusedRows& rows, std::size_t learned_windows) {
  std::vector<metrics::ExtraColumn> out = {{"wave_dir_spectral_deg", std::vector<double>(learned_windows, std::nan(""))},
                                           {"wave_dir_fused_deg", std::vector<double>(learned_windows, std::nan(""))}};
  for (std::size_t j = 0; j < rows.windows.size(); ++j) {
    const double yaw = rows.learned.yaw[j];
    out[0].values[rows.windows[j]] = absolute_direction_deg(yaw, std::atan2(rows.spectral.sin_pred[j], rows.spectral.cos_pred[j]));
    out[1].values[rows.windows[j]] = absolute_direction_deg(yaw, std::atan2(rows.fused.sin_pred[j], rows.fused.cos_pred[j]));
  }
  return out;
}

nlohmann::json fused_results(const FusedRows& rows, const metrics::FuseConfig& config, const metrics::EvalConfig& eval) {
  auto summary = [&](const metrics::EvalSamples& s) { return metrics::summary_metrics(metrics::evaluate(s, eval).metrics); };
  nlohmann::json out = {{"window_s", *config.window_s},
                        {"kappa", config.kappa.value_or(kSpectralKappa)},
                        {"outlier", config.outlier.value_or(kSpectralOutlier)},
                        {"windows", rows.learned.size()}};
  if (rows.learned.size() == 0) return out;
  out["learned"] = summary(rows.learned);
  out["spectral"] = summary(rows.spectral);
  out["fused"] = summary(rows.fused);
  return out;
}

}  // namespace wavedir::experiment
