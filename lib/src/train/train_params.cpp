#include "wavedir/train/train_params.hpp"

#include "wavedir/core/error.hpp"
#include "wavedir/core/param_binder.hpp"
#include "wavedir/models/registry.hpp"
#include "wavedir/models/spectral_input.hpp"

namespace wavedir::train {

namespace {

using params::Json;

}  // namespace

const params::SectionBinder<TrainConfig>& train_binder() {
  static const auto& binder = params::declare_section<TrainConfig>(
      "train",
      "Model and optimization: MSE loss (or von Mises), Adam, seeded shuffling (the paper: LSTM hidden 20, 1 layer, lr 0.001, 50 "
      "epochs)",
      [](params::SectionBinder<TrainConfig>& b) {
        // model.type and every model type's hyperparameters come from the registry, which declares
        // each of them once (models/registry.hpp: how shared names such as model.layers are
        // declared); each fills its key of the model object, and null (not given) leaves the model
        // type's default to apply.
        for (const params::Param& p : models::train_model_params()) {
          const std::string key = p.name.substr(p.name.find('.') + 1);
          b.add_custom(p, [key](TrainConfig& c, const Json& j) {
            if (j.is_null())
              c.model.erase(key);
            else
              c.model[key] = j;
          });
        }
        std::vector<std::pair<std::string, nn::Loss>> losses;
        for (const auto& name : nn::loss_names()) losses.emplace_back(name, *nn::parse_loss(name));
        b.add_choice<nn::Loss>("loss",
                               "training loss: mse (the paper's, over cos and sin) or von_mises (the negative "
                               "log-likelihood of the true direction; the model also outputs a concentration, and eval "
                               "reports the coverage of its 68 % and 95 % intervals)",
                               losses, &TrainConfig::loss);
        b.add("lr", "Adam learning rate (> 0)", &TrainConfig::lr).range(0.0, 10.0).check(params::check_positive);
        b.add("epochs", "passes over the training windows", &TrainConfig::epochs).range(1, 1e6);
        b.add("batch_size", "windows per optimizer step", &TrainConfig::batch_size).range(1, 1e6);
        b.add("seed", "seed of the initialization, the shuffling and the validation split", &TrainConfig::seed)
            .range(0, 9007199254740991.0);
        b.add("threads",
              "threads inside one training run (Eigen; the kernels run on one thread unless built with OpenMP)",
              &TrainConfig::threads)
            .range(1, 1024);
        b.add("clip_grad_norm", "clip the gradients' L2 norm to this value before each step (0: off)",
              &TrainConfig::clip_grad_norm)
            .at_least(0.0);
        b.add("val_fraction", "fraction of the training windows held out for validation, at random (0: none)",
              &TrainConfig::val_fraction)
            .range(0.0, 0.9);
        b.add("val_split",
              "how the validation windows are chosen: null or \"windows\": val_fraction of the windows at random "
              "(neighbours of training windows, which overlap them); \"trajectories\": whole input logs, drawn by "
              "train.seed until they hold val_fraction of the windows (a held-out route and sea); null is left out "
              "of the config",
              &TrainConfig::val_split)
            .choices({"windows", "trajectories"})
            .omit_when_null();
        b.add("kappa_calibration",
              "von_mises models: null or \"none\": the distributions as trained; \"validation\": the concentrations' "
              "scale and an outlier share that the validation windows make most likely, so that the intervals hold "
              "what they say on data the model did not fit (docs/metrics.md \"Calibration\"); null is left out of "
              "the config",
              &TrainConfig::kappa_calibration)
            .choices({"none", "validation"})
            .omit_when_null();
        b.add(
             "patience",
             "stop after this many epochs without a better validation loss and keep the best parameters (0: off; needs "
             "validation)",
             &TrainConfig::patience)
            .range(0, 1e6);
        b.add("weight_decay", "Adam's L2 weight decay (0: off)", &TrainConfig::weight_decay).at_least(0.0);
        // Validation comes from val_fraction (train, compare and sweep hold none out otherwise).
        b.cross_check([](const TrainConfig& c, std::vector<params::KeyProblem>& out) {
          if (c.patience > 0 && c.val_fraction <= 0.0)
            out.push_back({"patience", "early stopping needs validation windows: set train.val_fraction > 0 (or "
                                       "train.patience to 0)"});
          if (c.val_split && c.val_fraction <= 0.0)
            out.push_back({"val_split", "chooses validation windows, and train.val_fraction is 0: set it > 0"});
          if (c.calibrate_kappa() && c.loss != nn::Loss::VonMises)
            out.push_back({"kappa_calibration", "scales a von_mises model's concentrations; train.loss is " +
                                                    nn::loss_name(c.loss) + ": set train.loss to \"von_mises\""});
          if (c.calibrate_kappa() && c.val_fraction <= 0.0)
            out.push_back({"kappa_calibration", "is fitted on validation windows: set train.val_fraction > 0 (and "
                                                "train.val_split \"trajectories\" for a held-out route and sea)"});
        });
      });
  return binder;
}

const params::Section& train_section() { return train_binder().section(); }

nlohmann::json model_config(const TrainConfig& config, std::int64_t features, std::int64_t steps) {
  nlohmann::json m = config.model;
  m["features"] = features;
  m["steps"] = steps;
  if (config.loss != nn::Loss::Mse) m["loss"] = nn::loss_name(config.loss);
  return m;
}

nlohmann::json model_config(const TrainConfig& config, const data::WindowSet& windows) {
  nlohmann::json m = model_config(config, windows.features, windows.steps);
  if (m.value("input", nlohmann::json()) == "spectral")
    m["window"] = models::spectral_window_description(windows.feature_names, windows.feature_mean, windows.feature_std,
                                                      windows.rate_hz);
  return m;
}

}  // namespace wavedir::train
