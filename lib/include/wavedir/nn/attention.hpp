#pragma once
// Multi-head self-attention as PyTorch's nn.MultiheadAttention (batch_first inside
// nn.TransformerEncoderLayer, no mask, dropout 0):
//   [Q; K; V] = W_in z + b_in          W_in [3d, d] (in_proj_weight), b_in [3d]
//   per window and head h (head width dh = d / heads):
//     A = softmax_rows(Q_h^T K_h / sqrt(dh))  [T, T],  O_h = V_h A^T  [dh, T]
//   y = W_out O + b_out                W_out [d, d] (out_proj.weight), b_out [d]
// Layout: z, y [d, T*B] with time steps as column blocks; one window's steps are columns
// b, B + b, ... so its Q_h, K_h, V_h are strided maps, no copies.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

struct AttentionShape {
  Index dim = 0;    // d
  Index heads = 1;  // d % heads == 0
  Index steps = 0;  // T
  Index batch = 0;  // B
};

template <typename T>
struct AttentionParams {
  const T *w_in, *b_in, *w_out, *b_out;
};
template <typename T>
struct AttentionGrads {
  T *w_in, *b_in, *w_out, *b_out;
};
template <typename T>
struct AttentionCache {
  T* qkv;   // [3d, T*B]
  T* attn;  // [T, T] per (window, head): B*heads blocks of T*T, block (b*heads + h), column-major
  T* o;     // [d, T*B] the heads' outputs, concatenated
};
template <typename T>
struct AttentionBackwardWork {
  T* dqkv;  // [3d, T*B]
  T* do_;   // [d, T*B]
  T* ds;    // [T, T]
};
struct AttentionSizes {
  Index qkv, attn, o, dqkv, do_, ds;
};
AttentionSizes attention_sizes(const AttentionShape& s);

// z [d, T*B] -> y [d, T*B] assigned (must not alias z).
template <typename T>
void attention_forward(const AttentionShape& s, T* y, const T* z, const AttentionParams<T>& p, const AttentionCache<T>& c);
// dy [d, T*B] -> dz [d, T*B] ASSIGNED (null: skipped); g ACCUMULATES.
template <typename T>
void attention_backward(const AttentionShape& s, T* dz, const T* dy, const T* z, const AttentionParams<T>& p,
                        const AttentionCache<T>& c, const AttentionGrads<T>& g, const AttentionBackwardWork<T>& w);

// Sinusoidal positions (Vaswani et al.; no parameters): x[:, block t] += pe(t),
// pe(t)[2i] = sin(t / 10000^(2i/d)), pe(t)[2i+1] = cos(t / 10000^(2i/d)). The backward is the identity.
template <typename T>
void add_positional_encoding(T* x, Index dim, Index steps, Index batch);
// The value pe(t)[i], shared with the PyTorch twin's definition.
double positional_encoding(Index t, Index i, Index dim);

}  // namespace wavedir::nn
