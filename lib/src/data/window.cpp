#include "wavedir/data/window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include <spdlog/spdlog.h>

#include "wavedir/core/error.hpp"
#include "wavedir/core/rng.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/data/schema.hpp"
#include "window_logs.hpp"
#include "window_sets.hpp"

namespace wavedir::data {

std::int64_t windows_in_run(std::int64_t rows, int n, int stride) {
  if (rows < n) return 0;
  return (rows - n) / stride + 1;
}

std::vector<WindowRef> enumerate_windows(const std::vector<LogColumns>& logs, int n, int stride, double max_step_s) {
  std::vector<WindowRef> windows;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const auto& log = logs[k];
    const std::int64_t rows = log.rows();
    std::int64_t run_start = 0;
    for (std::int64_t i = 1; i <= rows; ++i) {
      const bool run_ends = i == rows || log.transect[i] != log.transect[i - 1] || log.piece[i] != log.piece[i - 1] ||
                            log.time[i] - log.time[i - 1] > max_step_s;
      if (!run_ends) continue;
      const std::int64_t count = windows_in_run(i - run_start, n, stride);
      for (std::int64_t w = 0; w < count; ++w) {
        windows.push_back({static_cast<std::int32_t>(k), run_start + w * stride,
                           static_cast<std::int32_t>(log.transect[run_start])});
      }
      run_start = i;
    }
  }
  return windows;
}

namespace {

nlohmann::json stats_json(const WindowSet& s) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t f = 0; f < s.feature_names.size(); ++f)
    j[s.feature_names[f]] = {{"mean", s.feature_mean[f]}, {"std", s.feature_std[f]}};
  return j;
}

}  // namespace

WindowResult make_windows(const std::vector<std::string>& inputs, const WindowConfig& config,
                          std::vector<std::string>* input_sha256) {
  if (inputs.empty()) throw ConfigError("window: at least one --input is required");
  if (config.wave_dir_deg.is_array() && config.wave_dir_deg.size() != inputs.size())
    throw ConfigError("/window/wave_dir_deg: " + std::to_string(config.wave_dir_deg.size()) + " directions for " +
                      std::to_string(inputs.size()) + " inputs");
  const auto features = resolve_features(config.features, "/window/features");
  const nlohmann::json provenance_stages = common_provenance(inputs);  // before any work: it may refuse
  const int alt_index = RowFeatures::window_demeaned_index(features);
  const bool carries_heading = features_carry_heading(features);
  const auto t0 = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  auto loaded = load_window_logs(inputs, features, config, input_sha256);
  std::vector<LogColumns>& logs = loaded.logs;
  const double rate = loaded.rates.rate, measured = loaded.rates.measured;
  const std::optional<ResampleSpec>& resample = loaded.rates.resample;
  const int n = resample && config.fixed_resample ? config.n : window_rows(config, rate);
  const double load_s = since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const auto windows = enumerate_windows(logs, n, config.stride, config.gap_factor / rate);
  if (windows.empty()) {
    if (resample || config.duration_s > 0.0) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "no window of n = %d rows (%g s at %g Hz) fits in any transect of the inputs", n,
                    n / rate, rate);
      throw DataError(buf);
    }
    throw DataError("no window of n = " + std::to_string(config.n) + " rows fits in any transect of the inputs");
  }
  WindowConfig effective = config;  // the split's block gap is n rows
  effective.n = n;
  const Split split = split_windows(windows, effective, static_cast<int>(inputs.size()));
  if (split.train.empty()) throw DataError("the split left no training window");
  if (!split.note.empty()) spdlog::warn("window: {}", split.note);

  WindowResult result;
  std::vector<double> mean, stddev;
  if (!config.fixed_mean.empty()) {
    if (config.fixed_mean.size() != features.size() || config.fixed_std.size() != features.size())
      throw DataError("standardization statistics for " + std::to_string(config.fixed_mean.size()) + " features, the windows have " +
                      std::to_string(features.size()));
    mean = config.fixed_mean;
    stddev = config.fixed_std;
  } else {
    feature_statistics(logs, windows, split.train, n, features.size(), alt_index, mean, stddev);
  }
  const bool indexed = config.layout && *config.layout == "index";
  result.train = build_set(logs, windows, split.train, n, features, alt_index, mean, stddev, indexed);
  if (config.standardize == "per_split" && config.fixed_mean.empty())
    feature_statistics(logs, windows, split.test, n, features.size(), alt_index, mean, stddev);
  result.test = build_set(logs, windows, split.test, n, features, alt_index, mean, stddev, indexed);

  nlohmann::json provenance = nlohmann::json::array();
  for (const auto& log : logs) provenance.push_back({{"path", log.path}, {"rows", log.rows()}});
  nlohmann::json info = {{"split", {{"method", config.split.method},
                                    {"test_fraction", config.split.test_fraction},
                                    {"seed", config.split.seed}}},
                         {"standardize", config.standardize},
                         {"feature_definition_version", kFeatureDefinitionVersion},
                         {"features_carry_heading", carries_heading},
                         {"sources", provenance},
                         {"provenance", provenance_stages}};
  // Resampled windows say how (the checkpoint carries it to eval and predict); others are as before.
  if (resample) info["resample"] = resample->to_json();
  result.input_rate_hz = resample ? measured : rate;
  for (auto* set : {&result.train, &result.test}) {
    set->rate_hz = rate;
    set->info = info;
  }
  result.train.info["split_part"] = "train";
  result.test.info["split_part"] = "test";
  std::set<std::int32_t> train_traj(result.train.trajectory.begin(), result.train.trajectory.end());
  std::set<std::int32_t> test_traj(result.test.trajectory.begin(), result.test.trajectory.end());
  result.report = {{"windows", {{"total", windows.size()}, {"train", split.train.size()}, {"test", split.test.size()},
                                {"dropped_by_split", windows.size() - split.train.size() - split.test.size()}}},
                   {"n", n},
                   {"stride", config.stride},
                   {"features", features},
                   {"features_carry_heading", carries_heading},
                   {"feature_definition_version", kFeatureDefinitionVersion},
                   {"rate_hz", rate},
                   {"split", info["split"]},
                   {"test_share", test_share(split)},
                   {"test_trajectories", std::vector<std::int32_t>(test_traj.begin(), test_traj.end())},
                   {"train_trajectories", std::vector<std::int32_t>(train_traj.begin(), train_traj.end())},
                   {"standardize", config.standardize},
                   {"statistics", {{"train", stats_json(result.train)}, {"test", stats_json(result.test)}}},
                   {"sources", provenance},
                   {"timings", {{"load_s", load_s}, {"build_s", since(t1)}}}};
  if (config.duration_s > 0.0) result.report["duration_s"] = config.duration_s;
  if (resample) result.report["resample"] = info["resample"];
  return result;
}

void write_window_outputs(const WindowResult& result, const std::string& out_dir) {
  save_windows(result.train, out_dir + "/train.safetensors");
  save_windows(result.test, out_dir + "/test.safetensors");
}

}  // namespace wavedir::data
