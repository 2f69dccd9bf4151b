#pragma once
// One multiplicative LSTM layer (Krause et al. 2016) over a whole sequence, zero initial state:
//   m_t = (W_mx x_t) * (W_mh h_{t-1})
//   [i f g o] = W_x x_t + b_x + W_m m_t                      (gate order i, f, g, o as nn.LSTM)
//   i, f, o = sigmoid, g = tanh;  c_t = f c_{t-1} + i g;  h_t = o tanh(c_t)
// PyTorch twin: MLSTMCell in scripts/torch_models.py (wmx, wmh, wm: Linear without bias; wx:
// Linear with bias). Speed as the LSTM: W_mx x and W_x x for all steps are one GEMM each, each
// step adds two recurrent GEMMs, the weight gradients are GEMMs after the time loop.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

struct MlstmShape {
  Index input = 0;   // In
  Index hidden = 0;  // H
  Index steps = 0;   // T
  Index batch = 0;   // B
};

// Row-major PyTorch layouts: w_mx [H, In], w_mh [H, H], w_x [4H, In], b_x [4H], w_m [4H, H].
template <typename T>
struct MlstmParams {
  const T *w_mx, *w_mh, *w_x, *b_x, *w_m;
};
template <typename T>
struct MlstmGrads {
  T *w_mx, *w_mh, *w_x, *b_x, *w_m;
};

template <typename T>
struct MlstmCache {
  T* mx;      // [H, T*B] W_mx x_t
  T* mh;      // [H, T*B] W_mh h_{t-1} (block 0 zero)
  T* m;       // [H, T*B] m_t
  T* gates;   // [4H, T*B] activated gates
  T* h;       // [H, (T+1)*B] block 0 = h0 = 0; the output sequence is h + H*B
  T* c;       // [H, (T+1)*B]
  T* tanh_c;  // [H, T*B]
};
template <typename T>
struct MlstmBackwardWork {
  T* dgates;  // [4H, T*B]
  T* dmx;     // [H, T*B]
  T* dmh;     // [H, T*B]
  T* dm;      // [H, B]
  T* dh;      // [H, B]
  T* dc;      // [H, B]
};

struct MlstmSizes {
  Index mx, mh, m, gates, h, c, tanh_c;  // cache
  Index dgates, dmx, dmh, dm, dh, dc;    // backward work
};
MlstmSizes mlstm_sizes(const MlstmShape& s);

// x [In, T*B] (time steps as column blocks) -> cache.
template <typename T>
void mlstm_forward(const MlstmShape& s, const T* x, const MlstmParams<T>& p, const MlstmCache<T>& cache);

// dy [H, T*B] dL/dh_t for every step (null: zero); dh_last [H, B] beyond dy (null: zero).
// g ACCUMULATES; dx [In, T*B] is ASSIGNED (null: skipped).
template <typename T>
void mlstm_backward(const MlstmShape& s, const T* x, const MlstmParams<T>& p, const MlstmCache<T>& cache,
                    const T* dy, const T* dh_last, T* dx, const MlstmGrads<T>& g, const MlstmBackwardWork<T>& work);

inline double mlstm_macs_per_window(Index input, Index hidden, Index steps) {
  return double(steps) * (double(input) * 5.0 * double(hidden) + 5.0 * double(hidden) * double(hidden));
}

}  // namespace wavedir::nn
