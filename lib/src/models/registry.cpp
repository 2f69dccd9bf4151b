// The list of model types and everything derived from it: make_model() and the `train`
// section's model.* declarations.
#include "wavedir/models/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "wavedir/core/error.hpp"
#include "wavedir/core/json_text.hpp"

namespace wavedir::models {

// Each entry lives beside its model, in lib/src/models/<type>_model.cpp.
const ModelType& lstm_model_type();
const ModelType& mlstm_model_type();
const ModelType& mlp_model_type();
const ModelType& cnn_model_type();
const ModelType& resnet18_model_type();
const ModelType& transformer_model_type();
const ModelType& linear_model_type();

const std::vector<const ModelType*>& model_registry() {
  static const std::vector<const ModelType*> registry = {
      &lstm_model_type(),
      &mlstm_model_type(),
      &mlp_model_type(),
      &cnn_model_type(),
      &resnet18_model_type(),
      &transformer_model_type(),
      &linear_model_type(),
  };
  return registry;
}

namespace {

std::string joined(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

}  // namespace

const std::vector<std::string>& model_types() {
  static const std::vector<std::string> types = [] {
    std::vector<std::string> t;
    for (const auto* e : model_registry()) t.push_back(e->name);
    return t;
  }();
  return types;
}

// Every registered type is implemented; the pair stays for callers that ask.
const std::vector<std::string>& available_model_types() { return model_types(); }

bool model_available(const std::string& type) {
  const auto& a = available_model_types();
  return std::find(a.begin(), a.end(), type) != a.end();
}

const ModelType& find_model_type(const std::string& name) {
  for (const auto* e : model_registry())
    if (e->name == name) return *e;
  throw ConfigError("model type '" + name + "' is unknown (choices: " + joined(model_types()) + ")");
}

const params::Param* find_hyperparameter(const ModelType& type, const std::string& name) {
  for (const auto& p : type.hyperparameters)
    if (p.name == name) return &p;
  return nullptr;
}

std::optional<std::string> check_positive_int_list(const nlohmann::json& v) {
  bool ok = v.is_array() && !v.empty() && v.size() <= static_cast<std::size_t>(kMaxLayers);
  if (ok)
    for (const auto& e : v)
      ok = ok && e.is_number_integer() && e.get<long long>() >= 1 && e.get<long long>() <= kMaxLayerWidth;
  if (!ok)
    return "must be a non-empty list of at most " + std::to_string(kMaxLayers) + " integers from 1 to " +
           std::to_string(kMaxLayerWidth);
  return std::nullopt;
}

std::optional<std::string> check_odd(const nlohmann::json& v) {
  if (!v.is_number_integer() || v.get<long long>() % 2 == 0) return "must be odd (padding kernel/2 keeps the length)";
  return std::nullopt;
}

nlohmann::json resolve_hyperparameters(const ModelType& type, const nlohmann::json& config) {
  params::Section section{"model", "", type.hyperparameters};
  nlohmann::json given = nlohmann::json::object();
  for (const auto& p : type.hyperparameters)
    if (config.contains(p.name) && !config.at(p.name).is_null()) given[p.name] = config.at(p.name);
  const auto problems = params::validate({&section}, nlohmann::json{{"model", given}}, "model config");
  if (!problems.empty()) {
    std::string msg;
    for (const auto& pr : problems) msg += (msg.empty() ? "" : "; ") + type.name + " " + pr.pointer + ": " + pr.message;
    throw ConfigError("model config: " + msg);
  }
  return params::with_defaults(section, given);
}

namespace {

Index positive_int(const nlohmann::json& config, const char* key, long long max) {
  if (!config.contains(key)) throw ConfigError(std::string("model config: '") + key + "' is missing");
  const auto& v = config.at(key);
  if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > max)
    throw ConfigError(std::string("model config: '") + key + "' must be an integer from 1 to " + std::to_string(max) + ", got " +
                      v.dump());
  return Index(v.get<long long>());
}

// The config's "loss" (absent: the paper's mse). A name this build does not know is refused by
// name: a checkpoint of a newer build's loss must not be read with the wrong head.
nn::Loss model_loss(const nlohmann::json& config) {
  if (!config.contains("loss")) return nn::Loss::Mse;
  const auto& v = config.at("loss");
  const auto loss = v.is_string() ? nn::parse_loss(v.get<std::string>()) : std::nullopt;
  if (!loss)
    throw ConfigError("model config: loss " + json_for_message(v) + " is not one this build knows (" + joined(nn::loss_names()) +
                      "): use the wavedir that wrote it");
  return *loss;
}

template <typename T>
ModelBuilder<T> builder(const ModelType& type);
template <>
ModelBuilder<float> builder<float>(const ModelType& type) { return type.build_float; }
template <>
ModelBuilder<double> builder<double>(const ModelType& type) { return type.build_double; }

}  // namespace

template <typename T>
std::unique_ptr<Model<T>> make_model(const nlohmann::json& config, std::uint64_t seed) {
  if (!config.is_object() || !config.contains("type") || !config.at("type").is_string())
    throw ConfigError("model config: 'type' (a string) is missing");
  const ModelType& type = find_model_type(config.at("type").get<std::string>());
  const Index features = positive_int(config, "features", kMaxFeatures);
  const Index steps = positive_int(config, "steps", kMaxSteps);
  nlohmann::json hyperparameters = resolve_hyperparameters(type, config);
  // What a model's input stage reads of the windows (models/spectral_input.hpp): not a
  // hyperparameter a user sets, train writes it from the window file.
  if (config.contains("window")) hyperparameters["window"] = config.at("window");
  std::unique_ptr<Model<T>> model = builder<T>(type)(features, steps, hyperparameters, model_loss(config));
  Rng rng(seed);
  model->reset_parameters(rng);
  model->mark_params_changed();
  return model;
}

template std::unique_ptr<Model<float>> make_model<float>(const nlohmann::json&, std::uint64_t);
template std::unique_ptr<Model<double>> make_model<double>(const nlohmann::json&, std::uint64_t);

namespace {

// One flat declaration for `name`, merged over the types that declare it (the header's rule).
params::Param merged_declaration(const std::string& name) {
  std::vector<std::pair<std::string, std::string>> helps;  // help text -> the types giving it
  std::string defaults;
  const params::Param* first = nullptr;
  params::Param merged;
  bool defaults_agree = true, default_type_uses = false;
  for (const auto* type : model_registry()) {
    const params::Param* p = find_hyperparameter(*type, name);
    if (!p) continue;
    if (!first) {
      first = p;
      merged = *p;
    } else {
      if (p->type != first->type) throw std::logic_error("model registry: '" + name + "' is declared with two types");
      defaults_agree = defaults_agree && p->default_value == first->default_value;
      if (merged.min && p->min) merged.min = std::min(*merged.min, *p->min); else merged.min.reset();
      if (merged.max && p->max) merged.max = std::max(*merged.max, *p->max); else merged.max.reset();
    }
    default_type_uses = default_type_uses || type == model_registry().front();
    auto it = std::find_if(helps.begin(), helps.end(), [&](const auto& h) { return h.first == p->help; });
    if (it == helps.end()) helps.emplace_back(p->help, type->name);
    else it->second += ", " + type->name;
    defaults += (defaults.empty() ? "" : ", ") + type->name + " " + p->default_value.dump();
  }
  merged.name = "model." + name;
  merged.help.clear();
  for (const auto& [help, types] : helps) merged.help += (merged.help.empty() ? "" : "; ") + types + ": " + help;
  if (!(default_type_uses && defaults_agree)) {
    merged.default_value = nullptr;
    merged.help += " (default " + (defaults_agree ? first->default_value.dump() : defaults) + ")";
  }
  return merged;
}

std::optional<std::string> model_type_available(const params::Json& v) {
  if (v.is_string() && !model_available(v.get<std::string>()))
    return "model type \"" + v.get<std::string>() + "\" is not available yet (available: " + joined(available_model_types()) + ")";
  return std::nullopt;
}

}  // namespace

std::vector<params::Param> train_model_params() {
  std::vector<params::Param> out;
  std::string types;
  for (const auto* e : model_registry()) types += (types.empty() ? "" : ", ") + e->name + (types.empty() ? " (the paper's)" : "");
  out.push_back({"model.type", params::Type::String, model_registry().front()->name, {}, {}, model_types(),
                 "model: " + types, model_type_available});
  std::vector<std::string> names;
  for (const auto* e : model_registry())
    for (const auto& p : e->hyperparameters)
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  for (const auto& n : names) out.push_back(merged_declaration(n));
  return out;
}

}  // namespace wavedir::models
