// The LSTM kernels: a 3-layer stack with non-zero initial states against central differences
// (double), the zero-initial-state path, accumulate-versus-assign, and float against double.
#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "wavedir/nn/lstm.hpp"

using namespace wavedir;
using namespace wavedir::nn;

namespace {

// A stack of LSTM layers built from the kernels, owning its buffers.
template <typename T>
struct Stack {
  Index F, H, T_, B, L;
  bool zero_init;
  std::vector<std::vector<T>> w_ih, w_hh, b_ih, b_hh, gates, h, c, tc;
  std::vector<std::vector<T>> g_wih, g_whh, g_bih, g_bhh, dx, dh0, dc0;
  std::vector<T> dgates, dh, dc;

  Stack(Index F_, Index H_, Index T__, Index B_, Index L_, bool zero, std::uint64_t seed)
      : F(F_), H(H_), T_(T__), B(B_), L(L_), zero_init(zero) {
    Rng rng(seed);
    auto rnd = [&](Index n, double s) {
      std::vector<T> v(static_cast<std::size_t>(n));
      for (auto& x : v) x = T(rng.uniform(-s, s));
      return v;
    };
    for (Index l = 0; l < L; ++l) {
      const Index in = l == 0 ? F : H;
      const LstmSizes sz = lstm_sizes(shape(l));
      w_ih.push_back(rnd(4 * H * in, 0.6));
      w_hh.push_back(rnd(4 * H * H, 0.6));
      b_ih.push_back(rnd(4 * H, 0.5));
      b_hh.push_back(rnd(4 * H, 0.5));
      gates.emplace_back(sz.gates);
      h.push_back(rnd(sz.h, 0.8));  // block 0 is the initial state
      c.push_back(rnd(sz.c, 0.8));
      tc.emplace_back(sz.tanh_c);
      g_wih.emplace_back(w_ih.back().size());
      g_whh.emplace_back(w_hh.back().size());
      g_bih.emplace_back(4 * H);
      g_bhh.emplace_back(4 * H);
      dx.emplace_back(in * T_ * B);
      dh0.emplace_back(H * B);
      dc0.emplace_back(H * B);
      dgates.resize(sz.dgates);
      dh.resize(sz.dh);
      dc.resize(sz.dc);
    }
  }
  LstmShape shape(Index l) const { return LstmShape{l == 0 ? F : H, H, T_, B, zero_init}; }
  LstmParams<T> params(Index l) const { return {w_ih[l].data(), w_hh[l].data(), b_ih[l].data(), b_hh[l].data()}; }
  LstmCache<T> cache(Index l) { return {gates[l].data(), h[l].data(), c[l].data(), tc[l].data()}; }
  const T* output(Index l) const { return h[l].data() + H * B; }  // h_1..h_T

  void forward(const T* x) {
    for (Index l = 0; l < L; ++l) lstm_forward(shape(l), l == 0 ? x : output(l - 1), params(l), cache(l));
  }
  // dy_top [H, T*B] on the top layer's outputs; dh_last[l], dc_last[l] on every layer's final state.
  void backward(const T* x, const T* dy_top, const std::vector<std::vector<T>>& dh_last,
                const std::vector<std::vector<T>>& dc_last) {
    for (Index l = L - 1; l >= 0; --l) {
      const T* dy = l == L - 1 ? dy_top : dx[l + 1].data();
      lstm_backward<T>(shape(l), l == 0 ? x : output(l - 1), params(l), cache(l), dy, dh_last[l].data(),
                       dc_last[l].data(), dx[l].data(), zero_init ? nullptr : dh0[l].data(),
                       zero_init ? nullptr : dc0[l].data(),
                       LstmGrads<T>{g_wih[l].data(), g_whh[l].data(), g_bih[l].data(), g_bhh[l].data()},
                       LstmBackwardWork<T>{dgates.data(), dh.data(), dc.data()});
    }
  }
};


void run_gradient_check(bool zero_init) {
  const Index F = 3, H = 4, T = 3, B = 2, L = 3;
  Stack<double> s(F, H, T, B, L, zero_init, 11);
  Rng rng(12);
  auto x = gradcheck::random_vector(F * T * B, rng);
  auto r_y = gradcheck::random_vector(H * T * B, rng);
  std::vector<std::vector<double>> r_h, r_c;
  for (Index l = 0; l < L; ++l) {
    r_h.push_back(gradcheck::random_vector(H * B, rng));
    r_c.push_back(gradcheck::random_vector(H * B, rng));
  }
  // L = r_y . (top outputs, every step) + sum over layers of r_h . h_T + r_c . c_T.
  auto loss = [&] {
    s.forward(x.data());
    double v = 0.0;
    const std::size_t HB = std::size_t(H * B);
    for (std::size_t i = 0; i < r_y.size(); ++i) v += s.output(L - 1)[i] * r_y[i];
    for (Index l = 0; l < L; ++l) {
      for (std::size_t i = 0; i < HB; ++i) v += s.h[l][T * HB + i] * r_h[l][i] + s.c[l][T * HB + i] * r_c[l][i];
    }
    return v;
  };
  loss();
  s.backward(x.data(), r_y.data(), r_h, r_c);
  gradcheck::check("x", x.data(), x.size(), s.dx[0], loss);
  for (Index l = 0; l < L; ++l) {
    INFO("layer " << l);
    gradcheck::check("weight_ih", s.w_ih[l].data(), s.w_ih[l].size(), s.g_wih[l], loss);
    gradcheck::check("weight_hh", s.w_hh[l].data(), s.w_hh[l].size(), s.g_whh[l], loss);
    gradcheck::check("bias_ih", s.b_ih[l].data(), s.b_ih[l].size(), s.g_bih[l], loss);
    gradcheck::check("bias_hh", s.b_hh[l].data(), s.b_hh[l].size(), s.g_bhh[l], loss);
    if (!zero_init) {
      gradcheck::check("h0", s.h[l].data(), std::size_t(H * B), s.dh0[l], loss);
      gradcheck::check("c0", s.c[l].data(), std::size_t(H * B), s.dc0[l], loss);
    }
  }
}

}  // namespace

TEST_CASE("stacked LSTM backward matches central differences with a non-zero initial state", "[nn][lstm]") {
  run_gradient_check(false);
}

TEST_CASE("stacked LSTM backward matches central differences from a zero initial state", "[nn][lstm]") {
  run_gradient_check(true);
}

TEST_CASE("LSTM forward follows PyTorch's gate order on a hand-computed step", "[nn][lstm]") {
  // One input, one hidden unit, one step, zero state: gates i, f, g, o from rows 0..3.
  const double w_ih[] = {1.0, 2.0, 0.5, -1.0}, w_hh[] = {0, 0, 0, 0}, b_ih[] = {0.1, 0, 0, 0.2},
               b_hh[] = {0, 0.3, -0.1, 0}, x[] = {0.7};
  double gates[4], h[2], c[2], tc[1];
  lstm_forward(LstmShape{1, 1, 1, 1, true}, x, LstmParams<double>{w_ih, w_hh, b_ih, b_hh},
               LstmCache<double>{gates, h, c, tc});
  auto sig = [](double v) { return 1.0 / (1.0 + std::exp(-v)); };
  const double i = sig(0.7 + 0.1), g = std::tanh(0.35 - 0.1), o = sig(-0.7 + 0.2);
  CHECK(c[1] == Approx(i * g).epsilon(1e-12));  // f multiplies the zero initial cell state
  CHECK(h[1] == Approx(o * std::tanh(i * g)).epsilon(1e-12));
}

TEST_CASE("LSTM backward accumulates parameter gradients and assigns dx, dh0, dc0", "[nn][lstm]") {
  const Index F = 3, H = 2, T = 3, B = 2;
  Stack<double> s(F, H, T, B, 1, false, 5);
  Rng rng(6);
  auto x = gradcheck::random_vector(F * T * B, rng), dy = gradcheck::random_vector(H * T * B, rng);
  std::vector<std::vector<double>> dh_last{gradcheck::random_vector(H * B, rng)},
      dc_last{gradcheck::random_vector(H * B, rng)};
  s.forward(x.data());
  s.backward(x.data(), dy.data(), dh_last, dc_last);
  const auto wih = s.g_wih[0], whh = s.g_whh[0], bih = s.g_bih[0], bhh = s.g_bhh[0];
  const auto dx = s.dx[0], dh0 = s.dh0[0], dc0 = s.dc0[0];
  for (auto* v : {&s.dx[0], &s.dh0[0], &s.dc0[0]}) std::fill(v->begin(), v->end(), -7.0);
  s.backward(x.data(), dy.data(), dh_last, dc_last);
  for (std::size_t i = 0; i < wih.size(); ++i) CHECK(s.g_wih[0][i] == Approx(2 * wih[i]));
  for (std::size_t i = 0; i < whh.size(); ++i) CHECK(s.g_whh[0][i] == Approx(2 * whh[i]));
  for (std::size_t i = 0; i < bih.size(); ++i) CHECK(s.g_bih[0][i] == Approx(2 * bih[i]));
  for (std::size_t i = 0; i < bhh.size(); ++i) CHECK(s.g_bhh[0][i] == Approx(2 * bhh[i]));
  for (std::size_t i = 0; i < dx.size(); ++i) CHECK(s.dx[0][i] == dx[i]);
  for (std::size_t i = 0; i < dh0.size(); ++i) CHECK(s.dh0[0][i] == dh0[i]);
  for (std::size_t i = 0; i < dc0.size(); ++i) CHECK(s.dc0[0][i] == dc0[i]);
}

TEST_CASE("float LSTM kernels agree with the double ones", "[nn][lstm]") {
  const Index F = 5, H = 8, T = 4, B = 3;
  Stack<double> d(F, H, T, B, 2, true, 21);
  Stack<float> f(F, H, T, B, 2, true, 21);
  Rng rng(22);
  auto x = gradcheck::random_vector(F * T * B, rng), dy = gradcheck::random_vector(H * T * B, rng);
  std::vector<float> xf(x.begin(), x.end()), dyf(dy.begin(), dy.end());
  std::vector<std::vector<double>> zd(2, std::vector<double>(H * B, 0.0));
  std::vector<std::vector<float>> zf(2, std::vector<float>(H * B, 0.0f));
  d.forward(x.data());
  f.forward(xf.data());
  for (Index i = 0; i < H * T * B; ++i) CHECK(f.output(1)[i] == Approx(d.output(1)[i]).margin(1e-5));
  d.backward(x.data(), dy.data(), zd, zd);
  f.backward(xf.data(), dyf.data(), zf, zf);
  for (std::size_t i = 0; i < d.g_wih[0].size(); ++i) CHECK(f.g_wih[0][i] == Approx(d.g_wih[0][i]).margin(1e-5));
  for (std::size_t i = 0; i < d.dx[0].size(); ++i) CHECK(f.dx[0][i] == Approx(d.dx[0][i]).margin(1e-5));
}
