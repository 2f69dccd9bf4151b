#include "wavedir/experiment/scored_trial.hpp"

#include <filesystem>

#include "wavedir/core/error.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/metrics/metrics.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

WindowFolder load_window_folder(const std::string& dir) {
  WindowFolder d;
  d.train_path = (fs::path(dir) / "train.safetensors").string();
  d.test_path = (fs::path(dir) / "test.safetensors").string();
  for (const auto& p : {d.train_path, d.test_path})
    if (!fs::is_regular_file(p)) throw DataError(p + ": missing (the folder must be written by `wavedir window`)");
  d.train = data::load_windows(d.train_path);
  d.test = data::load_windows(d.test_path);
  if (d.train.feature_names != d.test.feature_names || d.train.n != d.test.n)
    throw DataError(dir + ": train.safetensors and test.safetensors differ in their features or n");
  if (d.train.count == 0) throw DataError(d.train_path + ": no training window");
  if (d.test.count == 0) throw DataError(d.test_path + ": no test window");
  d.train_sha = sha256_file_hex(d.train_path);
  d.test_sha = sha256_file_hex(d.test_path);
  return d;
}

Json model_hyperparameters(const Json& model_config) {
  Json h = Json::object();
  for (auto it = model_config.begin(); it != model_config.end(); ++it)
    if (it.key() != "type" && it.key() != "features" && it.key() != "steps" && it.key() != "parameters")
      h[it.key()] = it.value();
  return h;
}

TrainResume trial_resume(const TrialSpec& spec, const Json& trial_config) {
  TrainResume r;
  r.path = spec.state_path;
  r.resume = !spec.state_path.empty();
  r.required = false;
  r.config_sha256 = sha256_hex(io::canonical_dump(trial_config));
  r.data_sha256 = spec.data_hash;
  return r;
}

TrialOutcome train_and_score(const Json& trial_config, const data::WindowSet& train, const data::WindowSet& test,
                             const metrics::EvalConfig& eval_config, const std::function<void()>& epoch_done,
                             const TrainResume& resume) {
  TrialOutcome out;
  out.extra = {{"test_windows", test.count}};
  try {
    train::TrainCallbacks train_callbacks;
    train_callbacks.on_epoch = [&](const train::EpochStats&) { epoch_done(); };
    auto run = run_train(trial_config, train, train_callbacks, resume);
    const auto evaluation = metrics::evaluate(predict_samples(*run.model, test), eval_config);
    out.metrics = evaluation.metrics;
    out.timings = run.timings;
    out.extra["model"] = run.model->config();
    out.extra["model"]["parameters"] = run.model->num_params();
    out.extra["training"] = {{"final_train_loss", run.results["final_train_loss"]},
                             {"train_windows", run.result.train_windows},
                             {"val_windows", run.result.val_windows},
                             {"epochs_run", run.result.history.size()}};
  } catch (const DataError& e) {
    // Deterministic for the trial's config (a non-finite loss, a set that does not fit): a row
    // with null metrics and the reason, not a failed run.
    out.ok = false;
    out.error = e.what();
  }
  return out;
}

}  // namespace wavedir::experiment
