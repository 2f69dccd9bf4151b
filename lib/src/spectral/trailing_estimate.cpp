#include "wavedir/spectral/trailing_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wavedir/core/error.hpp"
#include "wavedir/spectral/record.hpp"

namespace wavedir::spectral {

TrailingEstimate::TrailingEstimate(const std::vector<std::string>& columns, SpectralConfig config, const std::string& source,
                                   double lookback_s)
    : config_(std::move(config)), source_(source), lookback_s_(lookback_s) {
  if (config_.mode != Mode::Vessel || !(config_.window_s > 0.0) || !(config_.step_s > 0.0))
    throw std::invalid_argument("TrailingEstimate: vessel mode with window_s and step_s");
  const std::string heave = config_.vessel.heave == VesselHeave::Accel ? "heave_accel" : "heave_motion";
  record_columns_ = {"time", heave, "pitch", "roll", "yaw", "north_vel", "east_vel"};
  for (const auto& name : record_columns_) {
    const auto found = std::find(columns.begin(), columns.end(), name);
    if (found == columns.end())
      throw DataError(source + ": missing column '" + name +
                      "' (the spectral vessel estimate reads the vertical motion, pitch, roll, yaw and the velocity)");
    index_.push_back(static_cast<int>(found - columns.begin()));
  }
  record_columns_.push_back("piece");  // the stretch: a change, or a row not used, cuts the record
}

void TrailingEstimate::relabel(double from_time, long stretch) {
  // A nanosecond of slack: from_time is usually a row's time computed from another's.
  for (std::size_t i = rows_.size(); i-- > 0 && rows_[i][0] >= from_time - 1e-9;) {
    Row& row = rows_[i];
    if (row.back() >= 0.0) continue;
    row.back() = static_cast<double>(stretch);
    // Before the first window is estimated, the windows' origin is the first usable row.
    if (next_ == 0 && (!first_time_ || row[0] < *first_time_)) first_time_ = row[0];
  }
}

const std::vector<WindowEstimate>& TrailingEstimate::push(const double* row, long stretch) {
  due_.clear();
  const double t = row[index_[0]];
  if (!std::isfinite(t) || (last_time_ && !(t > *last_time_))) return due_;
  last_time_ = t;
  Row values;
  for (std::size_t c = 0; c < index_.size(); ++c) values[c] = row[index_[c]];
  values.back() = stretch >= 0 ? static_cast<double>(stretch) : -1.0;
  rows_.push_back(values);

  if (stretch >= 0) {
    if (!first_time_) first_time_ = t;
    const double step = last_usable_time_ ? t - *last_usable_time_ : 0.0;
    last_usable_time_ = t;
    // analyse() estimates the window [t0, t0 + window_s) of a log when the log reaches its end
    // less half a step; here the step is the last one between usable rows.
    while (step > 0.0 && window_start(next_) + config_.window_s <= t + 0.5 * step) {
      const double t0 = window_start(next_++);
      std::optional<WindowEstimate> w;
      try {
        held_.resize(rows_.size());
        for (std::size_t i = 0; i < rows_.size(); ++i) held_[i].assign(rows_[i].begin(), rows_[i].end());
        w = estimate_window(build_record(record_columns_, held_, config_, source_), t0, config_);
      } catch (const DataError&) {
        // fewer than two usable rows in the window: no estimate, as a window without segments
      }
      if (w) {
        ++windows_;
        due_.push_back(std::move(*w));
      } else {
        ++skipped_;
      }
    }
  }
  // Rows before the next window (and out of relabel's reach) are no longer needed; one is kept
  // so that a piece's grid starts on a row at or before the window.
  const double keep_from = first_time_ ? std::min(window_start(next_), t - lookback_s_) : t - lookback_s_;
  while (rows_.size() > 1 && rows_[1][0] <= keep_from) rows_.pop_front();
  return due_;
}

}  // namespace wavedir::spectral
