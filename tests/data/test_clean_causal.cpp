// data::CausalCleaner: clean's rules on trailing rows, judged row by row, by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "wavedir/data/clean_causal.hpp"

using namespace wavedir::data;

namespace {

const std::vector<std::string> kColumns = {"time", "north_vel", "east_vel", "mag_x", "w_quat", "x_quat", "y_quat", "z_quat"};

int require(const std::string& name) {
  for (std::size_t c = 0; c < kColumns.size(); ++c)
    if (kColumns[c] == name) return static_cast<int>(c);
  throw std::runtime_error("no column " + name);
}

CleanConfig spike_config() {
  CleanConfig c;
  c.spike.channels = {"mag_x"};
  c.spike.half_window = 2;  // the reference: the previous 4 non-spike rows
  c.spike.threshold = 8.0;
  c.spike.min_scale = 1e-3;
  c.bounds["mag_x"] = {-10.0, 10.0};
  return c;
}

std::vector<double> row(double t, double mag, double vn = 1.0, double w = 1.0) { return {t, vn, 0.0, mag, w, 0.0, 0.0, 0.0}; }

}  // namespace

TEST_CASE("causal cleaner: an isolated spike is dropped, a second one in a row is a new level", "[clean][causal]") {
  CausalCleaner cleaner(spike_config(), kColumns, require);
  const double mags[] = {0.10, 0.11, 0.10, 0.11};
  double t = 0.0;
  for (double m : mags) {
    CHECK(cleaner.judge(row(t, m).data()).verdict == CleanVerdict::Accepted);
    t += 0.125;
  }
  // Reference 0.10, 0.11, 0.10, 0.11: median 0.105, MAD 0.005, scale max(1.4826 * 0.005,
  // 1e-3, range 0.01) = 0.01; |5 - 0.105| > 8 * 0.01.
  const auto spike = cleaner.judge(row(t, 5.0).data());
  CHECK(spike.verdict == CleanVerdict::Spike);
  CHECK(spike.step_s == 0.125);
  t += 0.125;
  // The spike stayed out of the reference: |0.104 - 0.105| <= 0.08.
  CHECK(cleaner.judge(row(t, 0.104).data()).verdict == CleanVerdict::Accepted);
  t += 0.125;
  CHECK(cleaner.judge(row(t, 5.0).data()).verdict == CleanVerdict::Spike);
  t += 0.125;
  CHECK(cleaner.judge(row(t, 5.0).data()).verdict == CleanVerdict::Accepted);  // the signal moved on
}

TEST_CASE("causal cleaner: the per-row checks in clean's order, and the time step", "[clean][causal]") {
  CausalCleaner cleaner(spike_config(), kColumns, require);
  const auto first = cleaner.judge(row(1.0, 0.1).data());
  CHECK(first.verdict == CleanVerdict::Accepted);
  CHECK(first.step_s == std::numeric_limits<double>::infinity());
  const auto nan = cleaner.judge(row(1.125, std::nan("")).data());
  CHECK(nan.verdict == CleanVerdict::NonFinite);
  CHECK(std::isnan(nan.step_s));
  CHECK(cleaner.judge(row(1.125, 20.0).data()).verdict == CleanVerdict::OutOfBounds);
  CHECK(cleaner.judge(row(1.0, 0.1).data()).verdict == CleanVerdict::TimeOrder);
  // Dropped rows do not move the time: the step is from the last row in time.
  CHECK(cleaner.judge(row(1.25, 0.1).data()).step_s == 0.25);
}

TEST_CASE("causal cleaner: stationary once the trailing average stays slow for the minimum duration", "[clean][causal]") {
  CleanConfig c;
  c.stationary.speed_mps = 0.2;
  c.stationary.window_s = 1.0;
  c.stationary.min_duration_s = 2.0;
  CausalCleaner cleaner(c, kColumns, require);
  // At rest from t = 0 (8 Hz): slow from the first row, stationary from t = 2.
  for (int i = 0; i < 16; ++i) CHECK(cleaner.judge(row(i / 8.0, 0.1, 0.0).data()).verdict == CleanVerdict::Accepted);
  CHECK(cleaner.judge(row(2.0, 0.1, 0.0).data()).verdict == CleanVerdict::Stationary);
  CHECK(cleaner.slow_since() == 0.0);
  // Moving at 1 m/s again: the average over (t - 1, t] holds 8 rows; one moving row gives
  // 0.125 m/s (still slow), two give 0.25 m/s.
  CHECK(cleaner.judge(row(2.125, 0.1, 1.0).data()).verdict == CleanVerdict::Stationary);
  CHECK(cleaner.judge(row(2.25, 0.1, 1.0).data()).verdict == CleanVerdict::Accepted);
  CHECK(std::isnan(cleaner.slow_since()));
}

TEST_CASE("causal cleaner: the quaternion stays continuous over the accepted rows", "[clean][causal]") {
  CausalCleaner cleaner(CleanConfig{}, kColumns, require);
  REQUIRE(cleaner.has_quaternion());
  cleaner.judge(row(0.0, 0.1, 1.0, 0.6).data());
  CHECK(cleaner.quaternion()[0] == 0.6);
  // -q is q's rotation: negated to stay near the previous one.
  cleaner.judge(row(0.125, 0.1, 1.0, -0.6).data());
  CHECK(cleaner.quaternion()[0] == 0.6);
}
