#include "wavedir/nn/attention.hpp"

#include <cmath>

#include "wavedir/nn/gemm.hpp"

namespace wavedir::nn {

namespace {
template <typename T>
using StridedMat = Eigen::Map<Matrix<T>, 0, Eigen::OuterStride<>>;
template <typename T>
using ConstStridedMat = Eigen::Map<const Matrix<T>, 0, Eigen::OuterStride<>>;
}  // namespace

AttentionSizes attention_sizes(const AttentionShape& s) {
  const Index TB = s.steps * s.batch, d = s.dim;
  return {3 * d * TB, s.batch * s.heads * s.steps * s.steps, d * TB, 3 * d * TB, d * TB, s.steps * s.steps};
}

template <typename T>
void attention_forward(const AttentionShape& s, T* y, const T* z, const AttentionParams<T>& p, const AttentionCache<T>& c) {
  const Index d = s.dim, T_ = s.steps, B = s.batch, TB = T_ * B, dh = d / s.heads;
  MatMap<T> QKV(c.qkv, 3 * d, TB);
  gemm(QKV, ConstWeightMap<T>(p.w_in, 3 * d, d), ConstMatMap<T>(z, d, TB), false);
  QKV.colwise() += ConstVecMap<T>(p.b_in, 3 * d);
  const T scale = T(1) / std::sqrt(T(dh));
  const Eigen::OuterStride<> sq(3 * d * B), so(d * B);
  for (Index b = 0; b < B; ++b)
    for (Index h = 0; h < s.heads; ++h) {
      const T* base = c.qkv + b * 3 * d + h * dh;  // column t*B + b of Q rows h*dh..
      const ConstStridedMat<T> Q(base, dh, T_, sq), K(base + d, dh, T_, sq), V(base + 2 * d, dh, T_, sq);
      MatMap<T> A(c.attn + (b * s.heads + h) * T_ * T_, T_, T_);
      A.noalias() = scale * (Q.transpose() * K);  // row i: query i against every key
      for (Index i = 0; i < T_; ++i) {  // softmax over each row
        const T mx = A.row(i).maxCoeff();
        A.row(i) = (A.row(i).array() - mx).exp();
        A.row(i) /= A.row(i).sum();
      }
      StridedMat<T>(c.o + b * d + h * dh, dh, T_, so).noalias() = V * A.transpose();
    }
  MatMap<T> Y(y, d, TB);
  gemm(Y, ConstWeightMap<T>(p.w_out, d, d), ConstMatMap<T>(c.o, d, TB), false);
  Y.colwise() += ConstVecMap<T>(p.b_out, d);
}

template <typename T>
void attention_backward(const AttentionShape& s, T* dz, const T* dy, const T* z, const AttentionParams<T>& p,
                        const AttentionCache<T>& c, const AttentionGrads<T>& g, const AttentionBackwardWork<T>& w) {
  const Index d = s.dim, T_ = s.steps, B = s.batch, TB = T_ * B, dh = d / s.heads;
  const ConstMatMap<T> dY(dy, d, TB);
  gemm(WeightMap<T>(g.w_out, d, d), dY, ConstMatMap<T>(c.o, d, TB).transpose(), true);
  VecMap<T>(g.b_out, d).noalias() += dY.rowwise().sum();
  gemm(MatMap<T>(w.do_, d, TB), ConstWeightMap<T>(p.w_out, d, d).transpose(), dY, false);
  const T scale = T(1) / std::sqrt(T(dh));
  const Eigen::OuterStride<> sq(3 * d * B), so(d * B);
  MatMap<T> dS(w.ds, T_, T_);
  for (Index b = 0; b < B; ++b)
    for (Index h = 0; h < s.heads; ++h) {
      const T* base = c.qkv + b * 3 * d + h * dh;
      T* dbase = w.dqkv + b * 3 * d + h * dh;
      const ConstStridedMat<T> Q(base, dh, T_, sq), K(base + d, dh, T_, sq), V(base + 2 * d, dh, T_, sq);
      StridedMat<T> dQ(dbase, dh, T_, sq), dK(dbase + d, dh, T_, sq), dV(dbase + 2 * d, dh, T_, sq);
      const ConstMatMap<T> A(c.attn + (b * s.heads + h) * T_ * T_, T_, T_);
      const ConstStridedMat<T> dO(w.do_ + b * d + h * dh, dh, T_, so);
      dV.noalias() = dO * A;                 // O = V A^T
      dS.noalias() = dO.transpose() * V;     // dA
      // Softmax backward per row: dS = A .* (dA - rowsum(dA .* A)), then the scale.
      for (Index i = 0; i < T_; ++i) {
        const T dot = dS.row(i).dot(A.row(i));
        dS.row(i) = (A.row(i).array() * (dS.row(i).array() - dot) * scale).matrix();
      }
      dQ.noalias() = K * dS.transpose();     // S = Q^T K
      dK.noalias() = Q * dS;
    }
  const ConstMatMap<T> dQKV(w.dqkv, 3 * d, TB);
  gemm(WeightMap<T>(g.w_in, 3 * d, d), dQKV, ConstMatMap<T>(z, d, TB).transpose(), true);
  VecMap<T>(g.b_in, 3 * d).noalias() += dQKV.rowwise().sum();
  if (dz) gemm(MatMap<T>(dz, d, TB), ConstWeightMap<T>(p.w_in, 3 * d, d).transpose(), dQKV, false);
}

double positional_encoding(Index t, Index i, Index dim) {
  const double freq = std::pow(10000.0, -double(2 * (i / 2)) / double(dim));
  return i % 2 == 0 ? std::sin(double(t) * freq) : std::cos(double(t) * freq);
}

template <typename T>
void add_positional_encoding(T* x, Index dim, Index steps, Index batch) {
  for (Index t = 0; t < steps; ++t)
    for (Index i = 0; i < dim; ++i) {
      const T pe = T(positional_encoding(t, i, dim));
      for (Index b = 0; b < batch; ++b) x[(t * batch + b) * dim + i] += pe;
    }
}

#define WAVEDIR_INSTANTIATE(T)                                                                                      \
  template void attention_forward<T>(const AttentionShape&, T*, const T*, const AttentionParams<T>&,                \
                                     const AttentionCache<T>&);                                                      \
  template void attention_backward<T>(const AttentionShape&, T*, const T*, const T*, const AttentionParams<T>&,     \
                                      const AttentionCache<T>&, const AttentionGrads<T>&,                            \
                                      const AttentionBackwardWork<T>&);                                              \
  template void add_positional_encoding<T>(T*, Index, Index, Index);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
