#include "wavedir/train/clip.hpp"

#include <cmath>

namespace wavedir::train {

template <typename T>
double clip_grad_norm(T* grads, nn::Index n, double max_norm) {
  double sum = 0.0;
  for (nn::Index i = 0; i < n; ++i) sum += double(grads[i]) * double(grads[i]);
  const double norm = std::sqrt(sum);
  if (max_norm > 0.0) {
    const double coef = max_norm / (norm + 1e-6);
    if (coef < 1.0) nn::ArrMap<T>(grads, n) *= T(coef);
  }
  return norm;
}

template double clip_grad_norm<float>(float*, nn::Index, double);
template double clip_grad_norm<double>(double*, nn::Index, double);

}  // namespace wavedir::train
