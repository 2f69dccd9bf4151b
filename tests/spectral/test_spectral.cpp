// The cross-spectral estimate against hand-computed values and synthetic seas of known
// direction, spread and period (docs/spectral.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "synthetic.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/doppler.hpp"
#include "wavedir/spectral/moments.hpp"
#include "wavedir/spectral/spectral_params.hpp"
#include "wavedir/spectral/welch.hpp"

using namespace wavedir;
using namespace wavedir::spectral;
using wavedir::spectral::test::Component;

namespace {

using wavedir::spectral::test::SplitMix;

double angle_error(double a_deg, double b_deg) { return std::abs(wrap180(a_deg - b_deg)); }

// 4 x the standard deviation of column 1 (the vertical): the Hs the record actually holds.
double record_hs(const std::vector<std::vector<double>>& rows, double sign = 1.0) {
  double sum = 0.0, sum2 = 0.0;
  for (const auto& r : rows) {
    sum += sign * r[1];
    sum2 += r[1] * r[1];
  }
  const double n = static_cast<double>(rows.size());
  return 4.0 * std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

SpectralConfig config(Mode mode) {
  params::Json section = params::with_defaults(spectral_section(), {{"mode", mode == Mode::Buoy ? "buoy" : "vessel"}});
  return spectral_binder().read(section);
}

Estimate whole(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& rows, const SpectralConfig& c) {
  return analyse(build_record(columns, rows, c), c).whole;
}

// A narrow sea around f0 from one direction: 40 components in f0 +- 0.02 Hz.
std::vector<Component> narrow_sea(double f0, double from_deg, double hs_m, std::uint64_t seed) {
  SplitMix rng{seed};
  std::vector<Component> out;
  const int n = 40;
  const double a = hs_m / 4.0 * std::sqrt(2.0 / n);  // sum of a^2 / 2 = (hs / 4)^2
  for (int i = 0; i < n; ++i) out.push_back({f0 - 0.02 + 0.04 * (i + rng.uniform()) / n, from_deg, a, 2 * kPi * rng.uniform()});
  return out;
}

}  // namespace

TEST_CASE("Welch: a sine's density integrates to its variance, and the peak lies at its frequency", "[spectral]") {
  // 1 Hz sampling, 64-sample segments: 0.125 Hz is bin 8 exactly; variance of A sin = A^2 / 2.
  const int n = 64;
  std::vector<double> z(640), zero(640, 0.0);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = 2.0 * std::sin(2 * kPi * 0.125 * static_cast<double>(i));
  WelchAccumulator welch(n, 1.0);
  for (long s : segment_starts(0, 640, n)) welch.add(z.data() + s, zero.data() + s, zero.data() + s);
  REQUIRE(welch.segments() == 19);  // (640 - 64) / 32 + 1
  const CrossSpectra spectra = welch.result();
  double m0 = 0.0;
  for (const auto& s : spectra.s) m0 += s(0, 0).real() * spectra.df_hz();
  CHECK(m0 == Approx(2.0).epsilon(1e-9));
  CHECK(peak_frequency_hz(spectra, 0.01, 0.5) == Approx(0.125));
}

TEST_CASE("moments: hand-computed cross-spectra of single waves from the four cardinal points", "[spectral]") {
  // A wave from the north travels south: at the crest (z = cos) the orbit moves south, so the
  // north displacement is -sin, whose Fourier coefficient is +i times that of cos.
  // S = conj(Z) X: S_zn = i, S_ze = 0 -> a1 = 1, b1 = 0 -> from 0 deg.
  Matrix3c s = Matrix3c::Zero();
  s(0, 0) = 1.0;
  s(1, 1) = 1.0;
  s(0, 1) = {0.0, 1.0};
  s(1, 0) = std::conj(s(0, 1));
  Moments m = moments_at(s);
  CHECK(m.a1 == Approx(1.0));
  CHECK(m.b1 == Approx(0.0).margin(1e-12));
  CHECK(m.a2 == Approx(1.0));
  CHECK(m.coherence == Approx(1.0));
  CHECK(direction_from_deg(m.a1, m.b1) == Approx(0.0).margin(1e-12));
  CHECK(first_moment_spread_deg(m.a1, m.b1) == Approx(0.0).margin(1e-6));
  // From the south: the orbit moves north at the crest (+sin), S_zn = -i -> 180 deg.
  s(0, 1) = {0.0, -1.0};
  s(1, 0) = std::conj(s(0, 1));
  CHECK(direction_from_deg(moments_at(s).a1, moments_at(s).b1) == Approx(180.0));
  // From the east (90): the east displacement is -sin, S_ze = i; from the west S_ze = -i.
  s = Matrix3c::Zero();
  s(0, 0) = 1.0;
  s(2, 2) = 1.0;
  s(0, 2) = {0.0, 1.0};
  s(2, 0) = std::conj(s(0, 2));
  CHECK(direction_from_deg(moments_at(s).a1, moments_at(s).b1) == Approx(90.0));
  CHECK(moments_at(s).a2 == Approx(-1.0));
  s(0, 2) = {0.0, -1.0};
  s(2, 0) = std::conj(s(0, 2));
  CHECK(direction_from_deg(moments_at(s).a1, moments_at(s).b1) == Approx(270.0));
  // First-moment spread by hand: m1 = 0.5 -> sqrt(2 * 0.5) = 1 rad = 57.2958 deg.
  CHECK(first_moment_spread_deg(0.3, 0.4) == Approx(57.29578).epsilon(1e-6));
  // cos-2s with s = 10: m1 = 10 / 11 -> sqrt(2 / 11) = 0.426401 rad = 24.4310 deg.
  CHECK(first_moment_spread_deg(10.0 / 11.0, 0.0) == Approx(24.4310).margin(0.0001));
}

TEST_CASE("buoy and vessel: single seas from each quadrant and across 0/360 within 2 degrees", "[spectral]") {
  const double rate = 2.0, duration = 600.0;
  for (double from : {0.0, 1.5, 45.0, 100.0, 135.0, 200.0, 250.0, 315.0, 358.5}) {
    CAPTURE(from);
    const auto sea = narrow_sea(0.2, from, 1.0, static_cast<std::uint64_t>(from * 10) + 1);
    const auto buoy_log = test::buoy_rows(sea, rate, duration);
    const double hs = record_hs(buoy_log);  // about 1 m; the beats of a narrow sea move it
    const Estimate buoy = whole(test::kBuoyColumns, buoy_log, config(Mode::Buoy));
    CHECK(angle_error(buoy.band.dir_from_deg, from) < 2.0);
    CHECK(buoy.tp_s == Approx(5.0).margin(0.4));
    CHECK(buoy.band.hs_m == Approx(hs).epsilon(0.05));
    CHECK(buoy.band.confidence > 0.99);
    for (double heading : {0.0, 70.0, 190.0, 300.0}) {
      CAPTURE(heading);
      // 64 s segments as for the buoy: with the vessel's 16 s default, the acceleration divided by
      // w^4 at bin centres 0.0625 Hz apart overstates Hs (leakage into the lower bin), see docs/spectral.md.
      auto c = config(Mode::Vessel);
      c.segment_s = 64.0;
      const Estimate vessel = whole(test::kVesselColumns, test::vessel_rows(sea, heading, rate, duration), c);
      CHECK(angle_error(vessel.band.dir_from_deg, from) < 2.0);
      CHECK(angle_error(vessel.rel_dir_deg, heading - from) < 2.0);  // rel = yaw - dir
      CHECK(vessel.flags.empty());
      CHECK(vessel.band.hs_m == Approx(hs).epsilon(0.08));  // from the acceleration / w^4 at the bins
    }
  }
  // The INS's heave (positive down) gives the same direction as the acceleration.
  auto c = config(Mode::Vessel);
  c.vessel.heave = VesselHeave::Heave;
  const auto sea = narrow_sea(0.2, 222.0, 1.0, 7);
  CHECK(angle_error(whole(test::kVesselColumns, test::vessel_rows(sea, 40.0, rate, duration), c).band.dir_from_deg, 222.0) < 2.0);
}

TEST_CASE("a cos-2s sea (s = 10) recovers its mean direction and its first-moment spread of 24.4 degrees", "[spectral]") {
  // 1200 components, frequencies spread over 0.12 to 0.30 Hz, each direction a quantile of
  // D(theta) ~ cos^(2s)(theta / 2) (shuffled), so the sea's true m1 is s / (s + 1).
  const double s = 10.0, mean_from = 17.0;
  const auto sea = test::cos2s_sea(0.12, 0.30, [](double f) { return std::exp(-std::pow((f - 0.2) / 0.04, 2)); }, 0.05, s, mean_from, 1200, 11);
  auto c = config(Mode::Buoy);
  c.band_given = true;
  c.band_low_hz = 0.12;
  c.band_high_hz = 0.30;
  const Estimate e = whole(test::kBuoyColumns, test::buoy_rows(sea, 2.0, 3600.0), c);
  CHECK(angle_error(e.band.dir_from_deg, mean_from) < 2.0);
  CHECK(e.band.spread_deg == Approx(24.43).margin(3.0));
  // The same sea through a vessel at a heading: the same answer.
  auto cv = config(Mode::Vessel);
  cv.band_given = true;
  cv.band_low_hz = 0.12;
  cv.band_high_hz = 0.30;
  const Estimate v = whole(test::kVesselColumns, test::vessel_rows(sea, 123.0, 2.0, 3600.0), cv);
  CHECK(angle_error(v.band.dir_from_deg, mean_from) < 2.0);
  CHECK(v.band.spread_deg == Approx(24.43).margin(3.0));
}

TEST_CASE("a bimodal sea (swell plus wind sea) is reported per band", "[spectral]") {
  auto sea = narrow_sea(0.08, 250.0, 1.0, 3);
  const auto wind = narrow_sea(0.25, 20.0, 0.8, 5);
  sea.insert(sea.end(), wind.begin(), wind.end());
  const Estimate e = whole(test::kBuoyColumns, test::buoy_rows(sea, 2.0, 1800.0), config(Mode::Buoy));
  REQUIRE(e.bands.size() == 2);
  CHECK(e.bands[0].high_hz < 0.2);
  CHECK(angle_error(e.bands[0].dir_from_deg, 250.0) < 2.0);
  CHECK(angle_error(e.bands[1].dir_from_deg, 20.0) < 2.0);
  // Energy shares as in (1.0^2, 0.8^2) / (1.0^2 + 0.8^2) = 0.61, 0.39.
  CHECK(e.bands[0].energy_fraction == Approx(0.61).margin(0.05));
  CHECK(e.bands[1].energy_fraction == Approx(0.39).margin(0.05));
  // The headline band is the one around the most energetic peak (here also the highest): not an
  // average of the two.
  CHECK(angle_error(e.band.dir_from_deg, 250.0) < 2.0);
  CHECK(angle_error(e.band.dir_peak_deg, 250.0) < 2.0);
  CHECK(e.bands[0].leads);
  CHECK_FALSE(e.bands[1].leads);
  // A single sea has a single band, and no band list.
  CHECK(whole(test::kBuoyColumns, test::buoy_rows(narrow_sea(0.2, 90.0, 1.0, 9), 2.0, 600.0), config(Mode::Buoy)).bands.empty());
}

TEST_CASE("a record shorter than one segment is a clear error", "[spectral]") {
  const auto rows = test::buoy_rows(narrow_sea(0.2, 90.0, 1.0, 1), 2.0, 40.0);  // 40 s, segments of 64 s
  const auto c = config(Mode::Buoy);
  const Record record = build_record(test::kBuoyColumns, rows, c);
  REQUIRE_THROWS_AS(analyse(record, c), DataError);
  REQUIRE_THROWS_WITH(analyse(record, c), Catch::Contains("shorter than one segment") && Catch::Contains("64"));
  // A missing column is named.
  REQUIRE_THROWS_WITH(build_record({"time", "disp_up", "disp_north"}, {{0, 0, 0}, {1, 0, 0}}, c), Catch::Contains("disp_east"));
}

TEST_CASE("windows: at least two segments each, gaps break the record and windows that lose segments are dropped", "[spectral]") {
  auto c = config(Mode::Buoy);
  params::Json section = params::with_defaults(spectral_section(), {{"window_s", 96}, {"step_s", 48}});
  c = spectral_binder().read(section);
  auto rows = test::buoy_rows(narrow_sea(0.2, 300.0, 1.0, 2), 2.0, 600.0);
  // A 10 s hole at 300 s: longer than max_gap_s.
  rows.erase(rows.begin() + 600, rows.begin() + 620);
  const Record record = build_record(test::kBuoyColumns, rows, c);
  REQUIRE(record.pieces.size() == 2);
  const Analysis a = analyse(record, c);
  // Starts 0, 48, ..., 480 (11 windows); the ones around the hole keep fewer than two
  // 64 s segments: 240 (240..336 holds 240..300 and 310..336) and 288.
  CHECK(a.windows.size() + static_cast<std::size_t>(a.windows_dropped) == 11);
  CHECK(a.windows_dropped == 2);
  for (const auto& w : a.windows) CHECK(angle_error(w.estimate.band.dir_from_deg, 300.0) < 3.0);
  // A window shorter than two segments is a config error naming the key.
  REQUIRE_THROWS_WITH(spectral_binder().read(params::with_defaults(spectral_section(), {{"window_s", 80}})),
                      Catch::Contains("/spectral/window_s"));
}

TEST_CASE("max_gap_s: by default relative to the sample rate, one dropped sample bridged at 1.28 Hz, 1 s at 40 Hz", "[spectral]") {
  const auto c = config(Mode::Buoy);
  const auto sea = narrow_sea(0.2, 300.0, 1.0, 2);
  // A Datawell's 1.28 Hz: 2.5 intervals = 2.5 / 1.28 = 1.953 s.
  auto slow = test::buoy_rows(sea, 1.28, 600.0);
  slow.erase(slow.begin() + 300);  // one dropped sample: a step of 2 / 1.28 = 1.5625 s
  Record one = build_record(test::kBuoyColumns, slow, c);
  CHECK(one.max_gap_s == Approx(1.953125));
  CHECK(one.pieces.size() == 1);
  slow.erase(slow.begin() + 300);  // two in a row: 3 / 1.28 = 2.34 s, broken
  CHECK(build_record(test::kBuoyColumns, slow, c).pieces.size() == 2);
  // Given, the key is used as it is: 1 s breaks at the single dropped sample.
  auto given = spectral_binder().read(params::with_defaults(spectral_section(), {{"max_gap_s", 1.0}}));
  auto single = test::buoy_rows(sea, 1.28, 600.0);
  single.erase(single.begin() + 300);
  CHECK(build_record(test::kBuoyColumns, single, given).pieces.size() == 2);
  // 40 Hz: 2.5 intervals is 0.0625 s, so the floor of 1 s holds, as before the relative default.
  auto fast = test::buoy_rows(sea, 40.0, 120.0);
  fast.erase(fast.begin() + 2001, fast.begin() + 2039);  // a step of 39 / 40 = 0.975 s: bridged
  Record bridged = build_record(test::kBuoyColumns, fast, c);
  CHECK(bridged.max_gap_s == Approx(1.0));
  CHECK(bridged.pieces.size() == 1);
  fast.erase(fast.begin() + 2001, fast.begin() + 2004);  // 42 / 40 = 1.05 s: broken
  CHECK(build_record(test::kBuoyColumns, fast, c).pieces.size() == 2);
  REQUIRE_THROWS_WITH(spectral_binder().read_checked({{"max_gap_s", 0.0}}, "spectral config"),
                      Catch::Contains("/spectral/max_gap_s"));
}

TEST_CASE("Doppler: encounter frequency, its inversion and the turning point", "[spectral]") {
  // a = U cos mu = 1.5 m/s following: f* = g / (4 pi a) = 9.80665 / 18.8496 = 0.52026 Hz, where
  // the encounter frequency peaks at g / (8 pi a) = 0.26013 Hz.
  CHECK(turning_wave_hz(1.5) == Approx(0.520258).epsilon(1e-5));
  CHECK(encounter_hz(0.520258, 1.5) == Approx(0.260129).epsilon(1e-5));
  // Tp 4 s (0.25 Hz) following at 1.5 m/s: w_e = 1.5708 - 1.5708^2 1.5 / 9.80665 = 1.19339 rad/s.
  CHECK(encounter_hz(0.25, 1.5) == Approx(1.19339 / (2 * kPi)).epsilon(1e-5));
  CHECK(*wave_hz(encounter_hz(0.25, 1.5), 1.5) == Approx(0.25).epsilon(1e-9));
  CHECK(*wave_hz(encounter_hz(0.25, -1.5), -1.5) == Approx(0.25).epsilon(1e-9));
  CHECK_FALSE(wave_hz(0.27, 1.5).has_value());
  // Waves slower than the vessel (f > 2 f*) have a negative encounter frequency.
  CHECK(encounter_hz(1.1, 1.5) < 0.0);
  CHECK(std::isinf(turning_wave_hz(-1.0)));
}

TEST_CASE("vessel.rel_dir_deg is docs/design.md §3's rel = yaw - dir: waves from port positive", "[spectral]") {
  // By hand: heading 30, waves from 0 (north, 30 deg to port of the bow): rel = 30 - 0 = +30.
  // Heading 0, waves from 90 (east, on the starboard beam): rel = 0 - 90 = -90.
  // Heading 300, waves from 250: rel = 50. Heading 10, waves from 200: rel = -190 -> 170.
  auto c = config(Mode::Vessel);
  c.segment_s = 64.0;
  struct Case {
    double heading, from, rel;
  };
  for (const Case& k : {Case{30, 0, 30}, Case{0, 90, -90}, Case{300, 250, 50}, Case{10, 200, 170}}) {
    CAPTURE(k.heading, k.from);
    const Estimate e = whole(test::kVesselColumns, test::vessel_rows(narrow_sea(0.2, k.from, 1.0, 21), k.heading, 2.0, 600.0), c);
    CHECK(angle_error(e.rel_dir_deg, k.rel) < 1.0);
  }
}

TEST_CASE("the headline follows the energy, not the highest peak, and never an incoherent band", "[spectral]") {
  // A narrow swell (20 components in 0.068 to 0.072 Hz, Hs 0.6 m, from 250) under a broad wind
  // sea (Gaussian around 0.28 Hz, width 0.07 Hz, Hs 1.0 m, from 20). With 64 s segments the swell
  // sits in about one bin 0.0156 Hz wide: its peak density is about 0.0225 / 0.0156 = 1.4 m^2/Hz
  // against 0.0625 / (0.07 sqrt(pi)) = 0.50 m^2/Hz for the wind sea, but it holds only
  // 0.6^2 / (0.6^2 + 1.0^2) = 0.26 of the energy: the wind sea leads.
  SplitMix rng{41};
  std::vector<Component> sea;
  for (int i = 0; i < 20; ++i) sea.push_back({0.068 + 0.004 * (i + rng.uniform()) / 20, 250.0, 0.15 * std::sqrt(2.0 / 20), 2 * kPi * rng.uniform()});
  const auto wind = test::cos2s_sea(0.12, 0.45, [](double f) { return std::exp(-std::pow((f - 0.28) / 0.07, 2)); }, 1.0, 200.0, 20.0, 400, 43);
  double variance = 0.0;
  for (const auto& c : wind) variance += 0.5 * c.amplitude_m * c.amplitude_m;
  for (auto c : wind) sea.push_back({c.f_hz, c.from_deg, c.amplitude_m * 0.25 / std::sqrt(variance), c.phase_rad});
  auto rows = test::buoy_rows(sea, 2.0, 1800.0);
  const Estimate e = whole(test::kBuoyColumns, rows, config(Mode::Buoy));
  REQUIRE(e.bands.size() == 2);
  CHECK(e.bands[0].energy_fraction == Approx(0.26).margin(0.04));
  CHECK_FALSE(e.bands[0].leads);
  CHECK(e.bands[1].leads);
  CHECK(angle_error(e.band.dir_from_deg, 20.0) < 2.0);
  CHECK(angle_error(e.band.dir_peak_deg, 20.0) < 2.0);
  CHECK(e.tp_s == Approx(1.0 / 0.28).margin(0.3));
  CHECK(e.flags.empty());

  // Add 1.2 m of incoherent motion at 0.60 to 0.64 Hz: a vertical and two horizontal series with
  // independent phases (coherence near zero). It holds the most energy, 1.2^2 / (1.2^2 + 0.6^2 +
  // 1.0^2) = 0.51, yet a band below spectral.bands.min_confidence never leads.
  // (200 components: about 50 per bin, whose cross-spectra add with random phases, coherence ~ 1 / 50).
  for (int i = 0; i < 200; ++i) {
    const double f = 0.60 + 0.04 * (i + rng.uniform()) / 200, a = 0.3 * std::sqrt(2.0 / 200);
    const double pz = 2 * kPi * rng.uniform(), pn = 2 * kPi * rng.uniform(), pe = 2 * kPi * rng.uniform();
    for (auto& r : rows) {
      r[1] += a * std::cos(2 * kPi * f * r[0] + pz);
      r[2] += a * std::cos(2 * kPi * f * r[0] + pn);
      r[3] += a * std::cos(2 * kPi * f * r[0] + pe);
    }
  }
  const Estimate noisy = whole(test::kBuoyColumns, rows, config(Mode::Buoy));
  REQUIRE(noisy.bands.size() == 3);
  double best_energy = 0.0;
  std::size_t most_energetic = 0;
  for (std::size_t i = 0; i < noisy.bands.size(); ++i)
    if (noisy.bands[i].energy_fraction > best_energy) best_energy = noisy.bands[most_energetic = i].energy_fraction;
  CHECK(noisy.bands[most_energetic].confidence < 0.25);
  CHECK_FALSE(noisy.bands[most_energetic].leads);
  CHECK(angle_error(noisy.band.dir_from_deg, 20.0) < 2.0);
  CHECK(noisy.band.confidence > 0.9);
}
