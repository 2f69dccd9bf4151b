// The fused estimate's combination (experiment/fused_estimate.hpp) against values computed by
// hand: two von Mises estimates without outliers fuse at the product's mode, arg(k_a e^{ia} +
// k_b e^{ib}); with outlier shares, one that is far off yields instead of pulling the other.
#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/experiment/fused_estimate.hpp"

using wavedir::experiment::fuse_directions;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("two von Mises estimates fuse at the product's mode", "[experiment][fused]") {
  CHECK(fuse_directions(0.0, 10.0, 0.0, kPi / 2, 10.0, 0.0) == Approx(kPi / 4).margin(1e-12));
  // A sharp spectral estimate (kappa 1000) and a broad learned one (kappa 1), 1 rad apart: the
  // mode atan2(1000 sin 1, 1 + 1000 cos 1) = 0.999160 rad.
  CHECK(fuse_directions(0.0, 1.0, 0.0, 1.0, 1000.0, 0.0) == Approx(std::atan2(1000.0 * std::sin(1.0), 1.0 + 1000.0 * std::cos(1.0))).margin(1e-12));
  // Across the wrap: 170 and -170 deg fuse at 180 deg.
  CHECK(std::abs(std::abs(fuse_directions(170.0 * kPi / 180, 5.0, 0.0, -170.0 * kPi / 180, 5.0, 0.0)) - kPi) < 1e-12);
}

TEST_CASE("an estimate far off yields to the other when the mixtures allow outliers", "[experiment][fused]") {
  // a = 0 (kappa 100, 5 % outliers), b = 2.5 rad (kappa 20, 20 %): the von Mises parts alone
  // would fuse at atan2(20 sin 2.5, 100 + 20 cos 2.5) = 0.1416 rad; near 0, b's density is its
  // uniform share (its von Mises part is exp(20 (cos 2.5 - 1)) = 2e-16 of its peak), so the
  // product peaks at a: within the 0.5-degree grid.
  const double product = std::atan2(20.0 * std::sin(2.5), 100.0 + 20.0 * std::cos(2.5));
  CHECK(product == Approx(0.1416).margin(1e-4));
  CHECK(std::abs(fuse_directions(0.0, 100.0, 0.05, 2.5, 20.0, 0.2)) < 0.5 * kPi / 180.0);
}
