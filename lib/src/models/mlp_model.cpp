#include "wavedir/models/mlp_model.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "wavedir/core/error.hpp"
#include "wavedir/models/registry.hpp"
#include "wavedir/nn/activations.hpp"
#include "wavedir/nn/arena.hpp"
#include "wavedir/nn/linear.hpp"

namespace wavedir::models {

namespace {

nlohmann::json mlp_hyperparameters(const std::vector<Index>& units, const nlohmann::json& spectral) {
  nlohmann::json hp = {{"units", units}};
  if (!spectral.is_null()) {
    hp["input"] = "spectral";
    hp["bands_hz"] = spectral.at("bands_hz");
    hp["window"] = spectral.at("window");
  }
  return hp;
}

}  // namespace

template <typename T>
MlpModel<T>::MlpModel(Index features, Index steps, std::vector<Index> units, nn::Loss loss)
    : MlpModel(features, steps, std::move(units), loss, nlohmann::json()) {}

template <typename T>
MlpModel<T>::MlpModel(Index features, Index steps, std::vector<Index> units, nn::Loss loss, const nlohmann::json& spectral)
    : Model<T>("mlp", features, steps, mlp_hyperparameters(units, spectral), loss), units_(std::move(units)) {
  if (features < 1 || steps < 1) throw ConfigError("mlp: features and steps must be at least 1");
  if (!spectral.is_null())
    spectral_ = std::make_unique<SpectralInput<T>>(spectral.at("window"), spectral.at("bands_hz").get<std::vector<double>>(),
                                                   features, steps);
  for (Index u : units_)
    if (u < 1) throw ConfigError("mlp: every hidden layer needs at least 1 unit");
  const Index L = Index(units_.size());
  for (Index l = 0; l < L; ++l) {
    this->add_parameter("layers." + std::to_string(l) + ".weight", {units_[std::size_t(l)], width(l)});
    this->add_parameter("layers." + std::to_string(l) + ".bias", {units_[std::size_t(l)]});
  }
  this->add_head(width(L));
  this->allocate_parameters();
  for (Index l = 0; l < L; ++l) offset_.push_back(this->parameter("layers." + std::to_string(l) + ".weight").offset);
}

template <typename T>
void MlpModel<T>::reset_parameters(Rng& rng) {
  // nn.Linear: weight and bias U(-1/sqrt(fan_in), 1/sqrt(fan_in)), layer by layer in table order.
  for (Index l = 0; l < Index(units_.size()); ++l)
    fill_uniform(this->params() + offset_[std::size_t(l)], units_[std::size_t(l)] * (width(l) + 1),
                 1.0 / std::sqrt(double(width(l))), rng);
  this->reset_head(rng);
}

template <typename T>
double MlpModel<T>::macs_per_window() const {
  double m = 0;
  for (Index l = 0; l < Index(units_.size()); ++l) m += double(width(l)) * double(units_[std::size_t(l)]);
  return m + 2.0 * double(width(Index(units_.size())));
}

template <typename T>
void MlpModel<T>::plan_workspaces(Index batch) {
  Index widest = 1;
  for (Index u : units_) widest = std::max(widest, u);
  nn::ArenaPlan<T> plan;
  act_.assign(units_.size(), nullptr);
  for (std::size_t l = 0; l < units_.size(); ++l) plan.add(&act_[l], units_[l] * batch);
  plan.add(&this->out_, this->outputs() * batch);
  plan.add(&dact_[0], widest * batch);
  plan.add(&dact_[1], widest * batch);
  if (spectral_) plan.add(&spectral_features_, spectral_->size() * batch);
  plan.allocate(arena_);
  this->dhead_in_ = units_.empty() ? nullptr : dact_[0];  // the window's own gradient is not needed
}

template <typename T>
const T* MlpModel<T>::body_forward(const T* x, Index batch) {
  x_ = x;  // [B, T, F] row-major is [T*F, B] column-major: no copy
  if (spectral_) {
    spectral_->compute(x, batch, spectral_features_);
    x_ = spectral_features_;
  }
  const T* in = x_;
  const Index L = Index(units_.size());
  for (Index l = 0; l < L; ++l) {
    const Index u = units_[std::size_t(l)];
    const T* w = this->params() + offset_[std::size_t(l)];
    nn::linear_forward(act_[std::size_t(l)], in, w, w + u * width(l), width(l), u, batch);
    nn::relu_forward(act_[std::size_t(l)], act_[std::size_t(l)], u * batch);
    in = act_[std::size_t(l)];
  }
  return in;
}

template <typename T>
void MlpModel<T>::body_backward(T* dhead_in, Index batch) {
  const Index B = batch, L = Index(units_.size());
  T* dcur = dhead_in;
  for (Index l = L - 1; l >= 0; --l) {
    const Index u = units_[std::size_t(l)];
    nn::relu_backward(dcur, dcur, act_[std::size_t(l)], u * B);
    const T* inl = l == 0 ? x_ : act_[std::size_t(l - 1)];
    T* dnext = l == 0 ? nullptr : dact_[(L - l) % 2];  // the window's own gradient is not needed
    const T* wl = this->params() + offset_[std::size_t(l)];
    T* gl = this->grads() + offset_[std::size_t(l)];
    nn::linear_backward(dnext, gl, gl + u * width(l), dcur, inl, wl, width(l), u, B);
    dcur = dnext;
  }
}

template class MlpModel<float>;
template class MlpModel<double>;

namespace {

template <typename T>
std::unique_ptr<Model<T>> build(Index features, Index steps, const nlohmann::json& hp, nn::Loss loss) {
  nlohmann::json spectral;
  if (hp.value("input", "rows") == "spectral") {
    if (!hp.contains("window"))
      throw ConfigError("train.model.input \"spectral\" needs the windows' feature names, standardization and rate, which train "
                        "takes from the window file (not available to sweep and compare)");
    spectral = {{"bands_hz", hp.contains("bands_hz") ? hp.at("bands_hz") : nlohmann::json(default_spectral_bands_hz())},
                {"window", hp.at("window")}};
  }
  return std::make_unique<MlpModel<T>>(features, steps, hp.at("units").get<std::vector<Index>>(), loss, spectral);
}

std::optional<std::string> check_band_edges(const nlohmann::json& v) {
  bool ok = v.is_array() && v.size() >= 2 && v.size() <= 65;
  for (std::size_t i = 0; ok && i < v.size(); ++i)
    ok = v[i].is_number() && v[i].get<double>() > 0.0 && (i == 0 || v[i].get<double>() > v[i - 1].get<double>());
  if (!ok) return "must be 2 to 65 ascending positive frequencies (Hz)";
  return std::nullopt;
}

}  // namespace

const ModelType& mlp_model_type() {
  static const ModelType type{"mlp",
                              "MLP",
                              {{"units", params::Type::Json, nlohmann::json::array({64, 64}), {}, {}, {},
                                "widths of the hidden ReLU layers", check_positive_int_list},
                               params::Param{"input", params::Type::String, nullptr, {}, {}, {"rows", "spectral"},
                                             "what the layers read: \"rows\" (unset: the window's rows, flattened) or "
                                             "\"spectral\" (each window's cross-spectral features of heave_motion, "
                                             "pitch_sine, roll_sine and speed: docs/spectral.md \"Spectral features\")",
                                             {}, false, {}, true},
                               params::Param{"bands_hz", params::Type::Json, nullptr, {}, {}, {},
                                             "input \"spectral\": the band edges, Hz of encounter frequency (unset: "
                                             "0.07, 0.1, 0.13, 0.16, 0.2, 0.25, 0.3, 0.36, 0.44, 0.55, 0.7)",
                                             check_band_edges, false, {}, true}},
                              {},
                              "MLPModel",
                              build<float>,
                              build<double>};
  return type;
}

}  // namespace wavedir::models
