// Adam against steps computed by hand from PyTorch's formulas, and gradient-norm clipping.
#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/train/adam.hpp"
#include "wavedir/train/clip.hpp"

using namespace wavedir::train;

TEST_CASE("Adam reproduces hand-computed PyTorch steps", "[train][adam]") {
  // One parameter p = 1, lr 0.1, gradients 0.5 then -0.2.
  Adam<double> adam(1, AdamConfig{0.1, 0.9, 0.999, 1e-8, 0.0});
  double p = 1.0, g = 0.5;
  adam.step(&p, &g);
  // m = 0.05, v = 0.00025; m_hat / (sqrt(v_hat) + eps) = (0.05 / 0.1) / (0.5 + 1e-8).
  const double p1 = 1.0 - (0.1 / 0.1) * 0.05 / (std::sqrt(0.00025) / std::sqrt(0.001) + 1e-8);
  CHECK(p == Approx(p1).epsilon(1e-14));
  CHECK(p1 == Approx(0.9).epsilon(1e-7));
  g = -0.2;
  adam.step(&p, &g);
  // m = 0.9 * 0.05 - 0.1 * 0.2 = 0.025; v = 0.999 * 0.00025 + 0.001 * 0.04 = 0.00028975.
  const double bc1 = 1 - 0.81, bc2 = 1 - 0.998001;
  const double p2 = p1 - (0.1 / bc1) * 0.025 / (std::sqrt(0.00028975) / std::sqrt(bc2) + 1e-8);
  CHECK(p == Approx(p2).epsilon(1e-14));
  CHECK(adam.steps() == 2);
  CHECK(adam.first_moment()[0] == Approx(0.025));
  CHECK(adam.second_moment()[0] == Approx(0.00028975));
}

TEST_CASE("Adam's eps sits outside the square root", "[train][adam]") {
  // A zero gradient on the first step: m = v = 0 and the update is 0 / (0 + eps) = 0, whereas a
  // tiny gradient moves the parameter by about lr (|m_hat| / sqrt(v_hat) = 1) only when it
  // dominates eps.
  Adam<double> adam(2, AdamConfig{0.01, 0.9, 0.999, 1e-8, 0.0});
  double p[2] = {0.0, 0.0}, g[2] = {0.0, 1e-3};
  adam.step(p, g);
  CHECK(p[0] == 0.0);
  CHECK(p[1] == Approx(-0.01 * 1e-3 / (1e-3 + 1e-8)).epsilon(1e-12));
}

TEST_CASE("Adam's weight decay adds wd * p to the gradient (L2, PyTorch's Adam)", "[train][adam]") {
  Adam<double> adam(1, AdamConfig{0.1, 0.9, 0.999, 1e-8, 0.5});
  double p = 2.0, g = 0.0;
  adam.step(&p, &g);
  // g' = 0 + 0.5 * 2 = 1: m_hat = 1, v_hat = 1, step = 0.1 / (1 + 1e-8).
  CHECK(p == Approx(2.0 - 0.1 / (1.0 + 1e-8)).epsilon(1e-14));
}

TEST_CASE("float Adam follows the double one", "[train][adam]") {
  Adam<float> af(3, AdamConfig{});
  Adam<double> ad(3, AdamConfig{});
  float pf[3] = {0.5f, -1.0f, 2.0f};
  double pd[3] = {0.5, -1.0, 2.0};
  for (int s = 0; s < 10; ++s) {
    const float gf[3] = {0.1f * float(s), -0.3f, 0.05f};
    const double gd[3] = {double(gf[0]), double(gf[1]), double(gf[2])};
    af.step(pf, gf);
    ad.step(pd, gd);
  }
  for (int i = 0; i < 3; ++i) CHECK(pf[i] == Approx(pd[i]).epsilon(1e-5));
}

TEST_CASE("clip_grad_norm scales by max_norm / (norm + 1e-6) above the limit only", "[train][clip]") {
  float g[2] = {3.0f, 4.0f};
  CHECK(clip_grad_norm(g, 2, 10.0) == Approx(5.0));
  CHECK(g[0] == 3.0f);
  CHECK(clip_grad_norm(g, 2, 1.0) == Approx(5.0));
  CHECK(g[0] == Approx(3.0 / (5.0 + 1e-6)));
  CHECK(g[1] == Approx(4.0 / (5.0 + 1e-6)));
  CHECK(clip_grad_norm(g, 2, 0.0) == Approx(1.0).epsilon(1e-5));  // measure only
}
