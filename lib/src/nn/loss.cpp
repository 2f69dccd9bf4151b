#include "wavedir/nn/loss.hpp"

namespace wavedir::nn {

template <typename T>
double mse_forward(const T* pred, const T* target, Index n) {
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) {
    const double d = double(pred[i]) - double(target[i]);
    sum += d * d;
  }
  return sum / double(n);
}

template <typename T>
void mse_backward(T* dpred, const T* pred, const T* target, Index n) {
  const T scale = T(2) / T(n);
  ArrMap<T>(dpred, n) = scale * (ConstArrMap<T>(pred, n) - ConstArrMap<T>(target, n));
}

template double mse_forward<float>(const float*, const float*, Index);
template double mse_forward<double>(const double*, const double*, Index);
template void mse_backward<float>(float*, const float*, const float*, Index);
template void mse_backward<double>(double*, const double*, const double*, Index);

}  // namespace wavedir::nn
