#include "wavedir/train/adam.hpp"

#include <algorithm>
#include <cmath>

#include "wavedir/core/error.hpp"

namespace wavedir::train {

template <typename T>
Adam<T>::Adam(Index num_params, const AdamConfig& config)
    : config_(config), m_(std::size_t(num_params), T(0)), v_(std::size_t(num_params), T(0)) {}

template <typename T>
void Adam<T>::step(T* params, const T* grads) {
  ++t_;
  // The scalar factors in double, as PyTorch computes them in Python floats.
  const double bc1 = 1.0 - std::pow(config_.beta1, double(t_));
  const double bc2 = 1.0 - std::pow(config_.beta2, double(t_));
  const T step_size = T(config_.lr / bc1);
  const T inv_bc2_sqrt = T(1.0 / std::sqrt(bc2));
  const T b1 = T(config_.beta1), b2 = T(config_.beta2), eps = T(config_.eps), wd = T(config_.weight_decay);
  const T one_b1 = T(1) - b1, one_b2 = T(1) - b2;
  const std::size_t n = m_.size();
  T* m = m_.data();
  T* v = v_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const T g = wd != T(0) ? grads[i] + wd * params[i] : grads[i];
    m[i] = b1 * m[i] + one_b1 * g;
    v[i] = b2 * v[i] + one_b2 * g * g;
    params[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_bc2_sqrt + eps);
  }
}

template <typename T>
void Adam<T>::restore(long long steps, const std::vector<T>& m, const std::vector<T>& v) {
  if (m.size() != m_.size() || v.size() != v_.size() || steps < 0)
    throw DataError("Adam state of " + std::to_string(m.size()) + " values for " + std::to_string(m_.size()) + " parameters");
  t_ = steps;
  std::copy(m.begin(), m.end(), m_.begin());
  std::copy(v.begin(), v.end(), v_.begin());
}

template class Adam<float>;
template class Adam<double>;

}  // namespace wavedir::train
