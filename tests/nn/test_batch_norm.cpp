// Batch norm 1d (PyTorch's nn.BatchNorm1d on (B, C, L)): hand-computed statistics and running
// updates (unbiased variance, momentum 0.1), eval mode on the running statistics, gradients
// against central differences (double) in both modes, accumulate-versus-assign.
#include <catch2/catch.hpp>

#include <cmath>

#include "gradcheck.hpp"
#include "wavedir/nn/batch_norm.hpp"

using namespace wavedir;
using namespace wavedir::nn;

namespace {

struct BnBuffers {
  Index C, N;
  std::vector<double> gamma, beta, rm, rv, xhat, rstd, work;
  std::int64_t tracked = 0;
  BnBuffers(Index c, Index n)
      : C(c), N(n), gamma(std::size_t(c), 1.0), beta(std::size_t(c), 0.0), rm(std::size_t(c), 0.0), rv(std::size_t(c), 1.0),
        xhat(std::size_t(c * n)), rstd(std::size_t(c)), work(std::size_t(3 * c)) {}
  BatchNormState<double> state() { return {rm.data(), rv.data(), &tracked}; }
  BatchNormCache<double> cache() { return {xhat.data(), rstd.data()}; }
};

void check_bn_gradients(Index C, Index N, bool training, std::uint64_t seed) {
  BnBuffers buf(C, N);
  Rng rng(seed);
  auto x = gradcheck::random_vector(std::size_t(C * N), rng, -2.0, 2.0);
  buf.gamma = gradcheck::random_vector(std::size_t(C), rng, 0.5, 1.5);
  buf.beta = gradcheck::random_vector(std::size_t(C), rng);
  buf.rm = gradcheck::random_vector(std::size_t(C), rng, -0.5, 0.5);
  buf.rv = gradcheck::random_vector(std::size_t(C), rng, 0.5, 2.0);
  auto r = gradcheck::random_vector(x.size(), rng);
  std::vector<double> y(x.size());
  auto loss = [&] {
    batch_norm_forward(y.data(), x.data(), buf.gamma.data(), buf.beta.data(), buf.state(), C, N, training, buf.cache());
    return gradcheck::dot(y.data(), r);
  };
  std::vector<double> dx(x.size()), dg(std::size_t(C), 0.0), db(std::size_t(C), 0.0);
  loss();
  batch_norm_backward(dx.data(), dg.data(), db.data(), r.data(), buf.gamma.data(), C, N, training, buf.cache(),
                      buf.work.data());
  gradcheck::check("x", x.data(), x.size(), dx, loss);
  gradcheck::check("gamma", buf.gamma.data(), buf.gamma.size(), dg, loss);
  gradcheck::check("beta", buf.beta.data(), buf.beta.size(), db, loss);
}

}  // namespace

TEST_CASE("batch norm training mode normalizes each channel over windows and time and updates the running statistics",
          "[nn][batch_norm]") {
  // Two channels, N = 4 columns (e.g. L = 2 steps x B = 2 windows).
  // Channel 0: 1, 2, 3, 6 -> mean 3, biased var (4 + 1 + 0 + 9) / 4 = 3.5, unbiased 14 / 3.
  // Channel 1: constant 5 -> mean 5, var 0.
  BnBuffers buf(2, 4);
  buf.gamma = {2.0, 1.0};
  buf.beta = {0.5, -1.0};
  const double x[] = {1, 5, 2, 5, 3, 5, 6, 5};  // column-major [2, 4]
  double y[8];
  batch_norm_forward(y, x, buf.gamma.data(), buf.beta.data(), buf.state(), 2, 4, true, buf.cache());
  const double r0 = 1.0 / std::sqrt(3.5 + 1e-5);
  CHECK(y[0] == Approx(2.0 * (1 - 3) * r0 + 0.5).epsilon(1e-12));
  CHECK(y[2] == Approx(2.0 * (2 - 3) * r0 + 0.5).epsilon(1e-12));
  CHECK(y[6] == Approx(2.0 * (6 - 3) * r0 + 0.5).epsilon(1e-12));
  for (int j = 0; j < 4; ++j) CHECK(y[2 * j + 1] == Approx(-1.0).margin(1e-12));  // (5 - 5) * rstd * 1 - 1
  // running = 0.9 running + 0.1 batch, with the UNBIASED variance.
  CHECK(buf.rm[0] == Approx(0.1 * 3.0).epsilon(1e-14));
  CHECK(buf.rm[1] == Approx(0.1 * 5.0).epsilon(1e-14));
  CHECK(buf.rv[0] == Approx(0.9 + 0.1 * 14.0 / 3.0).epsilon(1e-14));
  CHECK(buf.rv[1] == Approx(0.9).epsilon(1e-14));
  CHECK(buf.tracked == 1);
  batch_norm_forward(y, x, buf.gamma.data(), buf.beta.data(), buf.state(), 2, 4, true, buf.cache());
  CHECK(buf.rm[0] == Approx(0.9 * 0.3 + 0.3).epsilon(1e-14));
  CHECK(buf.tracked == 2);
}

TEST_CASE("batch norm eval mode uses the running statistics and leaves them alone", "[nn][batch_norm]") {
  BnBuffers buf(1, 3);
  buf.gamma = {3.0};
  buf.beta = {1.0};
  buf.rm = {2.0};
  buf.rv = {4.0 - 1e-5};  // rstd = 1/2
  const double x[] = {2, 4, -2};
  double y[3];
  batch_norm_forward(y, x, buf.gamma.data(), buf.beta.data(), buf.state(), 1, 3, false, buf.cache());
  CHECK(y[0] == Approx(1.0).epsilon(1e-12));
  CHECK(y[1] == Approx(3.0 * 1.0 + 1.0).epsilon(1e-12));
  CHECK(y[2] == Approx(3.0 * -2.0 + 1.0).epsilon(1e-12));
  CHECK(buf.rm[0] == 2.0);
  CHECK(buf.rv[0] == 4.0 - 1e-5);
  CHECK(buf.tracked == 0);
}

TEST_CASE("batch norm backward matches central differences in training mode", "[nn][batch_norm]") {
  SECTION("3 channels over 10 columns") { check_bn_gradients(3, 10, true, 21); }
  SECTION("5 channels over 4 columns") { check_bn_gradients(5, 4, true, 22); }
}

TEST_CASE("batch norm backward matches central differences in eval mode", "[nn][batch_norm]") {
  check_bn_gradients(4, 6, false, 23);
}

TEST_CASE("batch norm backward accumulates parameter gradients and assigns the input gradient", "[nn][batch_norm]") {
  for (bool training : {true, false}) {
    INFO("training " << training);
    BnBuffers buf(3, 5);
    Rng rng(7);
    auto x = gradcheck::random_vector(15, rng), dy = gradcheck::random_vector(15, rng);
    buf.gamma = gradcheck::random_vector(3, rng, 0.5, 1.5);
    std::vector<double> y(15), dx(15, 0.0), dg(3, 0.0), db(3, 0.0);
    batch_norm_forward(y.data(), x.data(), buf.gamma.data(), buf.beta.data(), buf.state(), 3, 5, training, buf.cache());
    batch_norm_backward(dx.data(), dg.data(), db.data(), dy.data(), buf.gamma.data(), 3, 5, training, buf.cache(),
                        buf.work.data());
    const auto dx1 = dx, dg1 = dg, db1 = db;
    std::fill(dx.begin(), dx.end(), 123.0);
    batch_norm_backward(dx.data(), dg.data(), db.data(), dy.data(), buf.gamma.data(), 3, 5, training, buf.cache(),
                        buf.work.data());
    for (std::size_t i = 0; i < dx.size(); ++i) CHECK(dx[i] == Approx(dx1[i]));
    for (std::size_t i = 0; i < 3; ++i) CHECK(dg[i] == Approx(2 * dg1[i]));
    for (std::size_t i = 0; i < 3; ++i) CHECK(db[i] == Approx(2 * db1[i]));
    // In place: dx may alias dy.
    std::vector<double> d = dy, g2(3, 0.0), b2(3, 0.0);
    batch_norm_backward(d.data(), g2.data(), b2.data(), d.data(), buf.gamma.data(), 3, 5, training, buf.cache(),
                        buf.work.data());
    for (std::size_t i = 0; i < d.size(); ++i) CHECK(d[i] == Approx(dx1[i]));
  }
}
