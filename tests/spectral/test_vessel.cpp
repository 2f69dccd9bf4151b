// Vessel mode at speed: a spread sea seen from either side at 1.5 m/s must give its direction
// and its spread without a bias that depends on the side the waves come from (docs/spectral.md
// "Vessel at speed"); the Doppler hazards per segment, by name; the edges of the search.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <string>

#include "synthetic.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/doppler.hpp"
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
  return spectral_binder().read(params::with_defaults(spectral_section(), {{"mode", "vessel"}}));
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

namespace {

bool has_flag(const Estimate& e, const std::string& name) { return std::find(e.flags.begin(), e.flags.end(), name) != e.flags.end(); }

// A narrow sea: 40 components in f0 +- half_width_hz from one direction.
std::vector<test::Component> narrow(double f0, double from_deg, double hs_m, std::uint64_t seed, double half_width_hz = 0.02) {
  test::SplitMix rng{seed};
  std::vector<test::Component> out;
  const double a = hs_m / 4.0 * std::sqrt(2.0 / 40);
  for (int i = 0; i < 40; ++i)
    out.push_back({f0 - half_width_hz + 2 * half_width_hz * (i + rng.uniform()) / 40, from_deg, a, 2 * kPi * rng.uniform()});
  return out;
}

}  // namespace

TEST_CASE("Doppler hazards by name, against hand-computed roots", "[spectral]") {
  // a = 1.5 m/s following, encounter peak 0.2 Hz: w_e = 1.25664, c = 4 a w_e / g = 0.76884,
  // w = 2 w_e / (1 + sqrt(1 - c)) = 1.69726 rad/s, f_p = 0.27013 Hz; f* = g / (4 pi a) = 0.52026
  // < 2 f_p = 0.54026: fold. 2 f* = 1.0405 > max_hz 0.6: nothing reversed. The low edge of the
  // band's lower half, f_p / sqrt(2) = 0.19101 Hz, is seen at 0.19101 - 2 pi 0.19101^2 1.5 / g =
  // 0.15595 Hz.
  DopplerCheck c = doppler_check(0.2, 1.5, 0.1, 0.6, 2.0);
  REQUIRE(c.wave_peak_hz);
  CHECK(*c.wave_peak_hz == Approx(0.27013).epsilon(1e-4));
  CHECK(c.hazards == std::vector<std::string>{"doppler_fold"});
  CHECK(encounter_hz(0.191011, 1.5) == Approx(0.155946).epsilon(1e-4));
  // ... which is below min_hz 0.16: part of the sea is hidden below the search.
  CHECK(doppler_check(0.2, 1.5, 0.16, 0.6, 2.0).hazards == std::vector<std::string>{"doppler_fold", "doppler_hidden"});
  // a = 3 m/s: c = 1.5377 > 1, no root (fold); 2 f* = 0.52026 < 0.6: waves the method reads at
  // rest come back reversed.
  c = doppler_check(0.2, 3.0, 0.1, 0.6, 2.0);
  CHECK_FALSE(c.wave_peak_hz);
  CHECK(c.hazards == std::vector<std::string>{"doppler_fold", "doppler_reversed"});
  // a = 0.5 m/s: f_p = 2 w_e / (1 + sqrt(1 - 0.25628)) / 2 pi = 0.21478 Hz, f* = 1.5608: no fold;
  // the low edge 0.15187 Hz is seen at 0.14448 Hz, above min_hz: no hazard.
  c = doppler_check(0.2, 0.5, 0.1, 0.6, 2.0);
  CHECK(*c.wave_peak_hz == Approx(0.21478).epsilon(1e-4));
  CHECK(c.hazards.empty());
  // Head seas have none.
  CHECK(doppler_check(0.2, -1.5, 0.1, 0.6, 2.0).hazards.empty());
}

TEST_CASE("a window of two legs 150 degrees apart is flagged by its following leg, not cleared by its mean velocity", "[spectral]") {
  // Waves from 335 at 0.3 Hz; 2 m/s along legs of 32 s, alternately heading 155 (following:
  // a = +2, f* = g / (4 pi 2) = 0.390 < 2 x 0.3; seen at 0.3 - k 2 / (2 pi) = 0.185 Hz, bin
  // 0.1875, whose lower-branch root is 0.313 Hz) and 305 (a = 2 cos 150 = -1.73, head seas, seen
  // at 0.400 Hz, which following at 2 m/s has no root). The mean velocity is 2 cos 75 = 0.52 m/s
  // and its a = (2 - 1.73) / 2 = 0.134 m/s, f* = 5.8 Hz: a check on the mean would clear it.
  std::vector<test::Leg> legs;
  for (int i = 0; i < 8; ++i) legs.push_back({i % 2 == 0 ? 155.0 : 305.0, 32.0});
  const auto rows = test::vessel_leg_rows(narrow(0.3, kFrom, 1.0, 5), legs, 4.0, 2.0);
  const auto c = vessel_defaults();
  const Estimate e = analyse(build_record(test::kVesselColumns, rows, c), c).whole;
  CAPTURE(e.flag_text(), e.speed_mps, e.u_cos_mu, e.band.tp_s, e.band.dir_from_deg, e.band.low_hz, e.band.high_hz);
  CHECK(has_flag(e, "doppler_fold"));
  CHECK(e.tp_is_encounter);
  CHECK(e.segments_flagged > 0);
  CHECK(e.segments_flagged < e.segments);
  // Per segment: the speed is the legs' 2 m/s (segments across a turn a little less), not the
  // mean velocity's 0.52.
  CHECK(e.speed_mps > 1.6);
  // A head-sea-only run of the same legs turned by 180 degrees for the following one is clear.
  std::vector<test::Leg> head;
  for (int i = 0; i < 8; ++i) head.push_back({i % 2 == 0 ? 335.0 : 305.0, 32.0});
  const Estimate h = analyse(build_record(test::kVesselColumns, test::vessel_leg_rows(narrow(0.3, kFrom, 1.0, 5), head, 4.0, 2.0), c), c).whole;
  CHECK(h.flags.empty());
  CHECK(h.segments_flagged == 0);
  CHECK_FALSE(h.tp_is_encounter);
}

TEST_CASE("a peak at the edge of the search is flagged, and vessel mode at rest says so", "[spectral]") {
  // A moored hull (speed 0) in 16 s swell (0.0625 +- 0.002 Hz, Hs 3 m) with a small wind sea
  // (0.25 Hz, Hs 0.2 m). Vessel defaults: 16 s segments (bins 0.0625 Hz apart), search from
  // 0.1 Hz: the lowest bin searched is 0.125 Hz (8 s), where the swell's leakage peaks.
  auto sea = narrow(0.0625, 250.0, 3.0, 7, 0.002);
  const auto wind = narrow(0.25, 20.0, 0.2, 9);
  sea.insert(sea.end(), wind.begin(), wind.end());
  const auto rows = test::vessel_rows(sea, 100.0, 2.0, 1800.0);
  auto c = vessel_defaults();
  const Estimate e = analyse(build_record(test::kVesselColumns, rows, c), c).whole;
  CAPTURE(e.flag_text(), e.tp_s);
  CHECK(has_flag(e, "peak_at_min_hz"));
  bool names_key = false, at_rest = false;
  for (const auto& w : e.warnings) {
    names_key = names_key || w.find("spectral.min_hz") != std::string::npos;
    at_rest = at_rest || w.find("at rest") != std::string::npos;
  }
  CHECK(names_key);
  CHECK(at_rest);
  // The buoy-like keys the warning names see the swell: no edge flag, Tp 16 s, from 250.
  c.segment_s = 64.0;
  c.min_hz = 0.04;
  const Estimate fixed = analyse(build_record(test::kVesselColumns, rows, c), c).whole;
  CHECK_FALSE(has_flag(fixed, "peak_at_min_hz"));
  CHECK(fixed.tp_s == Approx(16.0).margin(1.5));  // 17.2: the acceleration / w^4 at bin centres leans low (docs/spectral.md)
  CHECK(std::abs(wrap180(fixed.band.dir_from_deg - 250.0)) < 2.0);
}

// The table of docs/spectral.md "Vessel at speed": per relative sector, the bias at 1.5 m/s
// (minus the same sea's estimate at rest, which removes each realization's own error) and the
// spread, averaged over four realizations; printed (WARN) and bounded.
TEST_CASE("the bias per relative sector at 1.5 m/s (prints the table of docs/spectral.md)", "[spectral][slow][sectors]") {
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
    CHECK(std::abs(bias) < 3.0);  // measured at most 2.71 (at -120); the per-bin moments reached 7.44
    CHECK(rest_spread == Approx(kTrueSpread).margin(1.0));
    CHECK(spread < kTrueSpread + 5.0);  // still high at speed, by up to 4.5 (docs/spectral.md)
  }
}
