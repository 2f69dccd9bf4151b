#pragma once
// Batch normalization over a sequence's channels, as PyTorch's nn.BatchNorm1d on (B, C, L):
// per channel, the statistics run over all windows AND time steps.
//
// Layout: x [C, N] column-major with N = L*B (a sequence, time steps as column blocks, or any
// [C, B] batch): channel c is row c. Training mode normalizes with the batch's mean and biased
// variance and updates the running statistics as PyTorch does (momentum 0.1, UNBIASED variance
// N/(N-1) * var, num_batches_tracked += 1); eval mode normalizes with the running statistics.
//   y = gamma * (x - mean) / sqrt(var + eps) + beta
#include <cstdint>

#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

inline constexpr double kBatchNormMomentum = 0.1;
inline constexpr double kBatchNormEps = 1e-5;

// The layer's non-trainable state (PyTorch's buffers).
template <typename T>
struct BatchNormState {
  T* running_mean;                    // [C]
  T* running_var;                     // [C] unbiased
  std::int64_t* num_batches_tracked;  // [1]
};

// What the forward keeps for the backward.
template <typename T>
struct BatchNormCache {
  T* xhat;  // [C, N] the normalized input
  T* rstd;  // [C] 1 / sqrt(var + eps) of the statistics used (batch or running)
};

// x [C, N] -> y [C, N] assigned (may alias x); gamma, beta [C].
// training: batch statistics, and `state` updated (with N = 1 the running variance takes the
// biased variance, 0: PyTorch refuses that case). eval: the running statistics, `state` read only.
template <typename T>
void batch_norm_forward(T* y, const T* x, const T* gamma, const T* beta, const BatchNormState<T>& state, Index channels,
                        Index n, bool training, const BatchNormCache<T>& cache, double momentum = kBatchNormMomentum,
                        double eps = kBatchNormEps);

// dy [C, N] -> dx [C, N] ASSIGNED (may alias dy); dgamma, dbeta [C] ACCUMULATE.
// `training` must be the mode of the forward that filled `cache`; work [3*C] scratch.
template <typename T>
void batch_norm_backward(T* dx, T* dgamma, T* dbeta, const T* dy, const T* gamma, Index channels, Index n, bool training,
                         const BatchNormCache<T>& cache, T* work);

}  // namespace wavedir::nn
