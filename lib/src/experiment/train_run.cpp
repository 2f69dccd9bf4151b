#include "wavedir/experiment/train_run.hpp"

#include <cmath>

#include "wavedir/core/angles.hpp"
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

TrainRun run_train(const nlohmann::json& config, const data::WindowSet& train_set, const train::TrainCallbacks& callbacks) {
  const auto train_config = train::train_config_from_json(config.at("train"));
  auto trained = train::train_model(train_set, train_config, nullptr, callbacks);
  TrainRun run;
  run.model = std::move(trained.model);
  run.result = trained.result;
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
  nlohmann::json history = nlohmann::json::array();
  double wps = 0.0;
  for (const auto& e : run.result.history) {
    history.push_back({{"epoch", e.epoch}, {"train_loss", e.train_loss},
                       {"val_loss", e.val_loss ? nlohmann::json(*e.val_loss) : nlohmann::json()},
                       {"windows_per_s", e.windows_per_s}, {"seconds", e.seconds}});
    wps += e.windows_per_s;
  }
  run.results = {{"history", history},
                 {"final_train_loss", run.result.history.empty() ? nlohmann::json() : nlohmann::json(run.result.history.back().train_loss)},
                 {"train_windows", run.result.train_windows},
                 {"val_windows", run.result.val_windows},
                 {"windows_per_s", run.result.history.empty() ? 0.0 : wps / static_cast<double>(run.result.history.size())},
                 {"parameters", run.model->num_params()},
                 {"model", run.model->config()},
                 {"stopped_early", run.result.stopped_early},
                 {"training_mean_rel_deg", rad_to_deg(dirs.mean_rel)},
                 {"training_mean_wave_dir_deg", wrap360(rad_to_deg(dirs.mean_wave_dir))}};
  return run;
}

void save_train_run(const TrainRun& run, const std::string& path) {
  models::Metadata meta;
  for (auto it = run.checkpoint_meta.begin(); it != run.checkpoint_meta.end(); ++it) meta[it.key()] = it.value().get<std::string>();
  models::save_checkpoint(*run.model, path, meta);
}

}  // namespace wavedir::experiment
