#pragma once
// `wavedir sweep` as a library function (the paper's Table II): every configuration of the
// `sweep` grid trained (experiment::run_train) once per seed and scored on its test windows,
// aggregated as mean and sample standard deviation over the seeds; and `sweep merge`.
//
// sweep is the second front end of the trial engine (trial_engine.hpp, trial_front_end.hpp),
// beside compare: a trial is one configuration and one seed, determined by its train, eval (and
// window) sections and its data; the engine runs the trials on `jobs` threads, costliest first,
// resumes finished ones, keeps them on Ctrl-C and runs one shard of them for cluster job arrays.
//
// Data: a window folder (`data_dir`, grids over train and eval keys only), or the segmented
// logs (`inputs`): each distinct window section is windowed once, in memory, when a trial first
// needs it, and shared by every later trial of the run; its trials' data hash is the hash of the
// section, the logs' sha256 and the feature definition version (computed once, in the plan).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/experiment/results_table.hpp"
#include "wavedir/experiment/trial_front_end.hpp"
#include "wavedir/io/report.hpp"

namespace wavedir::experiment {

struct SweepData {
  std::string data_dir;             // a `wavedir window` folder, or
  std::vector<std::string> inputs;  // segmented CSVs (one per trajectory)
};

using SweepCallbacks = TrialCallbacks;

// The table: one TableRow per configuration (results_table.hpp), as JSON in `table`; `rows`
// typed. results.best: {<metric key>: {id, params, mean, lower_is_better}} for every metric with
// a better direction.
struct SweepRun {
  io::Report report{"sweep"};
  nlohmann::json table = nlohmann::json::array();
  std::vector<TableRow> rows;
  std::size_t trained = 0, reused = 0;
  nlohmann::json to_report() const { return report.to_json(); }
};

// `config`: the resolved sweep, train and eval sections, and window (with `inputs`); clean and
// segment, when given, are passed to training. Writes OUT/trials/<id>.json (format
// wavedir.sweep.trial), OUT/sweep.json, sweep.csv and sweep.md; a shard (sweep.shard K/N)
// writes only its own trials and rows. ConfigError before any work (and before OUT is created)
// for a grid key or value that does not validate, a window key with `data_dir`, or a
// configuration whose model is not valid; DataError for data that cannot be read.
SweepRun run_sweep(const nlohmann::json& config, const SweepData& data, const std::string& out_dir,
                   const SweepCallbacks& callbacks = {});

// Combines the outputs of the shards of one sweep (each a folder with sweep.json and trials/)
// into OUT: the trial files and the table an unsharded run gives. ConfigError when the folders
// hold different sweeps (their plans hash differently) or are not sweep outputs; DataError when
// a trial is missing from every folder (a shard that did not finish).
SweepRun merge_sweeps(const std::string& out_dir, const std::vector<std::string>& shard_dirs);

// Successive halving across jobs (docs/sweep.md "Halving on a cluster"). A shard of rung R
// (sweep.rung R, sweep.shard K/N) writes its trials and report to rung_shard_dir(OUT, R, K) =
// OUT/rung-R/shard-K, continuing the configurations and pause states the merge of rung R - 1
// left in OUT; sweep_output_dir is the folder a run with `config` writes (OUT itself unless a
// rung is given).
std::string rung_shard_dir(const std::string& out_dir, int rung, int shard);
std::string sweep_output_dir(const nlohmann::json& config, const std::string& out_dir);

// The merge of rung R: the trials of its shards (`shard_dirs`, or every OUT/rung-R/shard-K)
// copied into OUT/trials, ranked as one process ranks them, and OUT/rung-R.json written: the
// rungs so far, the epochs each configuration reached and the configurations that go on, with
// their pause states linked into OUT/trials. The last rung's merge also writes sweep.json,
// sweep.csv and sweep.md, the one-process run's table, and removes the pause states.
// ConfigError: no shard, shards of different plans or of another rung, a rung out of range, no
// OUT/rung-(R-1).json or one of another plan; DataError: a trial missing from every shard.
SweepRun merge_sweep_rung(const std::string& out_dir, int rung, const std::vector<std::string>& shard_dirs = {});

// What a config plans, before any work (`wavedir sweep --plan`, for scripts/slurm/submit-sweep.sh):
// {search, configurations, seeds, trials} and for halving `rungs`: [{rung, epochs,
// configurations, trials}], each rung's counts the most it can train. ConfigError as run_sweep.
nlohmann::json sweep_plan_summary(const nlohmann::json& config);

// The table as CSV (id, the varied keys, every summary metric's mean and std, parameters,
// timings) and as Markdown (the paper's Table II columns first: n, hidden, layers, lr, MAPE,
// angular score; then the other varied keys and metrics). `results` is sweep.json's results.
std::string sweep_csv(const std::vector<TableRow>& rows, const std::vector<std::string>& varied);
std::string sweep_markdown(const std::vector<TableRow>& rows, const nlohmann::json& results);

}  // namespace wavedir::experiment
