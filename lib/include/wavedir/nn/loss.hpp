#pragma once
// Mean squared error over n values, as PyTorch's nn.MSELoss(reduction="mean").
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

// L = sum (pred - target)^2 / n, accumulated in double.
template <typename T>
double mse_forward(const T* pred, const T* target, Index n);

// dpred = 2 (pred - target) / n, ASSIGNED.
template <typename T>
void mse_backward(T* dpred, const T* pred, const T* target, Index n);

}  // namespace wavedir::nn
