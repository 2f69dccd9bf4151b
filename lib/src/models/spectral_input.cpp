#include "wavedir/models/spectral_input.hpp"

#include <algorithm>

#include "wavedir/core/error.hpp"

namespace wavedir::models {

const std::vector<double>& default_spectral_bands_hz() {
  static const std::vector<double> edges = {0.07, 0.1, 0.13, 0.16, 0.2, 0.25, 0.3, 0.36, 0.44, 0.55, 0.7};
  return edges;
}

nlohmann::json spectral_window_description(const std::vector<std::string>& names, const std::vector<double>& mean,
                                           const std::vector<double>& stddev, double rate_hz) {
  return {{"names", names},
          {"mean", mean.empty() ? std::vector<double>(names.size(), 0.0) : mean},
          {"std", stddev.empty() ? std::vector<double>(names.size(), 1.0) : stddev},
          {"rate_hz", rate_hz}};
}

namespace {

constexpr const char* kKey = "train.model.input \"spectral\"";

std::vector<std::string> names_of(const nlohmann::json& window) {
  if (!window.is_object() || !window.contains("names") || !window.at("names").is_array())
    throw ConfigError(std::string(kKey) + ": the model config holds no \"window\" description (train writes it from the window file)");
  return window.at("names").get<std::vector<std::string>>();
}

int column(const std::vector<std::string>& names, const std::string& name, bool required) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return int(it - names.begin());
  if (required)
    throw ConfigError(std::string(kKey) + " reads heave_motion, pitch_sine and roll_sine from the windows: their features " +
                      "(window.features) lack " + name + " (\"body\" and \"paper\" hold all three)");
  return -1;
}

std::vector<double> numbers(const nlohmann::json& window, const char* key, std::size_t size) {
  if (!window.contains(key) || !window.at(key).is_array() || window.at(key).size() != size)
    throw ConfigError(std::string(kKey) + ": the window description's \"" + key + "\" must hold one number per feature");
  return window.at(key).get<std::vector<double>>();
}

double rate_of(const nlohmann::json& window) {
  if (!window.contains("rate_hz") || !window.at("rate_hz").is_number() || !(window.at("rate_hz").get<double>() > 0.0))
    throw ConfigError(std::string(kKey) + ": the window description's rate_hz must be a positive number");
  return window.at("rate_hz").get<double>();
}

}  // namespace

template <typename T>
SpectralInput<T>::SpectralInput(const nlohmann::json& window, std::vector<double> bands_hz, Index features, Index steps)
    : features_in_(features),
      steps_(steps),
      features_(std::move(bands_hz), rate_of(window), int(steps), "train.model.bands_hz", "window.duration_s or window.n") {
  const auto names = names_of(window);
  if (Index(names.size()) != features)
    throw ConfigError(std::string(kKey) + ": the window description names " + std::to_string(names.size()) +
                      " features, the model reads " + std::to_string(features));
  heave_ = column(names, "heave_motion", true);
  pitch_ = column(names, "pitch_sine", true);
  roll_ = column(names, "roll_sine", true);
  speed_ = column(names, "speed", false);
  mean_ = numbers(window, "mean", names.size());
  stddev_ = numbers(window, "std", names.size());
  z_.resize(std::size_t(steps));
  along_.resize(std::size_t(steps));
  across_.resize(std::size_t(steps));
  out_.resize(std::size_t(features_.size()));
}

template <typename T>
void SpectralInput<T>::compute(const T* x, Index batch, T* out) {
  const Index K = size();
  for (Index b = 0; b < batch; ++b) {
    const T* w = x + b * steps_ * features_in_;
    double speed = 0.0;
    for (Index t = 0; t < steps_; ++t) {
      // Vessel mode's channels (docs/spectral.md): heave_motion is positive down, the surface
      // rises to port under a positive roll.
      z_[std::size_t(t)] = -value(w, t, heave_);
      along_[std::size_t(t)] = value(w, t, pitch_);
      across_[std::size_t(t)] = -value(w, t, roll_);
      if (speed_ >= 0) speed += value(w, t, speed_);
    }
    features_.compute(z_.data(), along_.data(), across_.data(), speed / double(steps_), out_.data());
    for (Index k = 0; k < K; ++k) out[b * K + k] = T(out_[std::size_t(k)]);
  }
}

template class SpectralInput<float>;
template class SpectralInput<double>;

}  // namespace wavedir::models
