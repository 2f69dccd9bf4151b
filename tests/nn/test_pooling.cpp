// Global average pooling over time: values and gradients.
#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "wavedir/nn/pooling.hpp"

using namespace wavedir;
using namespace wavedir::nn;

TEST_CASE("mean pooling averages the time blocks of each window", "[nn][pooling]") {
  // C = 1, L = 3, B = 2: columns t*B + b. Window 0: (1, 2, 6), window 1: (3, 0, 0).
  const double x[] = {1, 3, 2, 0, 6, 0};
  double y[2];
  mean_pool_forward(y, x, 1, 3, 2);
  CHECK(y[0] == Approx(3.0));
  CHECK(y[1] == Approx(1.0));
}

TEST_CASE("mean pooling backward matches central differences and assigns", "[nn][pooling]") {
  const Index C = 3, L = 4, B = 2;
  Rng rng(3);
  auto x = gradcheck::random_vector(std::size_t(C * L * B), rng), r = gradcheck::random_vector(std::size_t(C * B), rng);
  std::vector<double> y(r.size());
  auto loss = [&] {
    mean_pool_forward(y.data(), x.data(), C, L, B);
    return gradcheck::dot(y.data(), r);
  };
  std::vector<double> dx(x.size(), 99.0);
  mean_pool_backward(dx.data(), r.data(), C, L, B);
  gradcheck::check("x", x.data(), x.size(), dx, loss);
}
