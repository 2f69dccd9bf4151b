#pragma once
// Fully connected layer y = W x + b (PyTorch nn.Linear).
//
// Gradient semantics shared by every backward kernel in wavedir::nn:
//   * parameter gradients (dw, db) ACCUMULATE (+=), so one zero_grad per step serves a whole
//     model and repeated backward calls add up as in PyTorch;
//   * input gradients (dx) are ASSIGNED (=); a null dx skips their computation.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

// x  [in, B]  column-major
// w  [out, in] row-major (PyTorch layout), b [out] (may be null: no bias)
// y  [out, B]  column-major, assigned; must not alias x
template <typename T>
void linear_forward(T* y, const T* x, const T* w, const T* b, Index in, Index out, Index batch);

// dy [out, B]; x and w as in the forward
// dw [out, in] += dy x^T       db [out] += sum over B of dy   (db may be null)
// dx [in, B]    = w^T dy       (may be null)
template <typename T>
void linear_backward(T* dx, T* dw, T* db, const T* dy, const T* x, const T* w, Index in, Index out,
                     Index batch);

}  // namespace wavedir::nn
