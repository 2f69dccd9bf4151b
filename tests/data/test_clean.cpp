#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/io/csv.hpp"

using namespace wavedir;
using namespace wavedir::data;

namespace {

// 480 rows at 8 Hz (dt = 0.125 s is exact in binary, so window edges are exact), with one
// fault of each kind at known rows:
//   rows 0..63 speed 0 (stationary start), later 1 m/s
//   row 100 accel_x NaN; row 150 accel_x 500 (out of bounds); a copy of row 200 right after it
//   (time_order, file line 203); row 300 accel_x + 50 (spike); +2 s gap before row 400.
std::string write_faulty_log(test::TempDir& dir) {
  const std::string path = dir.file("raw.csv");
  io::CsvWriter w(path, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel", "accel_x"});
  for (int i = 0; i < 480; ++i) {
    const double t = i / 8.0 + (i >= 400 ? 2.0 : 0.0);
    double ax = std::sin(M_PI * t);
    if (i == 100) ax = std::numeric_limits<double>::quiet_NaN();
    if (i == 150) ax = 500.0;
    if (i == 300) ax += 50.0;
    const double speed = i < 64 ? 0.0 : 1.0;
    const std::vector<double> row = {t, 0.1, -0.2, 1.0, speed, 0.0, ax};
    w.row(row);
    if (i == 200) w.row(row);
  }
  w.commit();
  return path;
}

CleanConfig test_config() {
  CleanConfig c = clean_binder().read(params::with_defaults(clean_section(), nlohmann::json::object()));
  c.stationary.speed_mps = 0.2;
  c.stationary.window_s = 3.0;
  c.stationary.min_duration_s = 5.0;
  return c;
}

}  // namespace

TEST_CASE("clean drops each fault under its reason", "[clean]") {
  test::TempDir dir;
  const auto raw = write_faulty_log(dir);
  const auto out = dir.file("clean.csv");
  const auto r = clean_log(raw, "", out, test_config());
  CHECK(r.rows_in == 481);
  CHECK(r.dropped.at("non_finite") == 1);
  CHECK(r.dropped.at("out_of_bounds") == 1);
  CHECK(r.dropped.at("time_order") == 1);
  REQUIRE(r.time_order_lines.size() == 1);
  CHECK(r.time_order_lines[0] == 203);  // header is line 1, row i is line i + 2, the copy follows row 200
  CHECK(r.dropped.at("spike") == 1);
  // Centred 3 s window = rows i-12..i+12 (25 rows); moving rows in it: i - 51 for i >= 52.
  // Mean speed (i - 51) / 25 < 0.2 for i <= 55: rows 0..55 are slow for 6.875 s >= 5 s.
  CHECK(r.dropped.at("stationary") == 56);
  CHECK(r.rows_out == 481 - 60);
  CHECK(r.pieces == 2);

  io::CsvReader in(out);
  const int piece = in.require_column("piece"), ys = in.require_column("yaw_sine"), yc = in.require_column("yaw_cosine");
  const int rs = in.require_column("roll_sine"), pc = in.require_column("pitch_cosine"), t = in.require_column("time");
  std::int64_t rows = 0;
  double first_t = -1;
  while (in.next()) {
    if (rows == 0) first_t = in.number(t);
    ++rows;
    CHECK(in.number(ys) == Approx(std::sin(1.0)));
    CHECK(in.number(yc) == Approx(std::cos(1.0)));
    CHECK(in.number(rs) == Approx(std::sin(0.1)));
    CHECK(in.number(pc) == Approx(std::cos(-0.2)));
    CHECK(in.number(piece) == (in.number(t) >= 52.0 ? 1.0 : 0.0));
  }
  CHECK(rows == r.rows_out);
  CHECK(first_t == 56 / 8.0);
}

TEST_CASE("clean keeps a slow period shorter than the minimum", "[clean]") {
  test::TempDir dir;
  const auto raw = write_faulty_log(dir);
  auto c = test_config();
  c.stationary.min_duration_s = 10.0;  // the 6.875 s slow start no longer counts
  const auto r = clean_log(raw, "", dir.file("clean.csv"), c);
  CHECK(r.dropped.at("stationary") == 0);
  CHECK(r.rows_out == 481 - 4);
}

TEST_CASE("clean: a missing column is an error naming the file, and nothing is written", "[clean]") {
  test::TempDir dir;
  const auto raw = dir.write("raw.csv", "time,roll,pitch,north_vel,east_vel\n0,0,0,1,0\n");
  const auto out = dir.file("clean.csv");
  try {
    clean_log(raw, "", out, test_config());
    FAIL("expected a DataError");
  } catch (const DataError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("raw.csv:1: missing column 'yaw'"));
  }
  CHECK(dir.entries() == std::vector<std::string>{"raw.csv"});
}

TEST_CASE("clean: a quaternion whose dot product with the previous row's is negative is negated",
          "[clean][conventions]") {
  // Level, yaw from 170 to 190 deg in 1 deg steps, written with w >= 0 as some sources do:
  // q = (cos(y/2), 0, 0, sin(y/2)) flips to (-cos, 0, 0, -sin) once y passes 180 deg.
  test::TempDir dir;
  const std::string raw = dir.file("raw.csv");
  io::CsvWriter w(raw, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel", "w_quat", "x_quat", "y_quat", "z_quat"});
  for (int i = 0; i <= 20; ++i) {
    const double y = (170.0 + i) * M_PI / 180.0;
    double qw = std::cos(y / 2), qz = std::sin(y / 2);
    if (qw < 0) qw = -qw, qz = -qz;
    w.row({i * 0.125, 0.0, 0.0, std::remainder(y, 2 * M_PI), 1.0, 0.0, qw, 0.0, 0.0, qz});
  }
  w.commit();
  const auto out = dir.file("clean.csv");
  CleanConfig c = test_config();
  c.spike.channels.clear();
  clean_log(raw, "", out, c);
  io::CsvReader r(out);
  const int cw = r.require_column("w_quat"), cz = r.require_column("z_quat");
  std::vector<double> qw, qz;
  while (r.next()) qw.push_back(r.number(cw)), qz.push_back(r.number(cz));
  REQUIRE(qw.size() == 21);
  // Row 0 (170 deg): (0.08716, 0, 0, 0.99619). Row 20 (190 deg) continued: (-0.08716, 0, 0, 0.99619).
  CHECK(qw[0] == Approx(0.08716).epsilon(1e-3));
  CHECK(qw[20] == Approx(-0.08716).epsilon(1e-3));
  CHECK(qz[20] == Approx(0.99619).epsilon(1e-4));
  for (std::size_t i = 1; i < qw.size(); ++i) CHECK(std::hypot(qw[i] - qw[i - 1], qz[i] - qz[i - 1]) < 0.02);
}

TEST_CASE("clean: columns no rule reads pass through verbatim, and re-formatted exactly in a flipped row",
          "[clean][conventions]") {
  // alt and lat are only passed through: written as they are in a row that goes out verbatim,
  // and re-formatted from their exact values in a row whose quaternion is negated (rows 11 on),
  // the unusual cells too ("+2.50" is 2.5, " 7" is 7, 1e-400 reads as 0, "inf" drops its row).
  test::TempDir dir;
  std::string text = "time,roll,pitch,yaw,north_vel,east_vel,w_quat,x_quat,y_quat,z_quat,alt,lat\n";
  const char* alt[] = {"1.50", "+2.50", " 7", "1e-400", "0.1"};
  for (int i = 0; i <= 20; ++i) {
    const double y = (170.0 + i) * M_PI / 180.0;
    double qw = std::cos(y / 2), qz = std::sin(y / 2);
    if (qw < 0) qw = -qw, qz = -qz;
    std::string row;
    for (double v : {i * 0.125, 0.0, 0.0, std::remainder(y, 2 * M_PI), 1.0, 0.0, qw, 0.0, 0.0, qz}) {
      io::append_number(row, v);
      row += ',';
    }
    text += row + alt[i % 5] + "," + (i == 13 ? "inf" : "48.40") + "\n";
  }
  const auto raw = dir.write("raw.csv", text);
  const auto out = dir.file("clean.csv");
  CleanConfig c = test_config();
  c.spike.channels.clear();
  const auto r = clean_log(raw, "", out, c);
  CHECK(r.dropped.at("non_finite") == 1);
  io::CsvReader in(out);
  const int a = in.require_column("alt"), l = in.require_column("lat"), t = in.require_column("time");
  int rows = 0;
  while (in.next()) {
    ++rows;
    const int i = static_cast<int>(std::lround(in.number(t) * 8));
    const bool flipped = i >= 11;  // from 181 deg on
    const char* expected_flipped[] = {"1.5", "2.5", "7", "0", "0.1"};
    CHECK(in.field(a) == (flipped ? expected_flipped[i % 5] : std::string(alt[i % 5]) == " 7" ? "7" : alt[i % 5]));
    CHECK(in.field(l) == (flipped ? "48.4" : "48.40"));
  }
  CHECK(rows == 20);
}

TEST_CASE("clean: a file with a header and no rows is an error naming it, and nothing is written", "[clean][bad-input]") {
  test::TempDir dir;
  // Before: exit 0 and an empty cleaned log, which segment and window then failed on.
  const auto raw = dir.write("raw.csv", "time,roll,pitch,yaw,north_vel,east_vel\n");
  CHECK_THROWS_WITH(clean_log(raw, "", dir.file("clean.csv"), test_config()), raw + ": no data rows: the file holds only its header");
  CHECK(dir.entries() == std::vector<std::string>{"raw.csv"});
}

TEST_CASE("clean: a log written backwards reports the positive span of its times", "[clean][bad-input]") {
  test::TempDir dir;
  const std::string path = dir.file("reversed.csv");
  {
    io::CsvWriter w(path, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel"});
    for (int i = 79; i >= 0; --i) w.row({i / 8.0, 0.0, 0.0, 0.0, 1.0, 0.0});  // 9.875 s down to 0
    w.commit();
  }
  auto c = test_config();
  c.min_kept_share = 0.0;  // it keeps one row of 80: below the default share, which is its own test
  const auto r = clean_log(path, "", dir.file("clean.csv"), c);
  CHECK(r.duration_in_s == 9.875);
  CHECK(r.dropped.at("time_order") == 79);  // every row after the first goes back in time
}

TEST_CASE("one bad timestamp is dropped as a spike, not every row after it", "[clean]") {
  // 480 rows at 8 Hz at 1 m/s; row 30 says t = 1e300 (or 1000 s: a jump far past the gap).
  for (const double bad : {1e300, 1000.0}) {
    INFO("bad time " << bad);
    test::TempDir dir;
    const std::string raw = dir.file("raw.csv");
    io::CsvWriter w(raw, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel", "accel_x"});
    for (int i = 0; i < 480; ++i) {
      const double t = i == 30 ? bad : i / 8.0;
      w.row(std::vector<double>{t, 0.1, -0.2, 1.0, 1.0, 0.0, std::sin(M_PI * i / 8.0)});
    }
    w.commit();
    const auto r = clean_log(raw, "", dir.file("clean.csv"), test_config());
    CHECK(r.rows_out == 479);
    CHECK(r.dropped.at("spike") == 1);
    CHECK(r.dropped.at("time_order") == 0);
    CHECK(r.pieces == 1);  // no gap at the outlier: the log runs on
  }
}

TEST_CASE("a clean that keeps nothing, or less than min_kept_share, fails naming the rule", "[clean]") {
  test::TempDir dir;
  const auto raw = write_faulty_log(dir);
  auto c = test_config();
  c.stationary.speed_mps = 10.0;  // every row is slow: all of it is stationary
  CHECK_THROWS_WITH(clean_log(raw, "", dir.file("clean.csv"), c),
                    Catch::Contains(raw + ": clean kept 0 of 481 rows (0.0 %); ") &&
                        Catch::Contains("were dropped as stationary") &&
                        Catch::Contains("--config configs/clean/moored.json") &&
                        Catch::Contains("--set clean.stationary.speed_mps=0"));
  CHECK_FALSE(test::file_exists(dir.file("clean.csv")));
  // The same log keeps 421 of 481 rows (87.5 %); a share above that is an error too.
  c = test_config();
  c.min_kept_share = 0.9;
  CHECK_THROWS_WITH(clean_log(raw, "", dir.file("clean.csv"), c), Catch::Contains("less than clean.min_kept_share"));
  c.min_kept_share = 0.0;
  CHECK(clean_log(raw, "", dir.file("clean.csv"), c).rows_out > 0);
}

TEST_CASE("clean: rows the INS flags heave-invalid are dropped by default, a null bound keeps them", "[clean]") {
  test::TempDir dir;
  const std::string raw = dir.file("raw.csv");
  {
    io::CsvWriter w(raw, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel", "heave_valid"});
    // 200 rows at 8 Hz at 1 m/s; rows 100..119 heave-invalid.
    for (int i = 0; i < 200; ++i) w.row(std::vector<double>{i / 8.0, 0.0, 0.0, 1.0, 1.0, 0.0, i >= 100 && i < 120 ? 0.0 : 1.0});
    w.commit();
  }
  const auto r = clean_log(raw, "", dir.file("clean.csv"), test_config());
  CHECK(r.dropped.at("out_of_bounds") == 20);
  CHECK(r.rows_out == 180);
  const CleanConfig keep = clean_binder().read(
      params::with_defaults(clean_section(), nlohmann::json{{"bounds", {{"heave_valid", nullptr}}}}));
  const auto k = clean_log(raw, "", dir.file("kept.csv"), keep);
  CHECK(k.dropped.at("out_of_bounds") == 0);
  CHECK(k.rows_out == 200);
}
