// train::Predictor's position of each estimate, for the track figure: the logged fix and its
// offset from the first one, or the velocity dead-reckoned over the accepted rows, by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "stream_fixture.hpp"
#include "wavedir/train/predictor.hpp"

using namespace wavedir;
using test::stream_log_row;

namespace {

constexpr int kN = 10;
constexpr double kDt = 1.0 / test::kStreamRateHz;

train::Predictor predictor(const std::vector<std::string>& columns) {
  return train::Predictor(test::stream_checkpoint({{"type", "lstm"}}, kN, 7), columns, "test.safetensors");
}

}  // namespace

TEST_CASE("predictor: without a fix the position is the trapezoid integral of the velocity", "[predict]") {
  auto p = predictor(test::stream_log_columns());
  CHECK(p.position_columns() == std::vector<std::string>{"north_m", "east_m"});
  const double c = std::cos(0.4), s = std::sin(0.4);  // heading 0.4 rad: north_vel = v c, east_vel = v s
  std::vector<const train::Estimate*> at(40, nullptr);
  std::vector<train::Estimate> kept(40);
  for (int i = 0; i < 40; ++i) {
    // 2 s at 1 m/s, then 2 s at 2 m/s with a spike (a dropped row) at row 25.
    auto row = stream_log_row(i * kDt, 0.4, i < 20 ? 1.0 : 2.0);
    if (i == 25) row[6] += 1.0;  // gyro_z
    if (const auto* e = p.push(row.data())) {
      kept[static_cast<std::size_t>(i)] = *e;
      at[static_cast<std::size_t>(i)] = &kept[static_cast<std::size_t>(i)];
    }
  }
  CHECK(p.dropped().at("spike") == 1);
  // Row 9, the first estimate: 9 steps of 0.1 s at 1 m/s from row 0.
  REQUIRE(at[9]);
  CHECK(at[9]->north_m == Approx(0.9 * c));
  CHECK(at[9]->east_m == Approx(0.9 * s));
  CHECK(0.9 * c == Approx(0.8289548946));
  CHECK(std::isnan(at[9]->lat));
  CHECK(std::isnan(at[9]->lon));
  // Row 39: 19 steps at 1 m/s, the step 19-20 at (1 + 2) / 2 m/s, 19 steps at 2 m/s; the
  // dropped row 25 is crossed in a straight line (0.2 s at 2 m/s), which is the same here.
  REQUIRE_FALSE(at[25]);
  REQUIRE(at[39]);
  CHECK(at[39]->north_m == Approx((1.9 + 0.15 + 3.8) * c));
  CHECK(at[39]->east_m == Approx((1.9 + 0.15 + 3.8) * s));
  CHECK((1.9 + 0.15 + 3.8) * c == Approx(5.3882068149));
  // A 2 s gap restarts the window but not the track: 2.1 s at 2 m/s across it, then the
  // first estimate n - 1 rows later.
  double t = 39 * kDt + 2.1;
  const train::Estimate* e = nullptr;
  for (int i = 0; i < kN; ++i, t += kDt) e = p.push(stream_log_row(t, 0.4, 2.0).data());
  REQUIRE(e);
  CHECK(e->time == Approx(6.9));
  CHECK(e->north_m == Approx(11.85 * c));
  CHECK(e->east_m == Approx(11.85 * s));
  CHECK(11.85 * s == Approx(4.6146073564));
}

TEST_CASE("predictor: with a fix the position is the logged lat, lon and metres from the first fix", "[predict]") {
  auto columns = test::stream_log_columns();
  columns.push_back("lat");
  columns.push_back("lon");
  auto p = predictor(columns);
  CHECK(p.position_columns() == std::vector<std::string>{"lat", "lon"});
  const train::Estimate* e = nullptr;
  for (int i = 0; i < kN; ++i) {
    auto row = stream_log_row(i * kDt, 0.4, 1.0);
    row.push_back(45.0 + 1e-5 * i);
    row.push_back(10.0 + 2e-5 * i);
    e = p.push(row.data());
  }
  REQUIRE(e);
  CHECK(e->lat == Approx(45.00009).epsilon(1e-12));
  CHECK(e->lon == Approx(10.00018).epsilon(1e-12));
  // 9e-5 deg of latitude and 1.8e-4 deg of longitude at 45 N, on the mean earth radius
  // 6371008.8 m: 111195.08 m per degree north, cos(45 deg) of that east.
  CHECK(e->north_m == Approx(10.0075572210).epsilon(1e-9));
  CHECK(e->east_m == Approx(14.1528231482).epsilon(1e-9));
  // Only one of lat and lon is no fix: the track is dead-reckoned.
  columns.pop_back();
  CHECK(predictor(columns).position_columns() == std::vector<std::string>{"north_m", "east_m"});
}
