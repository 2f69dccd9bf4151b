#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "wavedir/nn/loss.hpp"

using namespace wavedir;
using namespace wavedir::nn;

TEST_CASE("mse is the mean of squared differences, as nn.MSELoss", "[nn][loss]") {
  const double pred[] = {1.0, 2.0, 0.0, -1.0}, target[] = {0.0, 2.0, 1.0, 1.0};
  CHECK(mse_forward(pred, target, 4) == Approx((1.0 + 0.0 + 1.0 + 4.0) / 4.0));
  double d[4];
  mse_backward(d, pred, target, 4);
  CHECK(d[0] == Approx(0.5));
  CHECK(d[3] == Approx(-1.0));
}

TEST_CASE("mse backward matches central differences", "[nn][loss]") {
  Rng rng(4);
  auto pred = gradcheck::random_vector(10, rng), target = gradcheck::random_vector(10, rng);
  std::vector<double> d(10);
  mse_backward(d.data(), pred.data(), target.data(), 10);
  gradcheck::check("prediction", pred.data(), pred.size(), d, [&] { return mse_forward(pred.data(), target.data(), 10); });
}
