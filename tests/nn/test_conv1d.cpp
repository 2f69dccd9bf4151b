// Conv1d (im2col + GEMM): a hand-computed forward, gradients against central differences
// (double) for stride 1 and 2 with padding, and accumulate-versus-assign.
#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "wavedir/nn/conv1d.hpp"

using namespace wavedir;
using namespace wavedir::nn;

namespace {

struct ConvBuffers {
  Conv1dShape s;
  std::vector<double> cols, dcols;
  explicit ConvBuffers(const Conv1dShape& shape) : s(shape) {
    const auto z = conv1d_sizes(s);
    cols.resize(std::size_t(z.cols));
    dcols.resize(std::size_t(z.dcols));
  }
  Conv1dCache<double> cache() { return {cols.data()}; }
  Conv1dBackwardWork<double> work() { return {dcols.data()}; }
};

void check_conv_gradients(const Conv1dShape& s, std::uint64_t seed) {
  ConvBuffers buf(s);
  Rng rng(seed);
  const Index Lo = s.out_length();
  auto x = gradcheck::random_vector(std::size_t(s.in_channels * s.length * s.batch), rng);
  auto w = gradcheck::random_vector(std::size_t(s.out_channels * s.in_channels * s.kernel), rng);
  auto b = gradcheck::random_vector(std::size_t(s.out_channels), rng);
  auto r = gradcheck::random_vector(std::size_t(s.out_channels * Lo * s.batch), rng);
  std::vector<double> y(r.size());
  auto loss = [&] {
    conv1d_forward(s, y.data(), x.data(), w.data(), b.data(), buf.cache());
    return gradcheck::dot(y.data(), r);
  };
  std::vector<double> dx(x.size()), dw(w.size(), 0.0), db(b.size(), 0.0);
  loss();
  conv1d_backward(s, dx.data(), dw.data(), db.data(), r.data(), w.data(), buf.cache(), buf.work());
  gradcheck::check("x", x.data(), x.size(), dx, loss);
  gradcheck::check("weight", w.data(), w.size(), dw, loss);
  gradcheck::check("bias", b.data(), b.size(), db, loss);
}

}  // namespace

TEST_CASE("conv1d forward matches a hand-computed convolution with zero padding", "[nn][conv1d]") {
  // One input channel, one output channel, kernel (1, 2, 3), padding 1, x = (1, 0, 2) in one window:
  //   y_0 = 1*0 + 2*1 + 3*0 = 2;  y_1 = 1*1 + 2*0 + 3*2 = 7;  y_2 = 1*0 + 2*2 + 3*0 = 4  (+ bias 0.5)
  Conv1dShape s{1, 1, 3, 1, 1, 3, 1};
  ConvBuffers buf(s);
  const double x[] = {1, 0, 2}, w[] = {1, 2, 3}, b[] = {0.5};
  double y[3];
  conv1d_forward(s, y, x, w, b, buf.cache());
  CHECK(y[0] == 2.5);
  CHECK(y[1] == 7.5);
  CHECK(y[2] == 4.5);
  // Stride 2 keeps y_0 and y_2.
  Conv1dShape s2{1, 1, 3, 2, 1, 3, 1};
  REQUIRE(s2.out_length() == 2);
  ConvBuffers buf2(s2);
  conv1d_forward(s2, y, x, w, b, buf2.cache());
  CHECK(y[0] == 2.5);
  CHECK(y[1] == 4.5);
}

TEST_CASE("conv1d forward uses PyTorch's [Cout, Cin, k] weight layout and the time-block layout", "[nn][conv1d]") {
  // Two input channels, kernel 2, no padding, two windows of length 2: y = sum_ci sum_j w[ci, j] x[ci, t + j].
  Conv1dShape s{2, 1, 2, 1, 0, 2, 2};
  ConvBuffers buf(s);
  // x [Cin=2, L*B=4]: column t*B + b. Window 0: ch0 (1, 2), ch1 (3, 4); window 1: ch0 (5, 6), ch1 (7, 8).
  const double x[] = {1, 3, 5, 7, 2, 4, 6, 8};
  const double w[] = {1, 10, 100, 1000};  // w[0][0]=1, w[0][1]=10, w[1][0]=100, w[1][1]=1000
  double y[2];
  conv1d_forward<double>(s, y, x, w, nullptr, buf.cache());
  CHECK(y[0] == 1 * 1 + 10 * 2 + 100 * 3 + 1000 * 4);
  CHECK(y[1] == 1 * 5 + 10 * 6 + 100 * 7 + 1000 * 8);
}

TEST_CASE("conv1d backward matches central differences", "[nn][conv1d]") {
  SECTION("kernel 3, stride 1, padding 1") { check_conv_gradients({3, 4, 3, 1, 1, 5, 2}, 11); }
  SECTION("kernel 3, stride 2, padding 1") { check_conv_gradients({2, 3, 3, 2, 1, 6, 3}, 12); }
  SECTION("kernel 1, stride 2, no padding (a projection shortcut)") { check_conv_gradients({3, 2, 1, 2, 0, 5, 2}, 13); }
}

TEST_CASE("conv1d backward accumulates parameter gradients and assigns the input gradient", "[nn][conv1d]") {
  Conv1dShape s{2, 3, 3, 1, 1, 4, 2};
  ConvBuffers buf(s);
  Rng rng(5);
  auto x = gradcheck::random_vector(std::size_t(2 * 4 * 2), rng), w = gradcheck::random_vector(18, rng),
       dy = gradcheck::random_vector(std::size_t(3 * 4 * 2), rng);
  std::vector<double> y(dy.size()), dx(x.size(), 0.0), dw(w.size(), 0.0), db(3, 0.0);
  conv1d_forward<double>(s, y.data(), x.data(), w.data(), nullptr, buf.cache());
  conv1d_backward(s, dx.data(), dw.data(), db.data(), dy.data(), w.data(), buf.cache(), buf.work());
  const auto dx1 = dx, dw1 = dw, db1 = db;
  std::fill(dx.begin(), dx.end(), 123.0);
  conv1d_backward(s, dx.data(), dw.data(), db.data(), dy.data(), w.data(), buf.cache(), buf.work());
  for (std::size_t i = 0; i < dx.size(); ++i) CHECK(dx[i] == Approx(dx1[i]));
  for (std::size_t i = 0; i < dw.size(); ++i) CHECK(dw[i] == Approx(2 * dw1[i]));
  for (std::size_t i = 0; i < db.size(); ++i) CHECK(db[i] == Approx(2 * db1[i]));
}
