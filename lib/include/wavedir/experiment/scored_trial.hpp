#pragma once
// One trial of a trial-engine front end (compare, sweep): train on a window set, score on
// another, as the engine's TrialOutcome. Shared so that both commands train and score alike.
#include <functional>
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

// `trial_config` holds the trial's train section (and clean/segment, recorded for raw-log
// prediction). Returns metrics (every metric of the evaluation on `test`), timings (train_s,
// windows_per_s) and extra {test_windows, model {<config>, parameters}, training
// {final_train_loss, train_windows, val_windows, epochs_run}}. A DataError of the training (a
// non-finite loss, a set that does not fit) is a !ok outcome with the reason; `epoch_done` after
// each epoch. `resume` says where an interrupted training keeps its state and whether to
// continue one (trial_resume).
TrialOutcome train_and_score(const nlohmann::json& trial_config, const data::WindowSet& train, const data::WindowSet& test,
                             const metrics::EvalConfig& eval_config, const std::function<void()>& epoch_done,
                             const TrainResume& resume = {});

// A trial's training state: spec.state_path, continued when it matches `trial_config`, the
// trial's data hash and this build (else a warning and a fresh start).
TrainResume trial_resume(const TrialSpec& spec, const nlohmann::json& trial_config);

// A model config without what is not a hyperparameter (type, features, steps, parameters).
nlohmann::json model_hyperparameters(const nlohmann::json& model_config);

}  // namespace wavedir::experiment
