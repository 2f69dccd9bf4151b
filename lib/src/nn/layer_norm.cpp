#include "wavedir/nn/layer_norm.hpp"

#include <cmath>

namespace wavedir::nn {

template <typename T>
void layer_norm_forward(T* y, const T* x, const T* gamma, const T* beta, Index d, Index n, T* xhat, T* rstd, double eps) {
  const ConstVecMap<T> g(gamma, d), b(beta, d);
  for (Index j = 0; j < n; ++j) {
    const auto xc = ConstVecMap<T>(x + j * d, d);
    const T mean = xc.mean();
    VecMap<T> xh(xhat + j * d, d);
    xh = xc.array() - mean;
    const T r = T(1) / std::sqrt(xh.squaredNorm() / T(d) + T(eps));
    rstd[j] = r;
    xh *= r;
    VecMap<T>(y + j * d, d) = xh.cwiseProduct(g) + b;
  }
}

template <typename T>
void layer_norm_backward(T* dx, T* dgamma, T* dbeta, const T* dy, const T* gamma, const T* xhat, const T* rstd, Index d,
                         Index n) {
  const ConstMatMap<T> dY(dy, d, n), Xh(xhat, d, n);
  VecMap<T>(dgamma, d) += dY.cwiseProduct(Xh).rowwise().sum();
  VecMap<T>(dbeta, d) += dY.rowwise().sum();
  const auto g = ConstVecMap<T>(gamma, d).array();
  for (Index j = 0; j < n; ++j) {
    const auto xh = Xh.col(j).array();
    const auto dxh = dY.col(j).array() * g;  // an expression: no temporary
    const T m1 = dxh.mean(), m2 = (dxh * xh).mean();
    // Elementwise after the two means, so dx may alias dy.
    VecMap<T>(dx + j * d, d).array() = rstd[j] * (dxh - m1 - xh * m2);
  }
}

#define WAVEDIR_INSTANTIATE(T)                                                                                      \
  template void layer_norm_forward<T>(T*, const T*, const T*, const T*, Index, Index, T*, T*, double);             \
  template void layer_norm_backward<T>(T*, T*, T*, const T*, const T*, const T*, const T*, Index, Index);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
