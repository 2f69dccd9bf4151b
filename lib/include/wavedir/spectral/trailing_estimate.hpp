#pragma once
// The spectral vessel estimate of a stream, causally (docs/spectral.md "Trailing windows"): rows
// arrive one at a time, each with the id of the stretch it belongs to (rows of one id are one
// piece of the record: a steady stretch of the stream), or -1 when it is not to be used (yet:
// relabel() may give recent rows a stretch). Windows of config.window_s start every
// config.step_s from the first usable row's time on, as analyse() places them over a log; each
// is estimated when the first usable row at or past its end (less half a step) arrives, by
// estimate_window() on a record of the rows it holds, so that a log of regular steps gives the
// windows analyse() gives over a log of the same rows.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "wavedir/core/fifo.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/spectral_params.hpp"

namespace wavedir::spectral {

class TrailingEstimate {
 public:
  // `columns`: the canonical names of the rows' values. `config`: vessel mode with window_s and
  // step_s set (std::invalid_argument otherwise). `lookback_s`: how far back relabel() may reach.
  // DataError naming `source` and the column when one that vessel mode reads (time, the vertical
  // motion, pitch, roll, yaw, the velocities) is missing.
  TrailingEstimate(const std::vector<std::string>& columns, SpectralConfig config, const std::string& source,
                   double lookback_s = 0.0);

  // One row in, with its stretch id (>= 0), or -1: not used unless relabelled (a row left out
  // altogether, e.g. one that failed cleaning, is simply not pushed: a gap the record bridges
  // when short). Rows must come in time order; a row whose time does not advance is ignored.
  // Returns the windows that became due with this row (only a usable row moves them on), oldest
  // first; a window with fewer than two segments is not among them. Valid until the next call.
  const std::vector<WindowEstimate>& push(const double* row, long stretch);
  // The held rows of time >= `from_time` that are not used join `stretch` (a steady estimate
  // says the rows of its window were steady). Windows already estimated are not redone.
  void relabel(double from_time, long stretch);

  // Rows held: those from the start of the next window on (or lookback_s back, when longer),
  // bounded by the window's length plus a step at the stream's rate.
  std::size_t rows_held() const { return rows_.size(); }
  // Windows estimated (with two segments or more) and skipped (fewer) so far.
  long windows() const { return windows_; }
  long windows_skipped() const { return skipped_; }

 private:
  double window_start(long k) const { return *first_time_ + static_cast<double>(k) * config_.step_s; }

  SpectralConfig config_;
  std::string source_;
  double lookback_s_ = 0.0;
  // A held row: time, z, pitch, roll, yaw, north_vel, east_vel (the record's columns) and the
  // stretch id (its "piece" column).
  static constexpr std::size_t kValues = 8;
  using Row = std::array<double, kValues>;
  std::vector<int> index_;  // the stream columns of the first seven values
  std::vector<std::string> record_columns_;
  Fifo<Row> rows_;  // storage reused once the window is full: no allocation per row
  std::vector<std::vector<double>> held_;  // the rows of a window as build_record takes them
  std::optional<double> first_time_;      // of the first usable row: the windows' origin
  std::optional<double> last_time_, last_usable_time_;
  long next_ = 0;  // index of the next window to estimate
  long windows_ = 0, skipped_ = 0;
  std::vector<WindowEstimate> due_;
};

}  // namespace wavedir::spectral
