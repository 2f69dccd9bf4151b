// The multiplicative LSTM layer: every gradient (parameters and input) against central
// differences with a loss on every step's hidden state, and accumulate-versus-assign.
#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "wavedir/nn/mlstm.hpp"

using namespace wavedir;
using namespace wavedir::nn;

TEST_CASE("mlstm backward matches central differences", "[nn][mlstm]") {
  const MlstmShape s{3, 4, 5, 2};
  const Index In = s.input, H = s.hidden, TB = s.steps * s.batch;
  const MlstmSizes z = mlstm_sizes(s);
  Rng rng(21);
  // Flat parameters in the layer's table order: w_mx, w_mh, w_x, b_x, w_m.
  auto w = gradcheck::random_vector(std::size_t(H * In + H * H + 4 * H * In + 4 * H + 4 * H * H), rng, -0.8, 0.8);
  auto x = gradcheck::random_vector(std::size_t(In * TB), rng), r = gradcheck::random_vector(std::size_t(H * TB), rng);
  std::vector<double> mx(z.mx), mh(z.mh), m(z.m), gates(z.gates), h(z.h), c(z.c), tc(z.tanh_c);
  std::vector<double> dgates(z.dgates), dmx(z.dmx), dmh(z.dmh), dm(z.dm), dh(z.dh), dc(z.dc);
  auto params = [&](const double* p) {
    return MlstmParams<double>{p, p + H * In, p + H * In + H * H, p + H * In + H * H + 4 * H * In,
                               p + H * In + H * H + 4 * H * (In + 1)};
  };
  const MlstmCache<double> cache{mx.data(), mh.data(), m.data(), gates.data(), h.data(), c.data(), tc.data()};
  // L = sum over steps of r_t . h_t
  auto loss = [&] {
    mlstm_forward(s, x.data(), params(w.data()), cache);
    return gradcheck::dot(h.data() + H * s.batch, r);
  };
  std::vector<double> gw(w.size(), 0.0), dx(x.size(), 7.0);
  double* g = gw.data();
  const MlstmGrads<double> grads{g, g + H * In, g + H * In + H * H, g + H * In + H * H + 4 * H * In,
                                 g + H * In + H * H + 4 * H * (In + 1)};
  const MlstmBackwardWork<double> work{dgates.data(), dmx.data(), dmh.data(), dm.data(), dh.data(), dc.data()};
  loss();
  mlstm_backward<double>(s, x.data(), params(w.data()), cache, r.data(), nullptr, dx.data(), grads, work);
  gradcheck::check("parameters", w.data(), w.size(), gw, loss);
  gradcheck::check("x", x.data(), x.size(), dx, loss);

  // A second backward doubles the parameter gradients and leaves dx as it was.
  // (The checks left the cache of a perturbed forward: recompute it.)
  std::fill(gw.begin(), gw.end(), 0.0);
  loss();
  mlstm_backward<double>(s, x.data(), params(w.data()), cache, r.data(), nullptr, dx.data(), grads, work);
  const auto gw1 = gw, dx1 = dx;
  mlstm_backward<double>(s, x.data(), params(w.data()), cache, r.data(), nullptr, dx.data(), grads, work);
  for (std::size_t i = 0; i < gw.size(); ++i) CHECK(gw[i] == Approx(2 * gw1[i]));
  for (std::size_t i = 0; i < dx.size(); ++i) CHECK(dx[i] == Approx(dx1[i]));
}
