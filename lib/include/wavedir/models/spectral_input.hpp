#pragma once
// The MLP's "spectral" input (train.model.input, docs/design.md §7): each window's
// cross-spectral features (spectral/window_features.hpp) computed from the window's own
// heave_motion, pitch_sine, roll_sine and (when present) speed, as the first, fixed stage of
// the model. It has no parameters and no gradient: the layers above it learn from its output.
//
// It reads the window's values in physical units, so the model carries the windows' feature
// names, standardization and rate (the model config's "window", which `train` takes from the
// window file and a checkpoint keeps): eval and predict then feed it windows exactly as they
// feed any model.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/nn/tensor.hpp"
#include "wavedir/spectral/window_features.hpp"

namespace wavedir::models {

using nn::Index;

// The default band edges (Hz, encounter frequency): 0.07 to 0.7 Hz in 10 bands, narrow where
// wind seas and swell peak.
const std::vector<double>& default_spectral_bands_hz();

// The model config's "window" for windows of these features ([F] names, means and standard
// deviations of the standardization; empty statistics: none) at `rate_hz`.
nlohmann::json spectral_window_description(const std::vector<std::string>& names, const std::vector<double>& mean,
                                           const std::vector<double>& stddev, double rate_hz);

template <typename T>
class SpectralInput {
 public:
  // `window` as spectral_window_description writes it; `features` x `steps` the model's input.
  // ConfigError naming the key: a window without heave_motion, pitch_sine or roll_sine (named,
  // with window.features), a description that does not match the input shape, bands the window
  // cannot resolve (spectral::WindowFeatures).
  SpectralInput(const nlohmann::json& window, std::vector<double> bands_hz, Index features, Index steps);

  Index size() const { return Index(features_.size()); }
  // x [B, steps, F] row-major, standardized as the description says -> out [size(), B]
  // column-major (window b's features contiguous at out + b * size()). No allocation.
  void compute(const T* x, Index batch, T* out);

 private:
  double value(const T* window, Index t, int column) const {
    return double(window[t * features_in_ + column]) * stddev_[std::size_t(column)] + mean_[std::size_t(column)];
  }

  Index features_in_, steps_;
  int heave_ = -1, pitch_ = -1, roll_ = -1, speed_ = -1;  // columns of the window
  std::vector<double> mean_, stddev_;
  spectral::WindowFeatures features_;
  std::vector<double> z_, along_, across_, out_;
};

}  // namespace wavedir::models
