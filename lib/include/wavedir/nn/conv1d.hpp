#pragma once
// 1-D convolution over time, as PyTorch's nn.Conv1d (features as channels, time as length,
// zero padding, no dilation, no groups).
//
// Layout: a sequence is [C, L*B] with time steps as column blocks (tensor.hpp), so one time
// step of all windows is a contiguous [C, B] block. The kernel is im2col + ONE GEMM: the
// unfolded input has rows ci*k + j (channel ci, tap j), the order of PyTorch's [Cout, Cin, k]
// weight, so the weight enters the GEMM as it is stored, [Cout, Cin*k] row-major, and its
// gradient accumulates straight into the gradient buffer (no repacking of the weights, which
// outweigh the unfolded input in wide layers such as ResNet-18's). The backward is two GEMMs and
// a col2im scatter.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

struct Conv1dShape {
  Index in_channels = 0;   // Cin
  Index out_channels = 0;  // Cout
  Index kernel = 1;        // k
  Index stride = 1;
  Index padding = 0;
  Index length = 0;        // L (input steps)
  Index batch = 0;         // B
  Index out_length() const { return (length + 2 * padding - kernel) / stride + 1; }
};

// What the forward keeps for the backward (sizes in values from conv1d_sizes()).
template <typename T>
struct Conv1dCache {
  T* cols;  // [Cin*k, Lout*B] the unfolded input, row ci*k + j
};
template <typename T>
struct Conv1dBackwardWork {
  T* dcols;  // [Cin*k, Lout*B]
};
struct Conv1dSizes {
  Index cols, dcols;
};
Conv1dSizes conv1d_sizes(const Conv1dShape& s);

// x [Cin, L*B]; w [Cout, Cin, k] row-major (PyTorch), b [Cout] (null: no bias)
// y [Cout, Lout*B] assigned; must not alias x
template <typename T>
void conv1d_forward(const Conv1dShape& s, T* y, const T* x, const T* w, const T* b, const Conv1dCache<T>& cache);

// dy [Cout, Lout*B]; w the forward's weight; cache from the forward
// dw [Cout, Cin, k] +=, db [Cout] += (null: skipped), dx [Cin, L*B] = (null: skipped)
template <typename T>
void conv1d_backward(const Conv1dShape& s, T* dx, T* dw, T* db, const T* dy, const T* w, const Conv1dCache<T>& cache,
                     const Conv1dBackwardWork<T>& work);

// Forward multiply-adds per window.
inline double conv1d_macs_per_window(const Conv1dShape& s) {
  return double(s.out_channels) * double(s.in_channels * s.kernel) * double(s.out_length());
}

}  // namespace wavedir::nn
