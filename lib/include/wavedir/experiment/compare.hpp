#pragma once
// `wavedir compare` as a library function (the paper's Table III): every model of the
// `compare` section trained (experiment::run_train) once per seed on DIR/train.safetensors and
// scored on DIR/test.safetensors, beside the training-free rows (constant predictor, heading
// shortcut), aggregated as mean and sample standard deviation over the seeds.
//
// compare is a front end of the trial engine (trial_engine.hpp, trial_front_end.hpp): a trial is
// one model and one seed, determined by its train section, the eval section and the windows'
// sha256; the engine runs the trials on `jobs` threads, resumes finished ones and keeps them on
// Ctrl-C.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/experiment/results_table.hpp"
#include "wavedir/experiment/trial_front_end.hpp"
#include "wavedir/io/report.hpp"

namespace wavedir::experiment {

using CompareCallbacks = TrialCallbacks;

// The table: one TableRow per model, then the training-free rows (results_table.hpp), as JSON
// in `table`; `rows` typed.
struct CompareRun {
  io::Report report{"compare"};  // compare.json: the table and the trials in results
  nlohmann::json table = nlohmann::json::array();
  std::vector<TableRow> rows;
  std::size_t trained = 0, reused = 0;
  nlohmann::json to_report() const { return report.to_json(); }
};

// `config`: the resolved compare, train and eval sections (clean and segment too, when given,
// are passed to training). `data_dir` holds train.safetensors and test.safetensors. Writes
// OUTDIR/trials/<key>-seed<k>.json (format wavedir.compare.trial, format_version 2: the trial
// engine's fields plus key, label, type, test_windows, model {parameters, config}, training
// {final_train_loss, train_windows, val_windows, epochs_run}), OUTDIR/compare.json, compare.csv
// and compare.md. ConfigError (before any training, and before OUTDIR is created) for a model
// that is not available or a bad hyperparameter; DataError for windows that cannot be read. A
// trial whose training fails on the data (a non-finite loss) is a row with null metrics and
// the reason.
CompareRun run_compare(const std::string& data_dir, const nlohmann::json& config, const std::string& out_dir,
                       const CompareCallbacks& callbacks = {});

// "<key>-seed<k>.json"
std::string trial_file_name(const std::string& key, std::uint64_t seed);

// The table as CSV (one row per table row) and as Markdown in the style of the paper's Table III
// plus the extra columns and the training-free rows; `context` is compare.json's results.
std::string compare_csv(const std::vector<TableRow>& rows);
std::string compare_markdown(const std::vector<TableRow>& rows, const nlohmann::json& context);

}  // namespace wavedir::experiment
