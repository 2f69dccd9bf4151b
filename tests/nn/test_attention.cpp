// Multi-head self-attention and layer norm: gradients against central differences (double),
// a hand-checkable attention case, and the sinusoidal positions.
#include <catch2/catch.hpp>

#include <cmath>

#include "gradcheck.hpp"
#include "wavedir/nn/attention.hpp"
#include "wavedir/nn/layer_norm.hpp"

using namespace wavedir;
using namespace wavedir::nn;

TEST_CASE("layer norm backward matches central differences", "[nn][layer_norm]") {
  const Index d = 5, n = 4;
  Rng rng(8);
  auto x = gradcheck::random_vector(std::size_t(d * n), rng), g = gradcheck::random_vector(std::size_t(d), rng),
       b = gradcheck::random_vector(std::size_t(d), rng), r = gradcheck::random_vector(std::size_t(d * n), rng);
  std::vector<double> y(x.size()), xhat(x.size()), rstd(static_cast<std::size_t>(n));
  auto loss = [&] {
    layer_norm_forward(y.data(), x.data(), g.data(), b.data(), d, n, xhat.data(), rstd.data());
    return gradcheck::dot(y.data(), r);
  };
  loss();
  // Normalized columns: mean 0, biased variance 1 - eps-ish.
  double mean = 0, var = 0;
  for (Index i = 0; i < d; ++i) mean += xhat[std::size_t(i)];
  for (Index i = 0; i < d; ++i) var += xhat[std::size_t(i)] * xhat[std::size_t(i)];
  CHECK(std::abs(mean) < 1e-12);
  CHECK(var / d == Approx(1.0).epsilon(1e-3));
  std::vector<double> dx(x.size(), 5.0), dg(g.size(), 0.0), db(b.size(), 0.0);
  layer_norm_backward(dx.data(), dg.data(), db.data(), r.data(), g.data(), xhat.data(), rstd.data(), d, n);
  gradcheck::check("x", x.data(), x.size(), dx, loss);
  gradcheck::check("gamma", g.data(), g.size(), dg, loss);
  gradcheck::check("beta", b.data(), b.size(), db, loss);
}

TEST_CASE("attention with equal keys averages the values", "[nn][attention]") {
  // d = 2, one head, W_in = [0 (Q); 0 (K); I (V)], so every score is 0 and each output is the
  // mean of the window's values; W_out = I.
  const AttentionShape s{2, 1, 3, 1};
  const auto z_ = attention_sizes(s);
  std::vector<double> qkv(z_.qkv), attn(z_.attn), o(z_.o), y(6);
  const double w_in[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1}, b_in[6] = {}, w_out[] = {1, 0, 0, 1}, b_out[] = {0, 0};
  const double z[] = {1, 2, 3, 4, 5, 9};
  attention_forward<double>(s, y.data(), z, {w_in, b_in, w_out, b_out}, {qkv.data(), attn.data(), o.data()});
  for (int t = 0; t < 3; ++t) {
    CHECK(y[std::size_t(2 * t)] == Approx(3.0));
    CHECK(y[std::size_t(2 * t + 1)] == Approx(5.0));
  }
}

TEST_CASE("multi-head attention backward matches central differences", "[nn][attention]") {
  const AttentionShape s{4, 2, 3, 2};
  const Index d = s.dim, TB = s.steps * s.batch;
  const auto z_ = attention_sizes(s);
  Rng rng(9);
  auto z = gradcheck::random_vector(std::size_t(d * TB), rng), r = gradcheck::random_vector(std::size_t(d * TB), rng);
  auto w = gradcheck::random_vector(std::size_t(3 * d * d + 3 * d + d * d + d), rng);
  std::vector<double> qkv(z_.qkv), attn(z_.attn), o(z_.o), y(std::size_t(d * TB)), dqkv(z_.dqkv), do_(z_.do_), ds(z_.ds);
  const AttentionParams<double> p{w.data(), w.data() + 3 * d * d, w.data() + 3 * d * d + 3 * d,
                                  w.data() + 4 * d * d + 3 * d};
  const AttentionCache<double> c{qkv.data(), attn.data(), o.data()};
  auto loss = [&] {
    attention_forward(s, y.data(), z.data(), p, c);
    return gradcheck::dot(y.data(), r);
  };
  std::vector<double> gw(w.size(), 0.0), dz(z.size(), 3.0);
  const AttentionGrads<double> g{gw.data(), gw.data() + 3 * d * d, gw.data() + 3 * d * d + 3 * d,
                                 gw.data() + 4 * d * d + 3 * d};
  loss();
  attention_backward(s, dz.data(), r.data(), z.data(), p, c, g, {dqkv.data(), do_.data(), ds.data()});
  gradcheck::check("parameters", w.data(), w.size(), gw, loss);
  gradcheck::check("z", z.data(), z.size(), dz, loss);
}

TEST_CASE("sinusoidal positions follow Vaswani et al.", "[nn][attention]") {
  CHECK(positional_encoding(0, 0, 8) == 0.0);
  CHECK(positional_encoding(0, 1, 8) == 1.0);
  CHECK(positional_encoding(3, 0, 8) == Approx(std::sin(3.0)));
  CHECK(positional_encoding(3, 3, 8) == Approx(std::cos(3.0 / std::pow(10000.0, 2.0 / 8))));
  std::vector<double> x(8 * 2 * 2, 0.0);  // d 8, T 2, B 2
  add_positional_encoding(x.data(), 8, 2, 2);
  CHECK(x[8 * 3 + 0] == Approx(std::sin(1.0)));  // step 1, window 1
}
