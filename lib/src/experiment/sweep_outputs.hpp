#pragma once
// What `wavedir sweep` and its merges share (sweep.cpp, sweep_rungs.cpp): the trial format, a
// row's model, the table and outputs from a set of trials, and reading a shard's report.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/experiment/sweep.hpp"
#include "wavedir/experiment/trial_engine.hpp"

namespace wavedir::experiment {

constexpr const char* kSweepTrialFormat = "wavedir.sweep.trial";
constexpr int kSweepTrialFormatVersion = 1;

// A sweep row's model: its type, hyperparameters and size.
nlohmann::json sweep_model(const nlohmann::json& model_config, const nlohmann::json& parameters);

// The table, the best rows and the files (OUT/sweep.json, sweep.csv, sweep.md), for a run and
// for a merge alike; `results_base` is results without table, best, trials, trained, reused.
void write_sweep_outputs(SweepRun& out, const TrialEngineResult& run, const nlohmann::json& results_base,
                         const std::string& out_dir);

// DIR/sweep.json, a report of `wavedir sweep` (bounded, parsed strictly); ConfigError when it is
// missing or another command's, DataError when it cannot be read.
nlohmann::json read_sweep_report(const std::string& dir);

// The merge's report: the shard's config (one job's: shard 1/1, every rung) and its inputs.
void start_merge_report(io::Report& report, const nlohmann::json& shard_report);

}  // namespace wavedir::experiment
