#pragma once
// One LSTM layer over a whole sequence, as PyTorch's nn.LSTM (one layer of it):
//   [i f g o] = W_ih x_t + b_ih + W_hh h_{t-1} + b_hh        (gate order i, f, g, o)
//   i, f, o = sigmoid, g = tanh;  c_t = f c_{t-1} + i g;  h_t = o tanh(c_t)
// Stack layers by feeding one layer's h (blocks 1..T) to the next as its x.
//
// Speed (docs/design.md §9): the input projection of ALL steps is one GEMM; each step adds one
// recurrent GEMM and one fused elementwise pass; the backward computes the weight gradients as
// three GEMMs after the time loop. No kernel allocates: every buffer comes from the caller.
#include "wavedir/nn/tensor.hpp"

namespace wavedir::nn {

struct LstmShape {
  Index input = 0;   // In
  Index hidden = 0;  // H
  Index steps = 0;   // T
  Index batch = 0;   // B
  // The initial state (h0, c0) is zero: the step-0 recurrent GEMM and its gradient are skipped.
  bool zero_initial_state = true;
};

// PyTorch layout: w_ih [4H, In], w_hh [4H, H] row-major; b_ih, b_hh [4H].
template <typename T>
struct LstmParams {
  const T* w_ih;
  const T* w_hh;
  const T* b_ih;
  const T* b_hh;
};
template <typename T>
struct LstmGrads {
  T* w_ih;
  T* w_hh;
  T* b_ih;
  T* b_hh;
};

// What the forward keeps for the backward. Sizes in values, see lstm_cache_sizes().
template <typename T>
struct LstmCache {
  T* gates;   // [4H, T*B] activated gates, step t in columns [t*B, (t+1)*B)
  T* h;       // [H, (T+1)*B] block 0: h0 (written by the caller unless zero_initial_state),
              //              block t+1: h_t (the layer's output sequence is h + H*B)
  T* c;       // [H, (T+1)*B] same for the cell state
  T* tanh_c;  // [H, T*B]
};
template <typename T>
struct LstmBackwardWork {
  T* dgates;  // [4H, T*B] gradients w.r.t. the gate pre-activations
  T* dh;      // [H, B]
  T* dc;      // [H, B]
};

struct LstmSizes {
  Index gates, h, c, tanh_c;  // cache
  Index dgates, dh, dc;       // backward work
};
LstmSizes lstm_sizes(const LstmShape& s);

// x [In, T*B] (time steps as column blocks) -> cache (h, c blocks 1..T; gates; tanh_c).
// With zero_initial_state the kernel zeroes blocks 0 of h and c itself.
template <typename T>
void lstm_forward(const LstmShape& s, const T* x, const LstmParams<T>& p, const LstmCache<T>& cache);

// Inputs: the forward's x and cache;
//   dy      [H, T*B] dL/dh_t for every step (null: zero, e.g. the top layer under a head)
//   dh_last [H, B]   dL/dh_T beyond dy (null: zero);  dc_last [H, B] dL/dc_T (null: zero)
// Outputs: g (w_ih, w_hh, b_ih, b_hh) ACCUMULATE;
//   dx [In, T*B], dh0 [H, B], dc0 [H, B] are ASSIGNED, each skipped when null.
template <typename T>
void lstm_backward(const LstmShape& s, const T* x, const LstmParams<T>& p, const LstmCache<T>& cache,
                   const T* dy, const T* dh_last, const T* dc_last, T* dx, T* dh0, T* dc0,
                   const LstmGrads<T>& g, const LstmBackwardWork<T>& work);

// The single-window path (streaming prediction, batch 1): step by step with column-major copies
// of the weights, so each step is matrix-vector products over contiguous columns instead of
// PyTorch's row-major rows (several times faster than lstm_forward at batch 1).
//
// Values of one layer's packed weights: W_ih [4H, In] and W_hh [4H, H] column-major, then
// b_ih + b_hh [4H].
inline Index lstm_single_packed_size(Index input, Index hidden) { return 4 * hidden * (input + hidden + 1); }
// Fills `packed` (lstm_single_packed_size values) from PyTorch-layout parameters; call again
// whenever they change.
template <typename T>
void lstm_single_pack(T* packed, Index input, Index hidden, const LstmParams<T>& p);
// One layer over one window from a zero state: x [In, T] column-major (a window's row-major
// [T, F] as is) -> h [H, T] column-major. Work: gates [4H], c [H]. Allocation-free.
template <typename T>
void lstm_single_forward(const T* packed, Index input, Index hidden, Index steps, const T* x, T* h, T* gates, T* c);

// Streaming (one row at a time, each row in n - 1 overlapping windows): a row's input
// projection is computed once, proj [4H] = W_ih z (no bias), from a packed layer ...
template <typename T>
void lstm_single_project(const T* packed, Index input, Index hidden, const T* z, T* proj);
// ... and a window's first layer then runs from its steps' projections: step t's gate input is
// bias + proj[t] + W_ih[:, extra_col] * extra[t] (extra null: no such term; it carries a
// feature whose value depends on the window, left at zero in proj) + W_hh h_{t-1}. Equals
// lstm_single_forward on the window with that feature set to extra[t]. Allocation-free.
template <typename T>
void lstm_single_forward_projected(const T* packed, Index input, Index hidden, Index steps, const T* const* proj,
                                   Index extra_col, const T* extra, T* h, T* gates, T* c);

// Forward multiply-adds per window (the FLOP convention of the PyTorch peer: 2 per MAC).
inline double lstm_macs_per_window(Index input, Index hidden, Index steps) {
  return double(steps) * 4.0 * double(hidden) * double(input + hidden);
}

}  // namespace wavedir::nn
