#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/rng.hpp"
#include "wavedir/sim/heave_period.hpp"

using namespace wavedir;
using namespace wavedir::sim;

TEST_CASE("heave period: zero up-crossings of a noisy sinusoid", "[sim][heave]") {
  HeavePeriodEstimator est(20.0, 0.01, 5.0);
  Rng rng(1);
  const double T = 1.7, dt = 0.025;
  CHECK(est.value() == 5.0);
  double last = 0.0;
  for (int k = 0; k < 2400; ++k) {
    const double t = k * dt;
    last = est.update(t, 0.1 * std::sin(2 * kPi * t / T + 0.3) + 0.003 * rng.normal());
  }
  // Crossing times are interpolated to ~1 ms; over the 11 periods of the window that is 0.1 %.
  CHECK(last == Approx(T).epsilon(0.01));
}

TEST_CASE("heave period: noise inside the hysteresis band is not a wave", "[sim][heave]") {
  HeavePeriodEstimator est(20.0, 0.01, 5.0);
  Rng rng(2);
  for (int k = 0; k < 2000; ++k) est.update(k * 0.025, 0.002 * rng.normal());  // 5 sigma inside the band
  CHECK(est.value() == 5.0);
}
