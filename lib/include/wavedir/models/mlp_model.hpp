#pragma once
// "mlp": the flattened window [steps * features] through hidden Linear + ReLU layers (default
// 2 x 64) and a linear head -> (cos, sin). PyTorch twin: MLPModel in scripts/torch_models.py,
// state_dict keys layers.{i}.weight, layers.{i}.bias, head.weight, head.bias.
// With model.input "spectral" the layers read each window's cross-spectral features instead
// (models/spectral_input.hpp): the same layers and keys on a narrower first layer.
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/models/model.hpp"
#include "wavedir/models/spectral_input.hpp"
#include "wavedir/nn/arena.hpp"

namespace wavedir::models {

template <typename T>
class MlpModel final : public Model<T> {
 public:
  MlpModel(Index features, Index steps, std::vector<Index> units, nn::Loss loss = nn::Loss::Mse);
  // `spectral`: {"bands_hz": [...], "window": {...}} for the spectral input (null: the rows).
  MlpModel(Index features, Index steps, std::vector<Index> units, nn::Loss loss, const nlohmann::json& spectral);

  void reset_parameters(Rng& rng) override;
  double macs_per_window() const override;

  const std::vector<Index>& units() const { return units_; }

 private:
  void plan_workspaces(Index batch) override;
  const T* body_forward(const T* x, Index batch) override;
  void body_backward(T* dhead_in, Index batch) override;

  Index width(Index layer) const {
    if (layer > 0) return units_[std::size_t(layer - 1)];
    return spectral_ ? spectral_->size() : this->features_ * this->steps_;
  }

  std::vector<Index> units_;
  std::unique_ptr<SpectralInput<T>> spectral_;  // null: the window's rows are the input
  T* spectral_features_ = nullptr;              // [K, B] the spectral input's output
  std::vector<Index> offset_;  // of each hidden layer's weight
  const T* x_ = nullptr;  // the caller's input of the last forward ([B, T*F] row-major = [T*F, B])

  nn::AlignedVector<T> arena_;  // aligned: the kernels' results must not depend on where the heap puts it
  std::vector<T*> act_;       // [units_i, B] post-ReLU activations; out_ [2, B] follows
  T* dact_[2] = {nullptr, nullptr};  // ping-pong input gradients [max units, B]; dact_[0] is dhead_in_
};

}  // namespace wavedir::models
