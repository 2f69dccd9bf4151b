#pragma once
// Elementwise activations over flat buffers of n values (any [rows, cols] block works).
// Forward: y = f(x), assigned; y may alias x (in place).
// Backward: dx = dy * f'(x), ASSIGNED, computed from the forward OUTPUT y (what the caches
// keep); dx may alias dy. See linear.hpp for the accumulate-versus-assign rule.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

template <typename T> void relu_forward(T* y, const T* x, Index n);
template <typename T> void relu_backward(T* dx, const T* dy, const T* y, Index n);      // dy * (y > 0)

template <typename T> void tanh_forward(T* y, const T* x, Index n);
template <typename T> void tanh_backward(T* dx, const T* dy, const T* y, Index n);      // dy * (1 - y^2)

template <typename T> void sigmoid_forward(T* y, const T* x, Index n);
template <typename T> void sigmoid_backward(T* dx, const T* dy, const T* y, Index n);   // dy * y (1 - y)

}  // namespace wavedir::nn
