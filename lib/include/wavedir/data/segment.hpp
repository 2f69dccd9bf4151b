#pragma once
// `wavedir segment`: cuts a cleaned log into transects, straight runs at a steady heading
// (the paper's "semi-automatic" segmentation: automatic, or manual time ranges that win).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"

namespace wavedir::data {

struct SegmentConfig {
  double speed_mps = 0.3;             // a transect moves faster than this (trailing average)
  double speed_window_s = 2.0;        // trailing averaging window of the speed
  double heading_tolerance_deg = 15;  // |yaw - circular mean of the run so far| stays within this
  double min_duration_s = 8.0;        // shorter runs are not transects
  double gap_s = 0.5;                 // a larger time step ends a transect
};

// The `segment` section's declarations, bound to SegmentConfig (core/param_binder.hpp).
const params::SectionBinder<SegmentConfig>& segment_binder();
const params::Section& segment_section();

struct Transect {
  int id = 0;
  double start = 0, end = 0;  // s, times of the first and last row
  std::int64_t rows = 0;
  double mean_heading_deg = 0;  // circular mean of yaw, [0, 360)
};

// Manual transects: a JSON file holding [[start, end], ...] or {"transects": [[start, end], ...]}
// in seconds of log time. ConfigError naming the file and the JSON pointer on a bad entry.
std::vector<std::pair<double, double>> load_manual_transects(const std::string& path);

// Finds transects among consecutive rows (time, yaw rad, horizontal speed, piece) with the
// rule of SegmentConfig; returns [first, last] row index ranges. A run of rows ends at a row
// that is slow, in another piece, more than gap_s after the previous one or not after it at
// all, or off the run's mean heading; it is a transect when its last row is min_duration_s or
// more after its first. Pure; segment_log streams its rows through it.
struct RowRange {
  std::int64_t first = 0, last = 0;
};
class TransectFinder {
 public:
  explicit TransectFinder(const SegmentConfig& config) : config_(config) {}
  void add(double time, double yaw, double speed, double piece);  // rows in order
  std::vector<RowRange> finish();
  // After add(): the first row of the run the last row added belongs to (-1: none), and
  // whether that run is a transect already (times advance within a run, so it stays one).
  std::int64_t run_first() const { return run_first_; }
  bool run_is_transect() const { return run_first_ >= 0 && last_t_ - run_start_t_ >= config_.min_duration_s; }
  std::size_t found() const { return found_.size(); }  // transects finished so far

 private:
  void close_run();
  SegmentConfig config_;
  std::vector<RowRange> found_;
  std::int64_t index_ = -1, run_first_ = -1;
  double run_start_t_ = 0, last_t_ = 0, last_piece_ = 0, cos_sum_ = 0, sin_sum_ = 0;
  // Trailing speed average.
  std::vector<std::pair<double, double>> speed_window_;  // (time, speed), used as a queue
  std::size_t speed_front_ = 0;
  double speed_sum_ = 0;
};

struct SegmentResult {
  std::int64_t rows_in = 0, rows_out = 0;
  std::string mode;  // "automatic" or "manual"
  std::vector<Transect> transects;
  nlohmann::json to_json() const;
};

// Reads a cleaned CSV (one streaming pass; a FIFO too), writes the rows inside transects with a
// `transect` column. `manual_path` empty: automatic transects, whose rows are held back
// (data/pending_rows.hpp: memory bounded, the rest in a temporary file) until their run lasts
// segment.min_duration_s. `input_sha256`, when given, gets the SHA-256 of the input's bytes as
// they were read ("" for a FIFO: io::CsvReader::sha256_hex).
SegmentResult segment_log(const std::string& input, const std::string& manual_path, const std::string& output,
                          const SegmentConfig& config, std::string* input_sha256 = nullptr);

}  // namespace wavedir::data
