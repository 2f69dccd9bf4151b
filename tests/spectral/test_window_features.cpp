// The spectral features of a window (spectral/window_features.hpp) against values computed by
// hand for one wave train of known direction, and the refusals of bands a window cannot resolve.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "wavedir/core/error.hpp"
#include "wavedir/spectral/window_features.hpp"

using wavedir::spectral::WindowFeatures;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::vector<double> kBands = {0.07, 0.1, 0.13, 0.16, 0.2, 0.25, 0.3, 0.36, 0.44, 0.55, 0.7};

// One wave train of amplitude a at f Hz coming from theta (clockwise from the bow): z = a
// cos(w t) and, as the surface at the hull's origin slopes for waves travelling towards theta +
// 180 deg, along = -a k cos(theta) sin(w t), across = -a k sin(theta) sin(w t).
struct Train {
  std::vector<double> z, along, across;
};
Train wave_train(double a, double f, double theta_deg, double k, int samples, double rate) {
  Train t;
  const double th = theta_deg * kPi / 180.0;
  for (int i = 0; i < samples; ++i) {
    const double w = 2.0 * kPi * f * i / rate;
    t.z.push_back(a * std::cos(w));
    t.along.push_back(-a * k * std::cos(th) * std::sin(w));
    t.across.push_back(-a * k * std::sin(th) * std::sin(w));
  }
  return t;
}

}  // namespace

TEST_CASE("a wave train from 30 deg to starboard gives the hand-computed band features", "[spectral][features]") {
  // 60 s at 5 Hz: bins every 1/60 Hz; 0.2 Hz is bin 12, in the band [0.2, 0.25) (band 4), with
  // bins 12 and 13; bin 11 (0.1833 Hz) is in band 3. A periodic Hann window puts a quarter of a
  // bin-centred sinusoid's power into each neighbour: shares 1.25 / 1.5 and 0.25 / 1.5.
  WindowFeatures features(kBands, 5.0, 300, "bands", "window");
  REQUIRE(features.size() == 55);
  const Train t = wave_train(0.5, 0.2, 30.0, 0.16, 300, 5.0);
  std::vector<double> out(55);
  features.compute(t.z.data(), t.along.data(), t.across.data(), 1.5, out.data());
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  CHECK(out[5 * 4 + 0] == Approx(1.25 / 1.5).margin(1e-9));
  CHECK(out[5 * 3 + 0] == Approx(0.25 / 1.5).margin(1e-9));
  // One direction in every bin: a1 = cos, b1 = sin, a2 = cos 2 theta, b2 = sin 2 theta.
  for (int band : {3, 4}) {
    CHECK(out[std::size_t(5 * band + 1)] == Approx(c).margin(1e-9));
    CHECK(out[std::size_t(5 * band + 2)] == Approx(s).margin(1e-9));
    CHECK(out[std::size_t(5 * band + 3)] == Approx(0.5).margin(1e-9));
    CHECK(out[std::size_t(5 * band + 4)] == Approx(std::sqrt(3.0) / 2).margin(1e-9));
  }
  for (int band : {0, 1, 2, 5, 6, 7, 8, 9}) CHECK(std::abs(out[std::size_t(5 * band)]) < 1e-12);
  CHECK(out[50] == Approx(0.2).margin(1e-12));               // the peak bin
  CHECK(out[51] == Approx(std::log10(0.125)).margin(1e-9));  // variance a^2 / 2 = 0.125 m^2 (Parseval)
  CHECK(out[52] == 1.5);
  CHECK(out[53] == Approx(c).margin(1e-9));
  CHECK(out[54] == Approx(s).margin(1e-9));
  const auto names = features.names();
  CHECK(names[20] == "band4_energy_share");
  CHECK(names[54] == "first_order_sin");
}

TEST_CASE("waves from port give a negative b1, a flat window zeros", "[spectral][features]") {
  WindowFeatures features(kBands, 5.0, 300, "bands", "window");
  const Train t = wave_train(0.3, 0.3, -90.0, 0.36, 300, 5.0);
  std::vector<double> out(55);
  features.compute(t.z.data(), t.along.data(), t.across.data(), 0.0, out.data());
  CHECK(out[54] == Approx(-1.0).margin(1e-9));
  CHECK(std::abs(out[53]) < 1e-9);
  const std::vector<double> flat(300, 0.0);
  features.compute(flat.data(), flat.data(), flat.data(), 0.0, out.data());
  for (int k = 0; k < 55; ++k)
    if (k != 51) CHECK(out[std::size_t(k)] == 0.0);
  CHECK(out[51] == -12.0);
}

TEST_CASE("bands a window cannot resolve are refused by name", "[spectral][features]") {
  using Catch::Contains;
  // 10 s: shorter than two periods of 0.07 Hz (28.6 s).
  CHECK_THROWS_WITH(WindowFeatures(kBands, 5.0, 50, "train.model.bands_hz", "window.duration_s"),
                    Contains("train.model.bands_hz") && Contains("window.duration_s") && Contains("two periods"));
  // 30 s: bins every 1/30 Hz, none in [0.07, 0.1) below 0.1.
  CHECK_THROWS_WITH(WindowFeatures({0.07, 0.09, 0.2}, 5.0, 150, "train.model.bands_hz", "w"),
                    Contains("[0.07, 0.09) Hz holds no frequency"));
  CHECK_THROWS_WITH(WindowFeatures({0.1, 3.0}, 5.0, 300, "k", "w"), Contains("Nyquist"));
  CHECK_THROWS_WITH(WindowFeatures({0.2, 0.1}, 5.0, 300, "k", "w"), Contains("ascending"));
  CHECK_THROWS_AS(WindowFeatures({0.2}, 5.0, 300, "k", "w"), wavedir::ConfigError);
}
