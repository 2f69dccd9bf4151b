#pragma once
// Gradient-norm clipping as torch.nn.utils.clip_grad_norm_ (L2 norm over all parameters):
// when the norm exceeds max_norm the gradients are scaled by max_norm / (norm + 1e-6).
#include "wavedir/nn/tensor.hpp"

namespace wavedir::train {

// Returns the norm before clipping (accumulated in double). max_norm <= 0: measure only.
template <typename T>
double clip_grad_norm(T* grads, nn::Index n, double max_norm);

}  // namespace wavedir::train
