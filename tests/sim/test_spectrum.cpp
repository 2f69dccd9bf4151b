// JONSWAP shape and the cos^(2s) spreading, against closed forms.
#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/core/angles.hpp"
#include "wavedir/sim/spectrum.hpp"

using namespace wavedir;
using namespace wavedir::sim;

TEST_CASE("JONSWAP: peak at 1/Tp, Goda's scale within 10 % of Hs^2/16, peak enhancement gamma", "[sim][spectrum]") {
  const double hs = 1.0, tp = 4.0, fp = 0.25;
  for (double gamma : {1.0, 3.3, 7.0}) {
    double best_f = 0.0, best = 0.0, m0 = 0.0;
    const double df = 1e-5;
    for (double f = df; f < 5.0; f += df) {
      const double s = jonswap_density(f, hs, tp, gamma);
      m0 += s * df;
      if (s > best) best = s, best_f = f;
    }
    CHECK(best_f == Approx(fp).epsilon(0.01));
    // Goda's fit of the scale is approximate (about +9 % in m0 at gamma = 1); the sea
    // generator rescales its components to Hs exactly.
    CHECK(16.0 * m0 == Approx(hs * hs).epsilon(0.10));
  }
  // At the peak, gamma^r with r = 1: the ratio to gamma = 1 is gamma times the ratio of scales.
  auto beta = [](double g) { return 0.0624 / (0.230 + 0.0336 * g - 0.185 / (1.9 + g)) * (1.094 - 0.01915 * std::log(g)); };
  CHECK(jonswap_density(fp, hs, tp, 3.3) / jonswap_density(fp, hs, tp, 1.0) == Approx(3.3 * beta(3.3) / beta(1.0)));
}

TEST_CASE("spreading: normalized, centred, first moment s/(s+1)", "[sim][spectrum]") {
  for (double s : {2.0, 10.0, 40.0}) {
    const DirectionalSpreading d(deg_to_rad(335.0), s);
    double integral = 0.0, c1 = 0.0, s1 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double th = -kPi + (i + 0.5) * 2.0 * kPi / n;
      const double w = d.density(th) * 2.0 * kPi / n;
      integral += w;
      c1 += w * std::cos(th - d.mean());
      s1 += w * std::sin(th - d.mean());
    }
    CHECK(integral == Approx(1.0).epsilon(1e-6));
    CHECK(c1 == Approx(s / (s + 1.0)).epsilon(1e-4));
    CHECK(s1 == Approx(0.0).margin(1e-9));
    // Quantiles on a uniform grid of u reproduce the same moment (the inverse CDF is right).
    double qc = 0.0, qs = 0.0;
    const int m = 20000;
    for (int i = 0; i < m; ++i) {
      const double th = d.quantile((i + 0.5) / m);
      qc += std::cos(th - d.mean()) / m;
      qs += std::sin(th - d.mean()) / m;
    }
    CHECK(qc == Approx(s / (s + 1.0)).epsilon(1e-3));
    CHECK(qs == Approx(0.0).margin(1e-6));
    CHECK(d.quantile(0.5) == Approx(d.mean()).margin(1e-3));
  }
}
