#pragma once
// Adam with PyTorch's semantics (torch.optim.Adam, amsgrad off, the single-tensor path):
//   g = grad (+ weight_decay * p when weight decay is on: L2, not AdamW)
//   m = b1 m + (1 - b1) g;  v = b2 v + (1 - b2) g^2
//   p -= (lr / (1 - b1^t)) * m / (sqrt(v) / sqrt(1 - b2^t) + eps)   (eps outside the sqrt)
// It walks the model's flat parameter buffer once per step.
#include <vector>

#include "wavedir/nn/tensor.hpp"

namespace wavedir::train {

using nn::Index;

struct AdamConfig {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 0.0;
};

template <typename T>
class Adam {
 public:
  Adam(Index num_params, const AdamConfig& config);
  // One update of params[0, n) from grads[0, n); grads are read, not modified.
  void step(T* params, const T* grads);
  long long steps() const { return t_; }
  const AdamConfig& config() const { return config_; }
  void set_lr(double lr) { config_.lr = lr; }
  // Moment buffers, for tests and for saving optimizer state.
  const nn::AlignedVector<T>& first_moment() const { return m_; }
  const nn::AlignedVector<T>& second_moment() const { return v_; }
  // Continues a stopped training: step count and both moments as saved (num_params values
  // each; Error otherwise).
  void restore(long long steps, const std::vector<T>& m, const std::vector<T>& v);

 private:
  AdamConfig config_;
  long long t_ = 0;
  nn::AlignedVector<T> m_, v_;
};

}  // namespace wavedir::train
