#pragma once
// Global average pooling over time (nn.AdaptiveAvgPool1d(1) of a CNN, the mean over tokens of
// a Transformer): a sequence [C, L*B] (time steps as column blocks) -> [C, B].
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

// x [C, L*B] -> y [C, B] = (1/L) sum over t of block t; assigned.
template <typename T>
void mean_pool_forward(T* y, const T* x, Index channels, Index length, Index batch);
// dy [C, B] -> dx [C, L*B] = dy / L in every block; ASSIGNED.
template <typename T>
void mean_pool_backward(T* dx, const T* dy, Index channels, Index length, Index batch);

}  // namespace wavedir::nn
