#include "wavedir/experiment/train_run.hpp"

#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/output_plan.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::experiment {

TrainingDirections training_directions(const data::WindowSet& s) {
  CircularMean rel, wave;
  for (std::int64_t i = 0; i < s.count; ++i) {
    const double r = std::atan2(s.y[2 * i + 1], s.y[2 * i]);
    rel.add(r);
    wave.add(s.yaw[static_cast<std::size_t>(i)] - r);
  }
  return {rel.mean(), wave.mean()};
}

namespace {

models::Metadata as_metadata(const nlohmann::json& meta) {
  models::Metadata out;
  for (auto it = meta.begin(); it != meta.end(); ++it) out[it.key()] = it.value().get<std::string>();
  return out;
}

}  // namespace

TrainRun run_train(const nlohmann::json& config, const data::WindowSet& train_set, const train::TrainCallbacks& callbacks,
                   const std::string& save_on_stop) {
  const auto train_config = train::train_config_from_json(config.at("train"));
  TrainRun run;
  const auto dirs = training_directions(train_set);
  nlohmann::json window_config = train_set.info.contains("window_config") ? train_set.info["window_config"] : nlohmann::json();
  run.checkpoint_meta = {
      {"n", std::to_string(train_set.n)},
      {"rate_hz", nlohmann::json(train_set.rate_hz).dump()},
      {"feature_names", nlohmann::json(train_set.feature_names).dump()},
      {"standardization", nlohmann::json{{"mode", train_set.info.value("standardize", "train")},
                                         {"mean", train_set.feature_mean},
                                         {"std", train_set.feature_std}}
                              .dump()},
      {"train_config", config.at("train").dump()},
      {"clean_config", config.value("clean", nlohmann::json::object()).dump()},
      {"segment_config", config.value("segment", nlohmann::json::object()).dump()},
      {"window_config", window_config.dump()},
      {"training_mean_rel_deg", nlohmann::json(rad_to_deg(dirs.mean_rel)).dump()},
      {"training_mean_wave_dir_deg", nlohmann::json(wrap360(rad_to_deg(dirs.mean_wave_dir))).dump()},
      {"windows_info", train_set.info.dump()},
  };
  run.model = models::make_model<float>(train::model_config(train_config, train_set.features, train_set.steps),
                                        train_config.seed);
  train::Trainer trainer(*run.model, train_config);
  try {
    run.result = trainer.fit(train_set, nullptr, callbacks);
  } catch (const Error& e) {
    // A non-finite loss or Ctrl-C: the model holds the last parameters that gave a finite loss.
    // Keep them, marked incomplete, so hours of training are not lost; then fail as usual.
    if (!save_on_stop.empty()) {
      auto meta = as_metadata(run.checkpoint_meta);
      meta["incomplete"] = e.what();
      models::save_checkpoint(*run.model, save_on_stop, meta);
      // The one output a failed train keeps: renamed now even when a transaction holds it.
      io::OutputTransaction::publish_now(save_on_stop);
      spdlog::warn("training stopped ({}); the last good parameters are saved in {}", e.what(), save_on_stop);
    }
    throw;
  }
  nlohmann::json history = nlohmann::json::array();
  double wps = 0.0;
  for (const auto& e : run.result.history) {
    history.push_back(train::epoch_record(e));
    wps += e.windows_per_s;
  }
  run.results = {{"history", history},
                 {"final_train_loss", run.result.history.empty() ? nlohmann::json() : nlohmann::json(run.result.history.back().train_loss)},
                 {"train_windows", run.result.train_windows},
                 {"val_windows", run.result.val_windows},
                 {"parameters", run.model->num_params()},
                 {"model", run.model->config()},
                 {"stopped_early", run.result.stopped_early},
                 {"features", train_set.feature_names},
                 {"features_carry_heading", data::features_carry_heading(train_set.feature_names)},
                 {"training_mean_rel_deg", rad_to_deg(dirs.mean_rel)},
                 {"training_mean_wave_dir_deg", wrap360(rad_to_deg(dirs.mean_wave_dir))}};
  run.timings = {{"train_s", run.result.seconds},
                 {"windows_per_s", run.result.history.empty() ? 0.0 : wps / static_cast<double>(run.result.history.size())}};
  return run;
}

void save_train_run(const TrainRun& run, const std::string& path) {
  models::save_checkpoint(*run.model, path, as_metadata(run.checkpoint_meta));
}

TrainCommandResult run_train_command(const nlohmann::json& config, const std::string& data, const TrainOutputs& outputs,
                                     const train::TrainCallbacks& callbacks) {
  train::train_config_from_json(config.at("train"));  // every config error before any work
  const std::string path = std::filesystem::is_directory(data) ? data + "/train.safetensors" : data;
  const auto set = data::load_windows(path);
  // Before any training, so that nothing (not even an incomplete checkpoint) is written.
  if (set.count == 0) throw DataError(path + ": no training window to train on");
  TrainCommandResult out;
  std::string epoch_lines;
  train::TrainCallbacks wrapped = callbacks;
  wrapped.on_epoch = [&](const train::EpochStats& e) {
    epoch_lines += train::epoch_record(e).dump() + "\n";
    if (callbacks.on_epoch) callbacks.on_epoch(e);
  };
  const auto run = run_train(config, set, wrapped, outputs.checkpoint);
  save_train_run(run, outputs.checkpoint);
  if (!outputs.epochs_log.empty()) io::write_file_atomic(outputs.epochs_log, epoch_lines);
  auto& report = out.report;
  report.set_config(config);
  report.add_input(path, set.count);
  report.set_seed(config["train"]["seed"].get<std::uint64_t>());
  report.set_threads(config["train"]["threads"].get<int>());
  report.results() = run.results;
  report.results()["checkpoint"] = outputs.checkpoint;
  report.timings() = run.timings;
  report.finish();
  if (!outputs.report.empty()) report.write(outputs.report);
  return out;
}

}  // namespace wavedir::experiment
