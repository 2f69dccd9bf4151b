#pragma once
// `wavedir train` as a library function: window files in, a checkpoint that alone is enough to
// predict on a raw log out (DESIGN.md §4), plus the training report's results.
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/data/window_set.hpp"
#include "wavedir/models/model.hpp"
#include "wavedir/train/trainer.hpp"

namespace wavedir::experiment {

struct TrainRun {
  std::unique_ptr<models::Model<float>> model;
  train::TrainResult result;
  nlohmann::json checkpoint_meta;  // string values: what save_checkpoint stores
  nlohmann::json results;          // for the report: history, windows/s, baselines' inputs
};

// Circular mean of the training relative direction (the constant predictor) and of the
// training wave direction wrap(yaw - rel) (for the heading shortcut), radians.
struct TrainingDirections {
  double mean_rel = 0.0, mean_wave_dir = 0.0;
};
TrainingDirections training_directions(const data::WindowSet& train_set);

// `config` holds the resolved train section and the clean/segment sections that a raw log
// must go through before the model sees it. When training stops on a non-finite loss or Ctrl-C
// and `save_on_stop` is not empty, the last good parameters are saved there (metadata
// "incomplete" = the reason) before the error propagates.
TrainRun run_train(const nlohmann::json& config, const data::WindowSet& train_set,
                   const train::TrainCallbacks& callbacks = {}, const std::string& save_on_stop = "");

void save_train_run(const TrainRun& run, const std::string& path);

}  // namespace wavedir::experiment
