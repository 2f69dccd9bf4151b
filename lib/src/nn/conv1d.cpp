#include "wavedir/nn/conv1d.hpp"

#include <cstring>

#include "wavedir/nn/gemm.hpp"

namespace wavedir::nn {

Conv1dSizes conv1d_sizes(const Conv1dShape& s) {
  const Index rows = s.kernel * s.in_channels, cols = s.out_length() * s.batch;
  return {rows * cols, rows * cols};
}

template <typename T>
void conv1d_forward(const Conv1dShape& s, T* y, const T* x, const T* w, const T* b, const Conv1dCache<T>& cache) {
  const Index Cin = s.in_channels, Cout = s.out_channels, k = s.kernel, B = s.batch, Lo = s.out_length();
  const Index rows = k * Cin;
  // cols[ci*k + j, to*B + bb] = x[ci, ti*B + bb] with ti = to*stride - padding + j, or 0 outside [0, L).
  for (Index to = 0; to < Lo; ++to)
    for (Index bb = 0; bb < B; ++bb) {
      T* dst = cache.cols + (to * B + bb) * rows;
      for (Index j = 0; j < k; ++j) {
        const Index ti = to * s.stride - s.padding + j;
        if (ti < 0 || ti >= s.length) {
          for (Index ci = 0; ci < Cin; ++ci) dst[ci * k + j] = T(0);
        } else {
          const T* src = x + (ti * B + bb) * Cin;
          for (Index ci = 0; ci < Cin; ++ci) dst[ci * k + j] = src[ci];
        }
      }
    }
  MatMap<T> Y(y, Cout, Lo * B);
  gemm(Y, ConstWeightMap<T>(w, Cout, rows), ConstMatMap<T>(cache.cols, rows, Lo * B), false);
  if (b) Y.colwise() += ConstVecMap<T>(b, Cout);
}

template <typename T>
void conv1d_backward(const Conv1dShape& s, T* dx, T* dw, T* db, const T* dy, const T* w, const Conv1dCache<T>& cache,
                     const Conv1dBackwardWork<T>& work) {
  const Index Cin = s.in_channels, Cout = s.out_channels, k = s.kernel, B = s.batch, Lo = s.out_length();
  const Index rows = k * Cin;
  const ConstMatMap<T> dY(dy, Cout, Lo * B);
  // dw [Cout, Cin*k] += dY cols^T, in PyTorch's layout as it is.
  gemm(WeightMap<T>(dw, Cout, rows), dY, ConstMatMap<T>(cache.cols, rows, Lo * B).transpose(), true);
  if (db) VecMap<T>(db, Cout).noalias() += dY.rowwise().sum();
  if (!dx) return;
  gemm(MatMap<T>(work.dcols, rows, Lo * B), ConstWeightMap<T>(w, Cout, rows).transpose(), dY, false);
  // col2im: the transpose of the forward's copies.
  std::memset(dx, 0, sizeof(T) * std::size_t(Cin * s.length * B));
  for (Index to = 0; to < Lo; ++to)
    for (Index bb = 0; bb < B; ++bb) {
      const T* src = work.dcols + (to * B + bb) * rows;
      for (Index j = 0; j < k; ++j) {
        const Index ti = to * s.stride - s.padding + j;
        if (ti < 0 || ti >= s.length) continue;
        T* dst = dx + (ti * B + bb) * Cin;
        for (Index ci = 0; ci < Cin; ++ci) dst[ci] += src[ci * k + j];
      }
    }
}

#define WAVEDIR_INSTANTIATE(T)                                                                              \
  template void conv1d_forward<T>(const Conv1dShape&, T*, const T*, const T*, const T*, const Conv1dCache<T>&); \
  template void conv1d_backward<T>(const Conv1dShape&, T*, T*, T*, const T*, const T*, const Conv1dCache<T>&,  \
                                   const Conv1dBackwardWork<T>&);
WAVEDIR_INSTANTIATE(float)
WAVEDIR_INSTANTIATE(double)
#undef WAVEDIR_INSTANTIATE

}  // namespace wavedir::nn
