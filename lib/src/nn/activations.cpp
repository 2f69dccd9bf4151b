#include "wavedir/nn/activations.hpp"

namespace wavedir::nn {

template <typename T>
void relu_forward(T* y, const T* x, Index n) {
  ArrMap<T>(y, n) = ConstArrMap<T>(x, n).max(T(0));
}
template <typename T>
void relu_backward(T* dx, const T* dy, const T* y, Index n) {
  ArrMap<T>(dx, n) = (ConstArrMap<T>(y, n) > T(0)).select(ConstArrMap<T>(dy, n), T(0));
}

// Eigen's tanh and logistic are vectorized (and accurate to a few ulp) for float.
template <typename T>
void tanh_forward(T* y, const T* x, Index n) {
  ArrMap<T>(y, n) = ConstArrMap<T>(x, n).tanh();
}
template <typename T>
void tanh_backward(T* dx, const T* dy, const T* y, Index n) {
  const ConstArrMap<T> Y(y, n);
  ArrMap<T>(dx, n) = ConstArrMap<T>(dy, n) * (T(1) - Y.square());
}

template <typename T>
void sigmoid_forward(T* y, const T* x, Index n) {
  ArrMap<T>(y, n) = ConstArrMap<T>(x, n).logistic();
}
template <typename T>
void sigmoid_backward(T* dx, const T* dy, const T* y, Index n) {
  const ConstArrMap<T> Y(y, n);
  ArrMap<T>(dx, n) = ConstArrMap<T>(dy, n) * Y * (T(1) - Y);
}

#define WAVEDIR_INSTANTIATE(T)                                      \
  template void relu_forward<T>(T*, const T*, Index);               \
  template void relu_backward<T>(T*, const T*, const T*, Index);    \
  template void tanh_forward<T>(T*, const T*, Index);               \
  template void tanh_backward<T>(T*, const T*, const T*, Index);    \
  template void sigmoid_forward<T>(T*, const T*, Index);            \
  template void sigmoid_backward<T>(T*, const T*, const T*, Index);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
