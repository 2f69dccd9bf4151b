#pragma once
// `wavedir compare` as a library function (the paper's Table III, issue 5): every model of the
// `compare` section trained (experiment::run_train) once per seed on DIR/train.safetensors and
// scored on DIR/test.safetensors, beside the training-free rows (constant predictor, heading
// shortcut), aggregated as mean and sample standard deviation over the seeds.
//
// Trials run in parallel (`jobs`, std::thread), each on one thread: a trial's numbers do not
// depend on the number of jobs. Each finished trial is written atomically to
// OUTDIR/trials/<key>-seed<k>.json with the hash of everything that determines it (the trial's
// train section, the eval section, the windows' sha256); a rerun reuses a trial whose file
// holds the same hash, so an interrupted comparison resumes where it stopped. Ctrl-C stops the
// running trials (wavedir::Interrupted) and keeps the finished ones.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::experiment {

struct CompareCallbacks {
  // After each trial (trained or reused): trials done so far, total, "<key>-seed<k>", reused.
  // Called under a lock, from the worker threads.
  std::function<void(std::size_t done, std::size_t total, const std::string& trial, bool reused)> on_trial;
  // After every training epoch of any trial, for progress bars: epochs done and the total over
  // all trials (a reused trial counts all its epochs). Called under the same lock.
  std::function<void(std::int64_t done, std::int64_t total)> on_epoch;
};

struct CompareRun {
  nlohmann::json report;  // the compare.json envelope (io::Report), the table in results
  nlohmann::json table;   // the rows: one per model, then the training-free rows
  std::size_t trained = 0, reused = 0;
};

// `config`: the resolved compare, train and eval sections (clean and segment too, when given,
// are recorded in the trials). `data_dir` holds train.safetensors and test.safetensors. Writes
// OUTDIR/trials/*.json, OUTDIR/compare.json, compare.csv and compare.md. ConfigError (before any
// training, and before OUTDIR is created) for a model that is not available or a bad
// hyperparameter; DataError for windows that cannot be read. A trial whose training fails on
// the data (a non-finite loss) is a row with null metrics and the reason.
CompareRun run_compare(const std::string& data_dir, const nlohmann::json& config, const std::string& out_dir,
                       const CompareCallbacks& callbacks = {});

// Mean and sample standard deviation (n - 1); std is nullopt for fewer than two values, both
// for none.
struct MeanStd {
  std::optional<double> mean, std;
  std::size_t count = 0;
};
MeanStd mean_std(const std::vector<double>& values);

// "<key>-seed<k>.json"
std::string trial_file_name(const std::string& key, std::uint64_t seed);

// The table as CSV (one row per table row) and as Markdown in the style of the paper's Table III
// plus the extra columns and the training-free rows; `context` is compare.json's results.
std::string compare_csv(const nlohmann::json& table);
std::string compare_markdown(const nlohmann::json& table, const nlohmann::json& context);

}  // namespace wavedir::experiment
