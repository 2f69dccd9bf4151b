#pragma once
// The `train` config section (docs/design.md §5), declared once, and its typed form.
// n, the features and the standardization come from the window file, not from this section.
// Its model.* parameters are the model registry's (models/registry.hpp), declared there once.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/nn/loss.hpp"

namespace wavedir::train {

struct TrainConfig {
  // The model's type and hyperparameters ({"type": "lstm", "hidden": 20, "layers": 1});
  // features and steps are added from the window file (see model_config()).
  nlohmann::json model = {{"type", "lstm"}, {"hidden", 20}, {"layers", 1}};
  // The paper's mse over (cos, sin), or the von Mises NLL (the model then outputs a concentration
  // too: nn/loss.hpp); model_config() passes it to the model, whose head width follows it.
  nn::Loss loss = nn::Loss::Mse;
  double lr = 1e-3;
  int epochs = 50;
  int batch_size = 32;
  std::uint64_t seed = 0;
  int threads = 1;
  double clip_grad_norm = 0.0;  // 0: off
  double val_fraction = 0.0;    // 0: no validation split (unless a validation set is given)
  // null or "windows": val_fraction of the windows at random; "trajectories": whole input logs
  // (each window's source log, WindowSet::trajectory) until they hold val_fraction of the windows.
  std::optional<std::string> val_split;
  // null or "none"; "validation" (a von_mises model with validation windows): after training,
  // the scale of the concentrations that the validation windows make most likely
  // (vonmises::fit_kappa_scale), kept in the checkpoint and applied by eval and predict.
  std::optional<std::string> kappa_calibration;
  bool split_by_trajectory() const { return val_split.value_or("windows") == "trajectories"; }
  bool calibrate_kappa() const { return kappa_calibration.value_or("none") == "validation"; }
  int patience = 0;             // epochs without a better validation loss before stopping; 0: off
  double weight_decay = 0.0;    // Adam's L2 term; 0: off
};

// The `train` section's declarations, bound to TrainConfig (core/param_binder.hpp).
const params::SectionBinder<TrainConfig>& train_binder();
const params::Section& train_section();


// The model config for make_model(): the section's model object plus features and steps, and
// "loss" when it is not the paper's mse.
nlohmann::json model_config(const TrainConfig& config, std::int64_t features, std::int64_t steps);
// The same for the windows of `windows`: a model whose input stage reads them (train.model.input
// "spectral") gets their description too (models/spectral_input.hpp).
nlohmann::json model_config(const TrainConfig& config, const data::WindowSet& windows);

}  // namespace wavedir::train
