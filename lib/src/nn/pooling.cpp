#include "wavedir/nn/pooling.hpp"

namespace wavedir::nn {

template <typename T>
void mean_pool_forward(T* y, const T* x, Index channels, Index length, Index batch) {
  const Index n = channels * batch;
  ArrMap<T> Y(y, n);
  Y = ConstArrMap<T>(x, n);
  for (Index t = 1; t < length; ++t) Y += ConstArrMap<T>(x + t * n, n);
  Y *= T(1) / T(length);
}

template <typename T>
void mean_pool_backward(T* dx, const T* dy, Index channels, Index length, Index batch) {
  const Index n = channels * batch;
  const T inv = T(1) / T(length);
  for (Index t = 0; t < length; ++t) ArrMap<T>(dx + t * n, n) = ConstArrMap<T>(dy, n) * inv;
}

#define WAVEDIR_INSTANTIATE(T)                                              \
  template void mean_pool_forward<T>(T*, const T*, Index, Index, Index); \
  template void mean_pool_backward<T>(T*, const T*, Index, Index, Index);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
