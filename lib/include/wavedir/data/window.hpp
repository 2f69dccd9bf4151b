#pragma once
// `wavedir window`: fixed-length windows over segmented logs, the learning target, the split
// and the standardization (docs/design.md §3, §4; the paper's "Sequence generation").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/data/resample.hpp"
#include "wavedir/data/row_features.hpp"  // kFeatureDefinitionVersion
#include "wavedir/data/window_set.hpp"

namespace wavedir::data {

// window.split.*: which windows are held out for testing.
struct SplitConfig {
  std::string method = "random";       // random, block, transect, trajectory
  double test_fraction = 0.2;
  std::uint64_t seed = 0;
  std::vector<int> test_trajectories;  // explicit held-out inputs for the trajectory split
};

// Field names are the section's key paths (window.split.method is split.method).
struct WindowConfig {
  int n = 10;                          // rows per window: n - 1 inputs, the n-th row is the target
  double duration_s = 0.0;             // > 0: n = round(duration_s x rate) (the rate windows are taken at)
  int stride = 1;
  nlohmann::json features = "paper";   // "paper", "body" or a list of names
  nlohmann::json wave_dir_deg = "column";  // a number, one number per input, or "column"
  std::string standardize = "train";   // "train" or "per_split"
  SplitConfig split;
  // The rate windows are taken at. 0: the logs' own (their median time step); within
  // kRateTolerance of it: the logs' rows as they are; below it: low-passed and resampled
  // (data/resample.hpp); above it: DataError.
  double rate_hz = 0.0;
  double gap_factor = 1.5;             // a step longer than gap_factor / (the logs' rate) is a gap
  // "dense" (unset: every window's rows copied, the paper's tensor) or "index" (the rows once
  // and each window's start: WindowSet::starts). The same values either way.
  std::optional<std::string> layout;
  // Set by eval on new logs (not a config parameter): standardize with a checkpoint's
  // statistics instead of computing them.
  std::vector<double> fixed_mean, fixed_std;
  // Set by eval on new logs (not a config parameter): resample as the checkpoint did (its
  // filter, designed at its logs' rate), with n as given; duration_s and rate_hz are ignored.
  std::optional<ResampleSpec> fixed_resample;
};

// The window length a config asks for at window rate `rate_hz`: n, or round(duration_s x
// rate_hz) when duration_s is set. ConfigError ("/window/n: ..." naming both keys) when n is
// set too, to other than its default, and disagrees; ("/window/duration_s: ...") when the
// result is below 2. An n given equal to its default cannot be told from the default: it
// yields to duration_s.
int window_rows(const WindowConfig& config, double rate_hz);
// The problem window_rows would throw, as the section's cross-field check reports it.
std::optional<params::KeyProblem> window_rows_problem(const WindowConfig& config, double rate_hz);

// The `window` section's declarations, bound to WindowConfig (core/param_binder.hpp).
const params::SectionBinder<WindowConfig>& window_binder();
const params::Section& window_section();

// Windows that fit in a gap-free run of `rows` rows: floor((rows - n) / stride) + 1, or 0.
std::int64_t windows_in_run(std::int64_t rows, int n, int stride);

// One input log, as the window stage keeps it in memory (column-major).
struct LogColumns {
  std::string path;
  std::vector<double> time, yaw, transect, piece, wave_dir_rad;
  // Position of each row, for figures only (never a feature unless listed as one): lat, lon
  // (deg) when the log has both columns; north_m, east_m from the log's first fix (local flat
  // earth) or, without a fix, dead-reckoned from north_vel and east_vel. Empty when unknown.
  std::vector<double> lat, lon, north_m, east_m;
  std::vector<std::vector<double>> features;  // [F][rows] as logged (`alt` absolute: each window takes its own mean out)
  std::int64_t rows() const { return static_cast<std::int64_t>(time.size()); }
};

// Reads a segmented CSV: the features (data::RowFeatures, cleaned input),
// time, yaw, transect, piece, the wave direction and the position of each row. `sha256`, when
// given, gets the SHA-256 of the file's bytes as they were read ("" for a FIFO or pipe).
LogColumns load_segmented_log(const std::string& path, const std::vector<std::string>& features,
                              const nlohmann::json& wave_dir_deg, std::size_t input_index,
                              std::string* sha256 = nullptr);

// A window: the log it comes from and its first row.
struct WindowRef {
  std::int32_t trajectory = 0;
  std::int64_t start = 0;
  std::int32_t transect = 0;
};
// Every window of every log: never across a transect change, a piece change or a time gap.
std::vector<WindowRef> enumerate_windows(const std::vector<LogColumns>& logs, int n, int stride, double max_step_s);

// Split by method; returns (train, test) indices into `windows`, each ascending.
struct Split {
  std::vector<std::size_t> train, test;
  // Non-empty when a split of whole groups missed split.test_fraction by more than
  // kSplitShareTolerance: the share it reached, why, and the closest share the groups allow.
  std::string note;
};
Split split_windows(const std::vector<WindowRef>& windows, const WindowConfig& config, int trajectories);

// The share of the split's windows that are test windows (0 when there are none).
double test_share(const Split& split);
// How far a split of whole groups may miss split.test_fraction before it says so.
inline constexpr double kSplitShareTolerance = 0.05;
// The note of Split for groups of `group_windows` windows each, `held_out` marking the test
// groups: "" within the tolerance; else the share reached and, for up to 20 groups, the closest
// share any choice of groups reaches (and, for input files, the test_trajectories that give it).
std::string group_split_note(const std::vector<std::int64_t>& group_windows, const std::vector<bool>& held_out,
                             double fraction, const std::string& group_word);

struct WindowResult {
  WindowSet train, test;
  double input_rate_hz = 0.0;  // the logs' rate (the filter's when resampled)
  nlohmann::json report;  // windows per split, statistics, split, seed, rate_hz
};

// The whole stage; `write_window_outputs` saves DIR/train.safetensors and DIR/test.safetensors.
// `input_sha256`, when given, gets one SHA-256 per input, of its bytes as they were read ("" for
// a FIFO or pipe), so that a report need not read the inputs again.
WindowResult make_windows(const std::vector<std::string>& inputs, const WindowConfig& config,
                          std::vector<std::string>* input_sha256 = nullptr);
void write_window_outputs(const WindowResult& result, const std::string& out_dir);

}  // namespace wavedir::data
