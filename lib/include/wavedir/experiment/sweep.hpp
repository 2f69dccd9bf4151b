#pragma once
// `wavedir sweep` as a library function (the paper's Table II): every configuration of the
// `sweep` grid trained (experiment::run_train) once per seed and scored on its test windows,
// aggregated as mean and sample standard deviation over the seeds; and `sweep merge`.
//
// sweep is the second front end of the trial engine (trial_engine.hpp), beside compare: a
// trial is one configuration and one seed, determined by its train, eval (and window) sections
// and its data; the engine runs the trials on `jobs` threads, costliest first, resumes finished
// ones, keeps them on Ctrl-C and runs one shard of them for cluster job arrays.
//
// Data: a window folder (`data_dir`, grids over train and eval keys only), or the segmented
// logs (`inputs`): each distinct window section is windowed once, when a trial first needs it,
// into OUT/windows/<hash>/ (the hash of the section, the logs' sha256 and the feature
// definition version), and reused by every later trial and run.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/io/report.hpp"

namespace wavedir::experiment {

struct SweepData {
  std::string data_dir;             // a `wavedir window` folder, or
  std::vector<std::string> inputs;  // segmented CSVs (one per trajectory)
};

struct SweepCallbacks {
  // After each trial (trained or reused): done, total, its id, reused. Under a lock.
  std::function<void(std::size_t done, std::size_t total, const std::string& trial, bool reused)> on_trial;
  // After every training epoch of any trial: epochs done and total. Under the same lock.
  std::function<void(std::int64_t done, std::int64_t total)> on_epoch;
};

// results.table row: {id, index (in the full grid), params {<varied key>: value},
//   metrics {<metric key>: {mean, std, values}} for the metrics::MetricLevel::Seeds metrics,
//   timings {train_s, windows_per_s: {mean, std, values}}, model {type, <hyperparameters>,
//   parameters}, windows {train, test}, seeds, trials_ok, failed [{seed, error}]}.
// results.best: {<metric key>: {id, params, mean}} for every metric with a better direction.
struct SweepRun {
  io::Report report{"sweep"};
  nlohmann::json table = nlohmann::json::array();
  std::size_t trained = 0, reused = 0;
  nlohmann::json to_report() const { return report.to_json(); }
};

// `config`: the resolved sweep, train and eval sections, and window (with `inputs`); clean and
// segment, when given, are passed to training. Writes OUT/trials/<id>.json (format
// wavedir.sweep.trial), OUT/windows/<hash>/ (with inputs), OUT/sweep.json, sweep.csv and
// sweep.md; a shard (sweep.shard K/N) writes only its own trials and rows. ConfigError before
// any work (and before OUT is created) for a grid key or value that does not validate, a
// window key with `data_dir`, or a configuration whose model is not valid; DataError for data
// that cannot be read.
SweepRun run_sweep(const nlohmann::json& config, const SweepData& data, const std::string& out_dir,
                   const SweepCallbacks& callbacks = {});

// Combines the outputs of the shards of one sweep (each a folder with sweep.json and trials/)
// into OUT: the trial files and the table an unsharded run gives. ConfigError when the folders
// hold different sweeps (their plans hash differently) or are not sweep outputs; DataError when
// a trial is missing from every folder (a shard that did not finish).
SweepRun merge_sweeps(const std::string& out_dir, const std::vector<std::string>& shard_dirs);

// The table as CSV (id, the varied keys, every summary metric's mean and std, parameters,
// timings) and as Markdown (the paper's Table II columns first: n, hidden, layers, lr, MAPE,
// angular score; then the other varied keys and metrics). `results` is sweep.json's results.
std::string sweep_csv(const nlohmann::json& table, const std::vector<std::string>& varied);
std::string sweep_markdown(const nlohmann::json& table, const nlohmann::json& results);

}  // namespace wavedir::experiment
