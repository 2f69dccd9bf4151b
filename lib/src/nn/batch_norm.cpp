#include "wavedir/nn/batch_norm.hpp"

#include <cmath>

namespace wavedir::nn {

template <typename T>
void batch_norm_forward(T* y, const T* x, const T* gamma, const T* beta, const BatchNormState<T>& state, Index channels,
                        Index n, bool training, const BatchNormCache<T>& cache, double momentum, double eps) {
  const Index C = channels;
  using Arr = Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Map<const Arr> X(x, C, n);
  Eigen::Map<Arr> Xh(cache.xhat, C, n);
  Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> rstd(cache.rstd, C);
  Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> rm(state.running_mean, C), rv(state.running_var, C);
  if (training) {
    const T m = T(momentum);
    // rstd holds the mean [C], then the biased variance, then 1/sqrt(var + eps).
    rstd = X.rowwise().sum() * (T(1) / T(n));
    rm = (T(1) - m) * rm + m * rstd;
    Xh = X.colwise() - rstd;
    rstd = Xh.square().rowwise().sum() * (T(1) / T(n));
    const T unbias = n > 1 ? T(double(n) / double(n - 1)) : T(1);
    rv = (T(1) - m) * rv + (m * unbias) * rstd;
    ++*state.num_batches_tracked;
    rstd = (rstd + T(eps)).rsqrt();
    Xh.colwise() *= rstd;
  } else {
    rstd = (rv + T(eps)).rsqrt();
    Xh = (X.colwise() - rm).colwise() * rstd;
  }
  // y = gamma * xhat + beta, column by column (y may alias x: x is no longer read).
  const ConstArrMap<T> g(gamma, C), b(beta, C);
  Eigen::Map<Arr> Y(y, C, n);
  Y = (Xh.colwise() * g).colwise() + b;
}

template <typename T>
void batch_norm_backward(T* dx, T* dgamma, T* dbeta, const T* dy, const T* gamma, Index channels, Index n, bool training,
                         const BatchNormCache<T>& cache, T* work) {
  const Index C = channels;
  using Arr = Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Map<const Arr> dY(dy, C, n), Xh(cache.xhat, C, n);
  // Per channel: sum of dy, sum of dy * xhat, gamma * rstd (a buffer, so that the broadcasts
  // below replicate a map, not an expression Eigen would evaluate into a heap temporary).
  ArrMap<T> s1(work, C), s2(work + C, C), gr(work + 2 * C, C);
  s1 = dY.rowwise().sum();
  s2 = (dY * Xh).rowwise().sum();
  ArrMap<T>(dbeta, C) += s1;
  ArrMap<T>(dgamma, C) += s2;
  const ConstArrMap<T> g(gamma, C), rstd(cache.rstd, C);
  Eigen::Map<Arr> dX(dx, C, n);
  if (training) {
    // dx = gamma rstd (dy - mean(dy) - xhat mean(dy xhat)); the batch statistics depend on x.
    s1 *= T(1) / T(n);
    s2 *= T(1) / T(n);
    gr = g * rstd;
    dX = ((dY.colwise() - s1) - Xh.colwise() * s2).colwise() * gr;
  } else {
    // The running statistics are constants: dx = gamma rstd dy.
    gr = g * rstd;
    dX = dY.colwise() * gr;
  }
}

#define WAVEDIR_INSTANTIATE(T)                                                                                          \
  template void batch_norm_forward<T>(T*, const T*, const T*, const T*, const BatchNormState<T>&, Index, Index, bool,   \
                                      const BatchNormCache<T>&, double, double);                                        \
  template void batch_norm_backward<T>(T*, T*, T*, const T*, const T*, Index, Index, bool, const BatchNormCache<T>&, T*);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
