#pragma once
// `wavedir clean`: removes what a model must not learn from (docs/design.md §4) and adds
// the sin/cos of the Euler angles. One streaming pass; memory is bounded by the averaging and
// stationary windows, not by the log's length.
//
// A wave buoy's displacement record (disp_up, disp_north, disp_east and no attitude: the buoy
// formats of docs/formats.md) is cleaned too: no stationary test and no derived angles, and the
// buoy rules clean.jump and clean.deployment (off unless given; configs/clean/buoy.json sets
// them). clean.deployment reads the input twice: a first pass measures the displacement level
// per step of the record (data/deployment.hpp), a few numbers per step.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/io/format_params.hpp"

namespace wavedir::data {

// clean.spike.*: the median/MAD test of isolated spikes.
struct SpikeRule {
  std::vector<std::string> channels = {"accel_x", "accel_y", "accel_z", "gyro_x", "gyro_y",
                                       "gyro_z",  "mag_x",   "mag_y",   "mag_z"};
  int half_window = 5;      // rows on each side of the tested row
  double threshold = 8.0;   // in robust standard deviations (1.4826 MAD)
  double min_scale = 1e-3;  // floor of the robust scale (channel units)
};

// clean.stationary.*: when the vehicle counts as at rest.
struct StationaryRule {
  double speed_mps = 0.2;       // of the window-averaged horizontal velocity vector
  double window_s = 3.0;        // centred averaging window
  double min_duration_s = 5.0;  // a slow run shorter than this is kept
};

// clean.jump.*: a displacement record's steps. A row whose sampled acceleration of a
// displacement channel (the second difference over its neighbours, divided by the time steps)
// is beyond max_accel_mps2 is dropped, and the next kept row starts a new piece. Off when null.
struct JumpRule {
  std::optional<double> max_accel_mps2;
};

// clean.deployment.*: a displacement record's deployment and recovery (data/deployment.hpp):
// the stretches at its ends whose displacement level, over windows of window_s, is not within a
// factor `ratio` of the record's median level. Off when null (both are given, or neither).
struct DeploymentRule {
  std::optional<double> window_s;
  std::optional<double> ratio;
  bool on() const { return window_s.has_value(); }
};

// Field names are the section's key paths (clean.spike.threshold is spike.threshold).
struct CleanConfig {
  // Physical bounds per canonical column: rows with a value outside [lo, hi] are dropped. The
  // defaults are the sensor ranges of an SBG Ellipse (accelerometer +-16 g, gyroscope
  // +-1000 deg/s), unit quaternion components, Euler angles in either (-pi, pi] or [0, 2 pi)
  // for yaw. heave_valid [0.5, 1.5]: rows the INS flags heave-invalid are dropped (a log without
  // the column is unaffected; a null bound keeps them).
  std::map<std::string, std::pair<double, double>> bounds = {
      {"accel_x", {-160.0, 160.0}},   {"accel_y", {-160.0, 160.0}},   {"accel_z", {-160.0, 160.0}},
      {"gyro_x", {-17.5, 17.5}},      {"gyro_y", {-17.5, 17.5}},      {"gyro_z", {-17.5, 17.5}},
      {"north_vel", {-30.0, 30.0}},   {"east_vel", {-30.0, 30.0}},    {"down_vel", {-30.0, 30.0}},
      {"roll", {-3.1416, 3.1416}},    {"pitch", {-1.5708, 1.5708}},   {"yaw", {-6.2832, 6.2832}},
      {"w_quat", {-1.001, 1.001}},    {"x_quat", {-1.001, 1.001}},    {"y_quat", {-1.001, 1.001}},
      {"z_quat", {-1.001, 1.001}},    {"heave_period", {0.0, 100.0}}, {"heave_motion", {-50.0, 50.0}},
      {"heave_accel", {-160.0, 160.0}},   {"heave_valid", {0.5, 1.5}}};
  SpikeRule spike;
  StationaryRule stationary;
  JumpRule jump;
  DeploymentRule deployment;
  double gap_s = 0.5;                       // a larger time step starts a new piece
  double min_kept_share = 0.05;             // keeping less of the input rows (or none) is an error
};

// The `clean` section's declarations, bound to CleanConfig (core/param_binder.hpp).
const params::SectionBinder<CleanConfig>& clean_binder();
const params::Section& clean_section();

// Reasons in the order they are tested; each dropped row counts once, under the first: of a
// vehicle's log, and of a displacement record (deployment: before the deployed span, recovery:
// after it; no stationary test).
const std::vector<std::string>& clean_drop_reasons();
const std::vector<std::string>& displacement_drop_reasons();

// A log is a displacement record when it has disp_up, disp_north and disp_east and lacks one
// of the columns a vehicle's log needs (roll, pitch, yaw, north_vel, east_vel).
bool is_displacement_record(const std::vector<std::string>& columns);

struct CleanResult {
  std::int64_t rows_in = 0, rows_out = 0;
  std::map<std::string, std::int64_t> dropped;  // reason -> rows
  int pieces = 0;
  std::vector<std::int64_t> time_order_lines;   // first offending source lines (at most 10)
  double duration_in_s = 0.0, duration_out_s = 0.0;
  // Of a displacement record: the times of the first and last rows kept (NaN when none), and
  // what clean.deployment found (null when off).
  bool displacement = false;
  double kept_from = 0.0, kept_to = 0.0;
  nlohmann::json deployment;
  // The reasons this record's rows are counted under (clean_drop_reasons or displacement_drop_reasons).
  const std::vector<std::string>& reasons() const;
  nlohmann::json to_json() const;
  // A displacement record's one line: rows kept of rows read, from when to when, in how many
  // pieces, what was dropped by reason and the deployed span clean.deployment found.
  std::string displacement_summary() const;
};

// What the rule behind a drop reason is and the keys that set it (for the error of a clean that
// kept too little).
std::string clean_drop_rule_hint(const std::string& reason);

// Reads `input` (canonical CSV, or through `format_path` with `format_overrides` in place of
// its values), writes the cleaned CSV to `output` atomically. DataError on bad input (nothing
// is written). `input_sha256`, when given, gets the SHA-256 of the input's bytes as they were
// read, or "" when they were not hashed (io::LogReader::sha256_hex).
CleanResult clean_log(const std::string& input, const std::string& format_path, const std::string& output,
                      const CleanConfig& config, const io::FormatOverrides& format_overrides = {},
                      std::string* input_sha256 = nullptr);

}  // namespace wavedir::data
