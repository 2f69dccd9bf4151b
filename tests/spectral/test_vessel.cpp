// Vessel mode at speed: a spread sea seen from either side at 1.5 m/s must give its direction
// and its spread without a bias that depends on the side the waves come from (docs/spectral.md
// "Vessel at speed").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <string>

#include "synthetic.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/spectral_params.hpp"

using namespace wavedir;
using namespace wavedir::spectral;

namespace {

// The sea of configs/sim/sea.json in deep water: JONSWAP Tp 4 s, gamma 3.3, Hs 0.5 m, cos-2s
// spreading s = 10 (first-moment spread 24.43 deg), from 335 deg; 800 components over 0.12 to
// 0.6 Hz.
constexpr double kFrom = 335.0, kSpeed = 1.5, kTrueSpread = 24.43;

// Realizations: the phases of the components (the frequencies and directions stay).
const std::vector<std::uint64_t> kSeeds = {335, 1, 2, 3};

std::vector<test::Component> scenario_sea(std::uint64_t seed) {
  auto jonswap = [](double f) {
    const double fp = 0.25, sigma = f <= fp ? 0.07 : 0.09;
    return std::pow(f, -5.0) * std::exp(-1.25 * std::pow(fp / f, 4.0)) * std::pow(3.3, std::exp(-std::pow(f - fp, 2) / (2 * sigma * sigma * fp * fp)));
  };
  auto sea = test::cos2s_sea(0.12, 0.6, jonswap, 1.0, 10.0, kFrom, 800, 335);
  double variance = 0.0;
  for (const auto& c : sea) variance += 0.5 * c.amplitude_m * c.amplitude_m;
  const double scale = 0.5 / 4.0 / std::sqrt(variance);
  test::SplitMix rng{seed};
  for (auto& c : sea) {
    c.amplitude_m *= scale;
    if (seed != 335) c.phase_rad = 2 * kPi * rng.uniform();
  }
  return sea;
}

SpectralConfig vessel_defaults() {
  return spectral_config_from_json(params::with_defaults(spectral_section(), {{"mode", "vessel"}}));
}

// The whole-record estimate of a straight run at `rel_deg` (docs/design.md §3: rel = yaw - dir,
// +90 waves from port) and `speed_mps`, 1200 s at 4 Hz.
Estimate straight_run(const std::vector<test::Component>& sea, double rel_deg, double speed_mps) {
  const double yaw = wrap360(kFrom + rel_deg);
  const auto rows = test::vessel_rows(sea, yaw, 4.0, 1200.0, speed_mps);
  const auto c = vessel_defaults();
  return analyse(build_record(test::kVesselColumns, rows, c), c).whole;
}

}  // namespace

TEST_CASE("vessel at 1.5 m/s in beam seas from either side: no heading-dependent bias of direction or spread", "[spectral]") {
  // Each run against the same sea at rest at the same heading (where every encounter bin holds
  // one wave number: the moments are exact up to the realization), over four realizations.
  // Measured (docs/spectral.md "Vessel at speed"): per-bin normalization -6.80 (waves from
  // port) and +6.56 (from starboard); the band's sums -2.19 and +2.43.
  for (double rel : {90.0, -90.0}) {
    CAPTURE(rel);
    double bias = 0.0, spread = 0.0, rest_spread = 0.0;
    for (std::uint64_t seed : kSeeds) {
      const auto sea = scenario_sea(seed);
      const Estimate rest = straight_run(sea, rel, 0.0), moving = straight_run(sea, rel, kSpeed);
      bias += wrap180(moving.band.dir_from_deg - rest.band.dir_from_deg) / kSeeds.size();
      spread += moving.band.spread_deg / kSeeds.size();
      rest_spread += rest.band.spread_deg / kSeeds.size();
    }
    CAPTURE(bias, spread, rest_spread);
    CHECK(std::abs(bias) < 3.0);
    // At rest the spread is the sea's; at speed it is still high by about 3 degrees (one
    // encounter bin mixes wave numbers, docs/spectral.md): bounded here, not removed.
    CHECK(rest_spread == Approx(kTrueSpread).margin(1.0));
    CHECK(spread == Approx(kTrueSpread + 3.0).margin(2.0));
  }
}

// The table of docs/spectral.md "Vessel at speed": per relative sector, the bias at 1.5 m/s
// (minus the same sea's estimate at rest, which removes each realization's own error) and the
// spread, averaged over four realizations; printed, not checked (the checks are above).
TEST_CASE("the bias per relative sector at 1.5 m/s (prints the table of docs/spectral.md)", "[.sectors]") {
  const auto c = vessel_defaults();
  for (double rel : {0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0, -30.0, -60.0, -90.0, -120.0, -150.0}) {
    double bias = 0.0, spread = 0.0, rest_spread = 0.0;
    for (std::uint64_t seed : kSeeds) {
      const auto sea = scenario_sea(seed);
      const Estimate rest = straight_run(sea, rel, 0.0), moving = straight_run(sea, rel, kSpeed);
      bias += wrap180(moving.band.dir_from_deg - rest.band.dir_from_deg) / kSeeds.size();
      spread += moving.band.spread_deg / kSeeds.size();
      rest_spread += rest.band.spread_deg / kSeeds.size();
    }
    WARN("| " << rel << " | " << std::fixed << std::setprecision(2) << bias << " | " << spread << " | " << rest_spread << " |");
  }
}
