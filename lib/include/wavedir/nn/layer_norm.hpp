#pragma once
// Layer normalization over the features of each column (PyTorch nn.LayerNorm(d), eps 1e-5,
// biased variance): y = (x - mean) / sqrt(var + eps) * gamma + beta.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

// x [d, N] -> y [d, N] assigned (may alias x); xhat [d, N] and rstd [N] are kept for the backward.
template <typename T>
void layer_norm_forward(T* y, const T* x, const T* gamma, const T* beta, Index d, Index n, T* xhat, T* rstd,
                        double eps = 1e-5);
// dy [d, N] -> dx [d, N] ASSIGNED (may alias dy); dgamma, dbeta [d] ACCUMULATE.
template <typename T>
void layer_norm_backward(T* dx, T* dgamma, T* dbeta, const T* dy, const T* gamma, const T* xhat, const T* rstd, Index d,
                         Index n);

}  // namespace wavedir::nn
