#include "wavedir/experiment/fused_stream.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"

namespace wavedir::experiment {

FusedStream::FusedStream(const std::vector<std::string>& columns, const metrics::FuseConfig& config, double window_rate_hz,
                         double window_span_s, const std::string& source, bool keep_directions)
    : config_(config),
      max_age_s_(fused_step_s(config) + 1.0 / window_rate_hz),
      span_s_(window_span_s),
      trailing_(columns, fuse_spectral_config(config), source, window_span_s + 1.0 / window_rate_hz),
      keep_directions_(keep_directions) {}

void FusedStream::push(const double* row, bool dropped, const std::vector<train::Estimate>& estimates) {
  // The row's stretch, as segmenting cuts a log into transects: the first steady estimate of a
  // stretch vouches for the rows of its window, later ones continue it, an unsteady one ends it;
  // a row the learned stream dropped is left out as a cleaned log leaves it out (a gap the
  // record bridges when short); rows that complete no estimate (the window refilling after a
  // reset, a resampled model's rows between its grid points) keep the state.
  for (const auto& e : estimates) {
    if (e.steady && stretch_ < 0) {
      stretch_ = next_stretch_++;
      trailing_.relabel(e.time - span_s_, stretch_);
    }
    if (!e.steady) stretch_ = -1;
  }
  if (dropped) {
    fused_.assign(estimates.size(), FusedDirections{});
    return;
  }
  for (const auto& w : trailing_.push(row, stretch_)) {
    if (const auto d = spectral_direction(w, *config_.window_s)) {
      recent_.push_back(*d);
      if (keep_directions_) directions_.push_back(*d);
    }
  }
  fused_.assign(estimates.size(), FusedDirections{});
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const auto& e = estimates[i];
    // A resampled model's estimate may lie before the row that completed it, so the window that
    // row completed is not necessarily its partner: the latest one ending at or before it is.
    const auto* w = latest_window(recent_, e.time);
    if (!e.steady || std::isnan(e.kappa) || !w || !spectral_pairs(w->end_s, e.time, max_age_s_)) continue;
    const double fused = fuse_window(e.yaw, e.cos_pred, e.sin_pred, e.kappa, e.outlier, w->dir_from_rad, config_);
    fused_[i] = {wrap360(rad_to_deg(w->dir_from_rad)), wrap360(rad_to_deg(fused))};
    ++paired_;
  }
  // Estimates come in time order: a window followed by one that ends at or before the last
  // estimate can no longer be the latest for any.
  if (!estimates.empty())
    while (recent_.size() > 1 && recent_[1].end_s <= estimates.back().time + 1e-9) recent_.pop_front();
}

}  // namespace wavedir::experiment
