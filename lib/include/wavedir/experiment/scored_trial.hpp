#pragma once
// One trial of a trial-engine front end (compare, sweep): train on a window set, score on
// another. Shared so that both commands train and score alike; ScoredTrial is the trial's
// outcome typed, and its trial-file fields are written and read here only.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/experiment/trial_engine.hpp"
#include "wavedir/metrics/eval_params.hpp"

namespace wavedir::experiment {

// The windows of a `wavedir window` folder (DIR/train.safetensors, DIR/test.safetensors),
// checked to belong together and hashed. DataError for a missing or unreadable file, features or
// n that differ, or an empty set.
struct WindowFolder {
  std::string train_path, test_path, train_sha, test_sha;
  data::WindowSet train, test;
};
WindowFolder load_window_folder(const std::string& dir);
// A trial's training and test windows, made in memory: DataError naming `where` for an empty set.
void check_window_pair(const data::WindowSet& train, const data::WindowSet& test, const std::string& where);

struct TrialTimings {
  std::optional<double> train_s, windows_per_s;  // the training's seconds and mean windows/s
};
struct TrainingSummary {
  nlohmann::json final_train_loss;  // a number, or null when the training recorded none
  std::int64_t train_windows = 0, val_windows = 0, epochs_run = 0;
};
// compare's names of the trial's model (its row).
struct TrialLabels {
  std::string key, label, type;
};

// A scored trial. Trial file fields (beside the engine's): metrics (every metric of the
// evaluation on the test windows), timings {train_s, windows_per_s}, test_windows, model
// {<config>, parameters}, training {final_train_loss, train_windows, val_windows, epochs_run},
// and compare's key, label, type. A failed trial has its error and test_windows (and labels).
struct ScoredTrial {
  bool ok = true;
  std::string error;
  nlohmann::json metrics = nlohmann::json::object();
  TrialTimings timings;
  std::optional<std::int64_t> test_windows;
  nlohmann::json model;  // null when the trial failed
  std::optional<TrainingSummary> training;
  std::optional<TrialLabels> labels;
};
// The engine's outcome (the trial file's fields) and back from a trial file's record.
// DataError naming the field for a record whose fields have the wrong type.
TrialOutcome to_outcome(const ScoredTrial& trial);
ScoredTrial scored_trial_from_record(const nlohmann::json& record);

// `trial_config` holds the trial's train section (and clean/segment, recorded for raw-log
// prediction). Returns the scored trial (labels unset). A DataError of the training (a
// non-finite loss, a set that does not fit) is a !ok outcome with the reason; `epoch_done` after
// each epoch. `resume` says where an interrupted training keeps its state and whether to
// continue one (trial_resume).
ScoredTrial train_and_score(const nlohmann::json& trial_config, const data::WindowSet& train, const data::WindowSet& test,
                             const metrics::EvalConfig& eval_config, const std::function<void()>& epoch_done,
                             const TrainResume& resume = {});

// A trial's training state: spec.state_path, continued when it matches `trial_config`, the
// trial's data hash and this build (else a warning and a fresh start).
TrainResume trial_resume(const TrialSpec& spec, const nlohmann::json& trial_config);

// A model config without what is not a hyperparameter (type, features, steps, parameters).
nlohmann::json model_hyperparameters(const nlohmann::json& model_config);

}  // namespace wavedir::experiment
