// make_model: the one place that maps a `type` string to a Model implementation.
#include <algorithm>

#include "wavedir/core/error.hpp"
#include "wavedir/models/cnn_model.hpp"
#include "wavedir/models/lstm_model.hpp"
#include "wavedir/models/mlp_model.hpp"
#include "wavedir/models/mlstm_model.hpp"
#include "wavedir/models/resnet18_model.hpp"
#include "wavedir/models/transformer_model.hpp"
#include "wavedir/models/model.hpp"

namespace wavedir::models {

const std::vector<std::string>& model_types() {
  static const std::vector<std::string> types = {"lstm", "mlstm", "mlp", "cnn", "resnet18", "transformer"};
  return types;
}

bool model_available(const std::string& type) {
  const auto& a = available_model_types();
  return std::find(a.begin(), a.end(), type) != a.end();
}

const std::vector<std::string>& available_model_types() {
  static const std::vector<std::string> types = {"lstm", "mlstm", "mlp", "cnn", "resnet18", "transformer"};
  return types;
}

namespace {

std::string available_list() {
  std::string s;
  for (const auto& t : available_model_types()) s += (s.empty() ? "" : ", ") + t;
  return s;
}

Index positive_int(const nlohmann::json& config, const char* key, Index fallback) {
  if (!config.contains(key)) {
    if (fallback > 0) return fallback;
    throw ConfigError(std::string("model config: '") + key + "' is missing");
  }
  const auto& v = config.at(key);
  if (!v.is_number_integer() || v.get<long long>() < 1)
    throw ConfigError(std::string("model config: '") + key + "' must be an integer >= 1, got " + v.dump());
  return Index(v.get<long long>());
}

// A number > 0 (e.g. "width": 0.25), or `fallback` when absent.
double positive_number(const nlohmann::json& config, const char* key, double fallback) {
  if (!config.contains(key)) return fallback;
  const auto& v = config.at(key);
  if (!v.is_number() || !(v.get<double>() > 0.0))
    throw ConfigError(std::string("model config: '") + key + "' must be a number > 0, got " + v.dump());
  return v.get<double>();
}

// A list of integers >= 1 (e.g. "units": [64, 64]), or `fallback` when absent.
std::vector<Index> positive_int_list(const nlohmann::json& config, const char* key, std::vector<Index> fallback) {
  if (!config.contains(key)) return fallback;
  const auto& v = config.at(key);
  std::vector<Index> out;
  bool ok = v.is_array() && !v.empty();
  if (ok)
    for (const auto& e : v) {
      if (!e.is_number_integer() || e.get<long long>() < 1) ok = false;
      else out.push_back(Index(e.get<long long>()));
    }
  if (!ok) throw ConfigError(std::string("model config: '") + key + "' must be a non-empty list of integers >= 1, got " + v.dump());
  return out;
}

}  // namespace

template <typename T>
std::unique_ptr<Model<T>> make_model(const nlohmann::json& config, std::uint64_t seed) {
  if (!config.is_object() || !config.contains("type") || !config.at("type").is_string())
    throw ConfigError("model config: 'type' (a string) is missing");
  const std::string type = config.at("type").get<std::string>();
  const auto& types = model_types();
  if (std::find(types.begin(), types.end(), type) == types.end())
    throw ConfigError("model type '" + type + "' is unknown (choices: lstm, mlstm, mlp, cnn, resnet18, transformer)");
  if (!model_available(type))
    throw ConfigError("model type '" + type + "' is not available yet (available: " + available_list() + ")");

  const Index features = positive_int(config, "features", 0);
  const Index steps = positive_int(config, "steps", 0);
  std::unique_ptr<Model<T>> model;
  if (type == "lstm")
    model = std::make_unique<LstmModel<T>>(features, steps, positive_int(config, "hidden", 20), positive_int(config, "layers", 1));
  else if (type == "mlstm")
    model = std::make_unique<MlstmModel<T>>(features, steps, positive_int(config, "hidden", 20), positive_int(config, "layers", 1));
  else if (type == "transformer")
    model = std::make_unique<TransformerModel<T>>(features, steps, positive_int(config, "d_model", 32), positive_int(config, "heads", 4),
                                                  positive_int(config, "ff", 64), positive_int(config, "layers", 1));
  else if (type == "mlp")
    model = std::make_unique<MlpModel<T>>(features, steps, positive_int_list(config, "units", {64, 64}));
  else if (type == "cnn")
    model = std::make_unique<CnnModel<T>>(features, steps, positive_int_list(config, "channels", {32, 64}),
                                          positive_int(config, "kernel", 3));
  else if (type == "resnet18")
    model = std::make_unique<Resnet18Model<T>>(features, steps, positive_number(config, "width", 1.0));
  Rng rng(seed);
  model->reset_parameters(rng);
  return model;
}

template std::unique_ptr<Model<float>> make_model<float>(const nlohmann::json&, std::uint64_t);
template std::unique_ptr<Model<double>> make_model<double>(const nlohmann::json&, std::uint64_t);

}  // namespace wavedir::models
