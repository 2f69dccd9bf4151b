// Linear layer and activations: gradients against central differences (double), and the
// accumulate-versus-assign rule of the backward kernels.
#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "wavedir/nn/activations.hpp"
#include "wavedir/nn/linear.hpp"

using namespace wavedir;
using namespace wavedir::nn;

TEST_CASE("linear backward matches central differences", "[nn][linear]") {
  const Index in = 5, out = 3, B = 4;
  Rng rng(1);
  auto x = gradcheck::random_vector(in * B, rng), w = gradcheck::random_vector(out * in, rng),
       b = gradcheck::random_vector(out, rng), r = gradcheck::random_vector(out * B, rng);
  std::vector<double> y(out * B);
  // L = sum(r .* y): dL/dy = r.
  auto loss = [&] {
    linear_forward(y.data(), x.data(), w.data(), b.data(), in, out, B);
    return gradcheck::dot(y.data(), r);
  };
  std::vector<double> dx(in * B), dw(out * in, 0.0), db(out, 0.0);
  loss();
  linear_backward(dx.data(), dw.data(), db.data(), r.data(), x.data(), w.data(), in, out, B);
  gradcheck::check("x", x.data(), x.size(), dx, loss);
  gradcheck::check("weight", w.data(), w.size(), dw, loss);
  gradcheck::check("bias", b.data(), b.size(), db, loss);
}

TEST_CASE("linear forward computes W x + b in PyTorch's row-major layout", "[nn][linear]") {
  // W = [[1, 2], [3, 4], [5, 6]] (row-major [3, 2]), x = two windows (1, -1) and (0, 2).
  const double w[] = {1, 2, 3, 4, 5, 6}, b[] = {0.5, 0, -1}, x[] = {1, -1, 0, 2};
  double y[6];
  linear_forward(y, x, w, b, 2, 3, 2);
  const double expected[] = {-0.5, -1, -2, 4.5, 8, 11};
  for (int i = 0; i < 6; ++i) CHECK(y[i] == expected[i]);
}

TEST_CASE("linear backward accumulates parameter gradients and assigns the input gradient", "[nn][linear]") {
  const Index in = 3, out = 2, B = 2;
  Rng rng(2);
  auto x = gradcheck::random_vector(in * B, rng), w = gradcheck::random_vector(out * in, rng),
       dy = gradcheck::random_vector(out * B, rng);
  std::vector<double> dx(in * B, 0.0), dw(out * in, 0.0), db(out, 0.0);
  linear_backward(dx.data(), dw.data(), db.data(), dy.data(), x.data(), w.data(), in, out, B);
  const auto dx1 = dx, dw1 = dw, db1 = db;
  std::fill(dx.begin(), dx.end(), 123.0);  // garbage: must be overwritten, not added to
  linear_backward(dx.data(), dw.data(), db.data(), dy.data(), x.data(), w.data(), in, out, B);
  for (std::size_t i = 0; i < dx.size(); ++i) CHECK(dx[i] == dx1[i]);
  for (std::size_t i = 0; i < dw.size(); ++i) CHECK(dw[i] == Approx(2 * dw1[i]));
  for (std::size_t i = 0; i < db.size(); ++i) CHECK(db[i] == Approx(2 * db1[i]));
  // dx may be skipped.
  linear_backward<double>(nullptr, dw.data(), db.data(), dy.data(), x.data(), w.data(), in, out, B);
  CHECK(dw[0] == Approx(3 * dw1[0]));
}

namespace {

using Kernel = void (*)(double*, const double*, Index);
using Backward = void (*)(double*, const double*, const double*, Index);

void check_activation(const char* name, Kernel fwd, Backward bwd, bool avoid_zero) {
  const Index n = 24;
  Rng rng(3);
  auto x = gradcheck::random_vector(n, rng, -3.0, 3.0), r = gradcheck::random_vector(n, rng);
  if (avoid_zero)  // relu's kink: keep every input away from 0
    for (auto& v : x) v = v < 0 ? std::min(v, -0.1) : std::max(v, 0.1);
  std::vector<double> y(n), dx(n, 99.0);
  auto loss = [&] {
    fwd(y.data(), x.data(), n);
    return gradcheck::dot(y.data(), r);
  };
  loss();
  bwd(dx.data(), r.data(), y.data(), n);
  gradcheck::check(name, x.data(), x.size(), dx, loss);

  // Assign semantics and in-place use: dx aliasing dy gives the same values.
  loss();  // y at the unperturbed x again
  std::vector<double> inplace = r;
  bwd(inplace.data(), inplace.data(), y.data(), n);
  for (Index i = 0; i < n; ++i) CHECK(inplace[i] == dx[i]);
  std::vector<double> y_inplace = x;
  fwd(y_inplace.data(), y_inplace.data(), n);
  for (Index i = 0; i < n; ++i) CHECK(y_inplace[i] == y[i]);
}

}  // namespace

TEST_CASE("activation backward kernels match central differences", "[nn][activations]") {
  check_activation("relu", relu_forward<double>, relu_backward<double>, true);
  check_activation("tanh", tanh_forward<double>, tanh_backward<double>, false);
  check_activation("sigmoid", sigmoid_forward<double>, sigmoid_backward<double>, false);
}

TEST_CASE("activations have the expected values", "[nn][activations]") {
  const float x[] = {-2.0f, 0.0f, 0.5f, 3.0f};
  float y[4];
  relu_forward(y, x, 4);
  CHECK(y[0] == 0.0f);
  CHECK(y[2] == 0.5f);
  sigmoid_forward(y, x, 4);
  CHECK(y[1] == Approx(0.5f));
  CHECK(y[3] == Approx(1.0 / (1.0 + std::exp(-3.0))).epsilon(1e-6));
  tanh_forward(y, x, 4);
  CHECK(y[0] == Approx(std::tanh(-2.0)).epsilon(1e-6));
  CHECK(y[2] == Approx(std::tanh(0.5)).epsilon(1e-6));
}
