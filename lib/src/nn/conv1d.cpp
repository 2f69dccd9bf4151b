#include "wavedir/nn/conv1d.hpp"

#include <cstring>

#include "wavedir/nn/gemm.hpp"

namespace wavedir::nn {

Conv1dSizes conv1d_sizes(const Conv1dShape& s) {
  const Index rows = s.kernel * s.in_channels, cols = s.out_length() * s.batch;
  return {rows * cols, s.out_channels * rows, rows * cols, s.out_channels * rows};
}

template <typename T>
void conv1d_forward(const Conv1dShape& s, T* y, const T* x, const T* w, const T* b, const Conv1dCache<T>& cache) {
  const Index Cin = s.in_channels, Cout = s.out_channels, k = s.kernel, B = s.batch, Lo = s.out_length();
  const Index rows = k * Cin;
  // wpack[co, j*Cin + ci] = w[co, ci, j]
  for (Index co = 0; co < Cout; ++co)
    for (Index ci = 0; ci < Cin; ++ci)
      for (Index j = 0; j < k; ++j) cache.wpack[co * rows + j * Cin + ci] = w[(co * Cin + ci) * k + j];
  // cols block (to, j) = x block ti = to*stride - padding + j, or zeros outside [0, L).
  for (Index to = 0; to < Lo; ++to)
    for (Index j = 0; j < k; ++j) {
      const Index ti = to * s.stride - s.padding + j;
      T* dst = cache.cols + to * B * rows + j * Cin;  // column to*B + b, rows [j*Cin, (j+1)*Cin)
      if (ti < 0 || ti >= s.length) {
        for (Index bb = 0; bb < B; ++bb) std::memset(dst + bb * rows, 0, sizeof(T) * std::size_t(Cin));
      } else {
        const T* src = x + ti * B * Cin;
        for (Index bb = 0; bb < B; ++bb) std::memcpy(dst + bb * rows, src + bb * Cin, sizeof(T) * std::size_t(Cin));
      }
    }
  MatMap<T> Y(y, Cout, Lo * B);
  gemm(Y, ConstWeightMap<T>(cache.wpack, Cout, rows), ConstMatMap<T>(cache.cols, rows, Lo * B), false);
  if (b) Y.colwise() += ConstVecMap<T>(b, Cout);
}

template <typename T>
void conv1d_backward(const Conv1dShape& s, T* dx, T* dw, T* db, const T* dy, const Conv1dCache<T>& cache,
                     const Conv1dBackwardWork<T>& work) {
  const Index Cin = s.in_channels, Cout = s.out_channels, k = s.kernel, B = s.batch, Lo = s.out_length();
  const Index rows = k * Cin;
  const ConstMatMap<T> dY(dy, Cout, Lo * B);
  gemm(WeightMap<T>(work.dwpack, Cout, rows), dY, ConstMatMap<T>(cache.cols, rows, Lo * B).transpose(), false);
  for (Index co = 0; co < Cout; ++co)
    for (Index ci = 0; ci < Cin; ++ci)
      for (Index j = 0; j < k; ++j) dw[(co * Cin + ci) * k + j] += work.dwpack[co * rows + j * Cin + ci];
  if (db) VecMap<T>(db, Cout).noalias() += dY.rowwise().sum();
  if (!dx) return;
  gemm(MatMap<T>(work.dcols, rows, Lo * B), ConstWeightMap<T>(cache.wpack, Cout, rows).transpose(), dY, false);
  // col2im: the transpose of the forward's copies.
  std::memset(dx, 0, sizeof(T) * std::size_t(Cin * s.length * B));
  for (Index to = 0; to < Lo; ++to)
    for (Index j = 0; j < k; ++j) {
      const Index ti = to * s.stride - s.padding + j;
      if (ti < 0 || ti >= s.length) continue;
      const T* src = work.dcols + to * B * rows + j * Cin;
      T* dst = dx + ti * B * Cin;
      for (Index bb = 0; bb < B; ++bb) ArrMap<T>(dst + bb * Cin, Cin) += ConstArrMap<T>(src + bb * rows, Cin);
    }
}

#define WAVEDIR_INSTANTIATE(T)                                                                              \
  template void conv1d_forward<T>(const Conv1dShape&, T*, const T*, const T*, const T*, const Conv1dCache<T>&); \
  template void conv1d_backward<T>(const Conv1dShape&, T*, T*, T*, const T*, const Conv1dCache<T>&,            \
                                   const Conv1dBackwardWork<T>&);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
