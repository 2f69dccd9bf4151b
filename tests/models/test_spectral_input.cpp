// The MLP's spectral input (models/spectral_input.hpp): it reads the window's columns as vessel
// mode does (heave_motion positive down, across = -roll), undoing the windows'
// standardization, so a wave train from 30 deg to starboard gives the hand-computed first-order
// direction (rel = -30 deg); a window without heave is refused by name; a checkpoint keeps the
// description and gives the same outputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/models/registry.hpp"
#include "wavedir/models/spectral_input.hpp"

using namespace wavedir;
using namespace wavedir::models;

namespace {

constexpr double kPi = 3.14159265358979323846;

// 60 s at 5 Hz of [speed, heave_motion, pitch_sine, roll_sine], standardized with `mean`, `std`:
// a 0.5 m wave train at 0.2 Hz from theta (clockwise from the bow), wave number 0.16 rad/m.
std::vector<double> window_of_wave(double theta_deg, const std::vector<double>& mean, const std::vector<double>& std_) {
  std::vector<double> x;
  const double th = theta_deg * kPi / 180.0, a = 0.5, k = 0.16;
  for (int i = 0; i < 299; ++i) {
    const double w = 2.0 * kPi * 0.2 * i / 5.0;
    const double z = a * std::cos(w), along = -a * k * std::cos(th) * std::sin(w), across = -a * k * std::sin(th) * std::sin(w);
    const double raw[4] = {1.2, -z, along, -across};
    for (int f = 0; f < 4; ++f) x.push_back((raw[f] - mean[std::size_t(f)]) / std_[std::size_t(f)]);
  }
  return x;
}

const std::vector<std::string> kNames = {"speed", "heave_motion", "pitch_sine", "roll_sine"};

}  // namespace

TEST_CASE("the spectral input reads a standardized window as vessel mode does", "[models][spectral]") {
  const std::vector<double> mean = {1.0, 0.01, -0.002, 0.003}, std_ = {0.5, 0.3, 0.05, 0.08};
  SpectralInput<double> input(spectral_window_description(kNames, mean, std_, 5.0), default_spectral_bands_hz(), 4, 299);
  REQUIRE(input.size() == 55);
  const auto x = window_of_wave(30.0, mean, std_);
  std::vector<double> out(55);
  input.compute(x.data(), 1, out.data());
  // Waves from 30 deg to starboard: the first-order direction (cos, sin) of +30 deg, so rel =
  // yaw - dir = -30 deg (docs/design.md §3: +90 is waves from port).
  CHECK(out[53] == Approx(std::cos(kPi / 6)).margin(1e-6));
  CHECK(out[54] == Approx(std::sin(kPi / 6)).margin(1e-6));
  CHECK(out[52] == Approx(1.2).margin(1e-12));  // the mean speed, in m/s again
  // Waves from port.
  const auto port = window_of_wave(-90.0, mean, std_);
  input.compute(port.data(), 1, out.data());
  CHECK(out[54] == Approx(-1.0).margin(1e-6));
}

TEST_CASE("a spectral input without heave is refused naming the feature and window.features", "[models][spectral]") {
  const std::vector<std::string> names = {"speed", "accel_z", "pitch_sine", "roll_sine"};
  nlohmann::json config = {{"type", "mlp"}, {"features", 4}, {"steps", 299}, {"input", "spectral"},
                           {"window", spectral_window_description(names, {}, {}, 5.0)}};
  CHECK_THROWS_WITH(make_model<float>(config), Catch::Contains("lack heave_motion") && Catch::Contains("window.features"));
  config["window"] = spectral_window_description(kNames, {}, {}, 5.0);
  config["steps"] = 49;  // 10 s: shorter than two periods of 0.07 Hz
  CHECK_THROWS_WITH(make_model<float>(config), Catch::Contains("train.model.bands_hz") && Catch::Contains("two periods"));
}

TEST_CASE("a spectral MLP checkpoint keeps its window description and outputs", "[models][spectral][checkpoint]") {
  test::TempDir dir;
  const std::vector<double> mean = {1.0, 0.01, -0.002, 0.003}, std_ = {0.5, 0.3, 0.05, 0.08};
  const nlohmann::json config = {{"type", "mlp"}, {"features", 4}, {"steps", 299}, {"units", {8}}, {"input", "spectral"},
                                 {"window", spectral_window_description(kNames, mean, std_, 5.0)}};
  auto m = make_model<float>(config, 7);
  const auto xd = window_of_wave(45.0, mean, std_);
  const std::vector<float> x(xd.begin(), xd.end());
  const float* out = m->forward(x.data(), 1);
  const std::vector<float> before(out, out + 2);
  save_checkpoint(*m, dir.file("spectral.safetensors"));
  auto loaded = load_checkpoint(dir.file("spectral.safetensors"));
  CHECK(loaded.model->config() == m->config());
  const float* again = loaded.model->forward(x.data(), 1);
  CHECK(again[0] == before[0]);
  CHECK(again[1] == before[1]);
}
