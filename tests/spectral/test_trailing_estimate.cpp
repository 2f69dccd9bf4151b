// The trailing spectral estimate of a stream (spectral/trailing_estimate.hpp): rows pushed one at
// a time give the windows analyse() gives over a log of the same rows, each as soon as the
// stream reaches its end and not before, from the rows of one window at most.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "synthetic.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/spectral/analysis.hpp"
#include "wavedir/spectral/record.hpp"
#include "wavedir/spectral/spectral_params.hpp"
#include "wavedir/spectral/trailing_estimate.hpp"

using namespace wavedir;
using namespace wavedir::spectral;

namespace {

constexpr double kRate = 10.0;

SpectralConfig windowed_vessel() {
  return spectral_binder().read_checked(nlohmann::json{{"mode", "vessel"}, {"window_s", 60.0}, {"step_s", 5.0}}, "test");
}

// Two legs of 200 s at 1 m/s in a sea of three trains from 300 deg, 10 Hz.
std::vector<std::vector<double>> two_legs() {
  const std::vector<test::Component> sea = {{0.20, 290.0, 0.20, 0.3}, {0.25, 300.0, 0.25, 1.1}, {0.31, 310.0, 0.12, 2.0}};
  return test::vessel_leg_rows(sea, {{30.0, 200.0}, {120.0, 200.0}}, kRate, 1.0);
}

struct Streamed {
  std::vector<WindowEstimate> windows;
  std::vector<double> at_time;  // the time of the row that returned each window
  std::size_t most_rows_held = 0;
};

// The rows through a TrailingEstimate, stretch = the leg (a row every 200 s starts the next);
// rows in [skip_from, skip_to) are pushed as unusable.
Streamed stream(const std::vector<std::vector<double>>& rows, long skip_from = -1, long skip_to = -1) {
  TrailingEstimate trailing(test::kVesselColumns, windowed_vessel(), "stream");
  Streamed out;
  for (long i = 0; i < static_cast<long>(rows.size()); ++i) {
    const auto& r = rows[static_cast<std::size_t>(i)];
    const long stretch = (i >= skip_from && i < skip_to) ? -1 : static_cast<long>(r[0] >= 200.0 - 1e-9);
    for (const auto& w : trailing.push(r.data(), stretch)) {
      out.windows.push_back(w);
      out.at_time.push_back(r[0]);
    }
    out.most_rows_held = std::max(out.most_rows_held, trailing.rows_held());
  }
  return out;
}

// The same rows as a log with a piece column (the leg), rows in [skip_from, skip_to) left out.
Analysis batch(const std::vector<std::vector<double>>& rows, long skip_from = -1, long skip_to = -1) {
  auto columns = test::kVesselColumns;
  columns.push_back("piece");
  std::vector<std::vector<double>> log;
  for (long i = 0; i < static_cast<long>(rows.size()); ++i) {
    if (i >= skip_from && i < skip_to) continue;
    auto r = rows[static_cast<std::size_t>(i)];
    r.push_back(r[0] >= 200.0 - 1e-9 ? 1.0 : 0.0);
    log.push_back(r);
  }
  const auto config = windowed_vessel();
  return analyse(build_record(columns, log, config), config);
}

void require_same_windows(const Streamed& s, const Analysis& a) {
  REQUIRE(s.windows.size() == a.windows.size());
  REQUIRE(!a.windows.empty());
  for (std::size_t k = 0; k < a.windows.size(); ++k) {
    const auto& x = s.windows[k].estimate;
    const auto& y = a.windows[k].estimate;
    CHECK(s.windows[k].start_s == Approx(a.windows[k].start_s).margin(1e-9));
    CHECK(x.band.dir_from_deg == Approx(y.band.dir_from_deg).margin(1e-6));
    CHECK(x.band.spread_deg == Approx(y.band.spread_deg).margin(1e-6));
    CHECK(x.segments == y.segments);
    CHECK(x.flag_text() == y.flag_text());
  }
}

}  // namespace

TEST_CASE("trailing windows of a stream are analyse windows of the same rows", "[spectral]") {
  const auto rows = two_legs();
  const auto s = stream(rows);
  const auto a = batch(rows);
  require_same_windows(s, a);
  // Rows 0 ... 399.9 s, windows of 60 s every 5 s: starts 0 ... 335 (68), each estimated or
  // dropped for fewer than two segments (16 s, 50 % overlap) beside the turn.
  CHECK(a.windows.size() + static_cast<std::size_t>(a.windows_dropped) == 68);
  // The waves come from about 300 deg.
  CHECK(std::abs(wrap180(a.windows.front().estimate.band.dir_from_deg - 300.0)) < 10.0);
}

TEST_CASE("unusable rows of a stream are the rows a log leaves out", "[spectral]") {
  const auto rows = two_legs();
  // 12 s not used in the first leg (a reset, an unsteady stretch): the windows over it lose them.
  require_same_windows(stream(rows, 1000, 1120), batch(rows, 1000, 1120));
}

TEST_CASE("a trailing window is returned once the stream reaches its end and holds at most one window of rows", "[spectral]") {
  const auto s = stream(two_legs());
  REQUIRE(!s.windows.empty());
  for (std::size_t k = 0; k < s.windows.size(); ++k) {
    const double end = s.windows[k].start_s + 60.0;
    CHECK(end <= s.at_time[k] + 0.5 / kRate + 1e-9);  // nothing after the row it came with
    CHECK(s.at_time[k] < end + 1.0 / kRate);          // and at the first row that reaches it
  }
  // The rows of one window (60 s at 10 Hz) and the one kept before it.
  CHECK(s.most_rows_held <= 602);
}

TEST_CASE("a trailing estimate names the column a stream lacks", "[spectral]") {
  std::vector<std::string> columns = test::kVesselColumns;
  columns.erase(std::find(columns.begin(), columns.end(), "pitch"));
  try {
    TrailingEstimate trailing(columns, windowed_vessel(), "log.csv");
    FAIL("no error");
  } catch (const DataError& e) {
    CHECK_THAT(e.what(), Catch::Contains("log.csv") && Catch::Contains("'pitch'"));
  }
}
