#pragma once
// The `compare` config section (docs/design.md §5), declared once, and its typed form: which models
// `wavedir compare` trains on the same windows, over which seeds, with which shared
// hyperparameters, and how many trials run at once.
//
// Shared values (the paper: "hyperparameters shared with our LSTM model are set to the same
// values"): the `train` section's lr, epochs, batch_size and every other training option apply
// to every model unless its model object overrides lr, epochs or batch_size; n comes from the
// windows, so it is the same for all; with share_lstm_hyperparameters the mLSTM takes the LSTM's
// hidden and layers and the Transformer its layers, unless the model object gives them. "The
// LSTM's" values are those of the first lstm entry of `models`, else train.model's.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/core/param_binder.hpp"
#include "wavedir/core/params.hpp"

namespace wavedir::experiment {

struct CompareModel {
  std::string key;      // file-name-safe id: trials/<key>-seed<k>.json ("lstm" unless given)
  std::string label;    // the table's row name ("LSTM (proposed)", "ResNet-18", ...)
  nlohmann::json model; // the train.model object: type and hyperparameters, sharing applied
  std::optional<double> lr;
  std::optional<int> epochs, batch_size;
};

struct CompareConfig {
  std::vector<CompareModel> models;  // default: the paper's six (the `models` declaration)
  std::vector<std::uint64_t> seeds{0, 1, 2};
  int jobs = 1;
  bool share_lstm_hyperparameters = true;
};

// The `compare` section's declarations, bound to CompareConfig (core/param_binder.hpp): the
// models as given; read_compare_config then applies the LSTM's shared values.
const params::SectionBinder<CompareConfig>& compare_binder();
const params::Section& compare_section();

// Keys of a model object that belong to compare, not to the model: key, label, lr, epochs,
// batch_size. Every other key goes to train.model.
const std::vector<std::string>& compare_model_reserved_keys();

// From the resolved `compare` section and the resolved `train` section (the source of the
// LSTM's shared values when `models` has no lstm entry). ConfigError naming the key for a value
// that does not validate. Whether a model type is available and its hyperparameters are valid
// is checked when the trials are planned (run_compare), before any training.
CompareConfig read_compare_config(const nlohmann::json& compare_section_json, const nlohmann::json& train_section_json);

// The default row name of a model type: "LSTM (proposed)", "mLSTM", "Transformer", "MLP", "CNN",
// "ResNet-18".
std::string default_model_label(const std::string& type);

}  // namespace wavedir::experiment
