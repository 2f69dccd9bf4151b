#include "wavedir/data/clean_causal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wavedir/data/robust.hpp"
#include "wavedir/data/schema.hpp"

namespace wavedir::data {

bool keep_quaternion_continuous(const double* row, const int cols[4], double prev[4], bool have_prev) {
  double dot = 0.0;
  for (int j = 0; j < 4; ++j) dot += row[cols[j]] * prev[j];
  const bool flip = have_prev && dot < 0.0;
  for (int j = 0; j < 4; ++j) prev[j] = flip ? -row[cols[j]] : row[cols[j]];
  return flip;
}

CausalCleaner::CausalCleaner(const CleanConfig& config, const std::vector<std::string>& columns,
                             const std::function<int(const std::string&)>& require_column)
    : config_(config),
      width_(columns.size()),
      last_valid_t_(-std::numeric_limits<double>::infinity()),
      slow_since_(std::numeric_limits<double>::quiet_NaN()) {
  t_col_ = require_column("time");
  vn_col_ = require_column("north_vel");
  ve_col_ = require_column("east_vel");
  cols_ = resolve_clean_columns(columns, config_);
  const std::size_t h2 = 2 * static_cast<std::size_t>(config_.spike.half_window);  // the previous 2h rows
  spike_windows_.assign(cols_.spike.size(), SortedWindow(h2));
  spike_capacity_ = h2;
}

CausalCleaner::Step CausalCleaner::judge(const double* row) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double t = row[t_col_];
  // The per-row checks, in clean's order.
  for (std::size_t c = 0; c < width_; ++c)
    if (!std::isfinite(row[c])) return {CleanVerdict::NonFinite, kNaN};
  if (cols_.outside_bounds(row)) return {CleanVerdict::OutOfBounds, kNaN};
  if (t <= last_valid_t_) return {CleanVerdict::TimeOrder, kNaN};
  const double step = t - last_valid_t_;
  last_valid_t_ = t;
  const bool spike = spike_test(row);
  if (stationary_test(row, t)) return {CleanVerdict::Stationary, step};
  if (spike) return {CleanVerdict::Spike, step};
  if (cols_.has_quat) {
    keep_quaternion_continuous(row, cols_.quat, quat_, have_quat_);
    have_quat_ = true;
  }
  return {CleanVerdict::Accepted, step};
}

// Hampel's rule against the previous 2h rows, with the robust scale floored by their range as
// well as by spike.min_scale. A centred window sees a smooth signal on both sides; a trailing
// one lags it, and where a low-noise channel (the magnetometer in a turn) leaves a plateau its
// MAD alone would call every row a spike.
bool CausalCleaner::spike_test(const double* row) {
  bool spike = false;
  if (spike_count_ >= 2) {
    for (std::size_t k = 0; k < cols_.spike.size() && !spike; ++k) {
      const SortedWindow& window = spike_windows_[k];
      const double med = window.median();
      const double mad = window.mad(med);
      const double scale = std::max({1.4826 * mad, config_.spike.min_scale, window.max() - window.min()});
      spike = std::abs(row[cols_.spike[k]] - med) > config_.spike.threshold * scale;
    }
  }
  // An isolated outlier is a spike; a second in a row is a new level (the reference lags a
  // signal that moved on), so the reference restarts from it instead of refusing every row.
  if (spike && last_was_spike_) {
    spike = false;
    spike_count_ = 0;
    for (auto& window : spike_windows_) window.clear();
  }
  last_was_spike_ = spike;
  if (!spike) {  // a spike stays out of the reference rows
    const bool full = spike_count_ == spike_capacity_;
    for (std::size_t k = 0; k < cols_.spike.size(); ++k) {
      if (full)
        spike_windows_[k].slide(row[cols_.spike[k]]);
      else
        spike_windows_[k].push_back(row[cols_.spike[k]]);
    }
    spike_count_ = std::min(spike_count_ + 1, spike_capacity_);
  }
  return spike;
}

// Stationary: the trailing average of the horizontal velocity vector over the stationary
// window stays below the threshold for the minimum duration.
bool CausalCleaner::stationary_test(const double* row, double t) {
  velocities_.push_back({t, row[vn_col_], row[ve_col_]});
  vn_sum_ += row[vn_col_];
  ve_sum_ += row[ve_col_];
  while (velocities_.front().t <= t - config_.stationary.window_s) {
    vn_sum_ -= velocities_.front().vn;
    ve_sum_ -= velocities_.front().ve;
    velocities_.pop_front();
  }
  const double m = static_cast<double>(velocities_.size());
  const bool slow = std::hypot(vn_sum_ / m, ve_sum_ / m) < config_.stationary.speed_mps;
  if (!slow) {
    slow_since_ = std::numeric_limits<double>::quiet_NaN();
    stationary_ = false;
  } else if (std::isnan(slow_since_)) {
    slow_since_ = t;
  }
  if (slow && !stationary_ && t - slow_since_ >= config_.stationary.min_duration_s) stationary_ = true;
  return stationary_;
}

}  // namespace wavedir::data
