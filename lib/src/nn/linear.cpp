#include "wavedir/nn/linear.hpp"

#include "wavedir/nn/gemm.hpp"

namespace wavedir::nn {

template <typename T>
void linear_forward(T* y, const T* x, const T* w, const T* b, Index in, Index out, Index batch) {
  MatMap<T> Y(y, out, batch);
  const ConstMatMap<T> X(x, in, batch);
  const ConstWeightMap<T> W(w, out, in);
  gemm(Y, W, X, false);
  if (b) Y.colwise() += ConstVecMap<T>(b, out);
}

template <typename T>
void linear_backward(T* dx, T* dw, T* db, const T* dy, const T* x, const T* w, Index in, Index out,
                     Index batch) {
  const ConstMatMap<T> dY(dy, out, batch);
  const ConstMatMap<T> X(x, in, batch);
  gemm(WeightMap<T>(dw, out, in), dY, X.transpose(), true);
  if (db) VecMap<T>(db, out).noalias() += dY.rowwise().sum();
  if (dx) gemm(MatMap<T>(dx, in, batch), ConstWeightMap<T>(w, out, in).transpose(), dY, false);
}

#define WAVEDIR_INSTANTIATE(T)                                                                   \
  template void linear_forward<T>(T*, const T*, const T*, const T*, Index, Index, Index);       \
  template void linear_backward<T>(T*, T*, T*, const T*, const T*, const T*, Index, Index, Index);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
