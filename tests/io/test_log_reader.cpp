#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/io/format.hpp"
#include "wavedir/io/log_reader.hpp"

using Catch::Detail::Approx;
using wavedir::ConfigError;
using wavedir::DataError;
using wavedir::deg_to_rad;
using wavedir::test::TempDir;

namespace {

const std::string kSourceDir = WAVEDIR_SOURCE_DIR;

std::vector<std::vector<double>> read_rows(wavedir::io::LogReader& reader, std::vector<std::int64_t>* lines = nullptr) {
  std::vector<std::vector<double>> rows;
  std::vector<double> row;
  while (reader.next(row)) {
    rows.push_back(row);
    if (lines) lines->push_back(reader.line());
  }
  return rows;
}

double cell(const wavedir::io::LogReader& reader, const std::vector<double>& row, const std::string& name) {
  const auto& columns = reader.columns();
  const auto found = std::find(columns.begin(), columns.end(), name);
  REQUIRE(found != columns.end());
  return row[static_cast<std::size_t>(found - columns.begin())];
}

// Angles compared on the circle, so that pi and -pi agree.
bool same_angle(double a, double b) { return std::abs(wavedir::wrap_pi(a - b)) < 1e-9; }

}  // namespace

TEST_CASE("open_log without a format reads a canonical CSV column for column", "[io][log]") {
  TempDir dir;
  const auto path = dir.write("raw.csv", "time,yaw,accel_z\n0,0.5,-9.81\n0.025,0.6,-9.8\n");
  const auto reader = wavedir::io::open_log(path);
  CHECK(reader->columns() == std::vector<std::string>{"time", "yaw", "accel_z"});
  CHECK(reader->rate_hz() == 0.0);
  std::vector<std::int64_t> lines;
  const auto rows = read_rows(*reader, &lines);
  CHECK(rows == std::vector<std::vector<double>>{{0, 0.5, -9.81}, {0.025, 0.6, -9.8}});
  CHECK(lines == std::vector<std::int64_t>{2, 3});

  const auto no_time = dir.write("bad.csv", "tme,yaw\n0,1\n");
  CHECK_THROWS_WITH(wavedir::io::open_log(no_time), no_time + ":1: missing column 'time' (did you mean 'tme'?)");
}

TEST_CASE("ENU input as sbg_driver's use_enu writes it is converted back to NED", "[io][log][frame]") {
  // NED truth, row 1: roll 5, pitch 10, yaw 30 deg; velocity N 1, E 2, D 0.5; accel (0.1, 0.2,
  // -9.81); gyro (0.01, 0.02, 0.03); mag (0.2, 0.1, 0.4); quaternion (0.9, 0.1, 0.2, 0.3).
  // sbg_driver's ENU: Euler (5, -10, 90 - 30 = 60); velocity (east 2, north 1, up -0.5); body
  // (x, -y, -z); quaternion (w, x, -y, -z), here stored x, y, z, w. Row 2: yaw -120 deg NED
  // appears as 90 + 120 = 210 deg ENU.
  TempDir dir;
  const auto log = dir.write("enu.txt",
                             "exported by a ROS bag tool\n"
                             "t_ms;r;p;y;ve;vn;vu;ax;ay;az;gx;gy;gz;mx;my;mz;qx;qy;qz;qw;alt_ft\n"
                             "ms;deg;deg;deg;m/s;m/s;m/s;m/s2;m/s2;m/s2;rad/s;rad/s;rad/s;G;G;G;;;;;ft\n"
                             "1000;5;-10;60;2;1;-0.5;0.1;-0.2;9.81;0.01;-0.02;-0.03;0.2;-0.1;-0.4;0.1;-0.2;-0.3;0.9;100\n"
                             "1025;0;0;210;0;0;0;0;0;0;0;0;0;0;0;0;0;0;0;1;0\n");
  const auto format_path = dir.write("enu.json", R"({
    "frame": "ENU", "angle_unit": "deg", "rate_unit": "rad/s", "rate_hz": 40,
    "sources": [{
      "file": "enu.txt", "separator": ";", "skip_lines": 1, "units_row": true,
      "time": {"column": "t_ms", "scale": 0.001},
      "quaternion": {"columns": ["qx", "qy", "qz", "qw"], "order": "xyzw"},
      "columns": [
        {"source": "r", "canonical": "roll"}, {"source": "p", "canonical": "pitch"}, {"source": "y", "canonical": "yaw"},
        {"source": "ve", "canonical": "east_vel"}, {"source": "vn", "canonical": "north_vel"}, {"source": "vu", "canonical": "down_vel"},
        {"source": "ax", "canonical": "accel_x"}, {"source": "ay", "canonical": "accel_y"}, {"source": "az", "canonical": "accel_z"},
        {"source": "gx", "canonical": "gyro_x"}, {"source": "gy", "canonical": "gyro_y"}, {"source": "gz", "canonical": "gyro_z"},
        {"source": "mx", "canonical": "mag_x"}, {"source": "my", "canonical": "mag_y"}, {"source": "mz", "canonical": "mag_z"},
        {"source": "alt_ft", "canonical": "alt", "scale": 0.3048, "offset": 1.5}
      ]}]})");
  const auto reader = wavedir::io::open_log(log, format_path);
  CHECK(reader->rate_hz() == 40.0);
  const auto rows = read_rows(*reader);
  REQUIRE(rows.size() == 2);
  const auto& r = rows[0];
  CHECK(cell(*reader, r, "time") == Approx(1.0));
  CHECK(cell(*reader, r, "roll") == Approx(deg_to_rad(5)));
  CHECK(cell(*reader, r, "pitch") == Approx(deg_to_rad(10)));
  CHECK(cell(*reader, r, "yaw") == Approx(deg_to_rad(30)));
  CHECK(cell(*reader, r, "north_vel") == 1.0);
  CHECK(cell(*reader, r, "east_vel") == 2.0);
  CHECK(cell(*reader, r, "down_vel") == 0.5);
  CHECK(cell(*reader, r, "accel_x") == 0.1);
  CHECK(cell(*reader, r, "accel_y") == 0.2);
  CHECK(cell(*reader, r, "accel_z") == -9.81);
  CHECK(cell(*reader, r, "gyro_y") == 0.02);
  CHECK(cell(*reader, r, "gyro_z") == 0.03);
  CHECK(cell(*reader, r, "mag_y") == 0.1);
  CHECK(cell(*reader, r, "mag_z") == 0.4);
  CHECK(cell(*reader, r, "w_quat") == 0.9);
  CHECK(cell(*reader, r, "x_quat") == 0.1);
  CHECK(cell(*reader, r, "y_quat") == 0.2);
  CHECK(cell(*reader, r, "z_quat") == 0.3);
  CHECK(cell(*reader, r, "alt") == Approx(100 * 0.3048 + 1.5));
  CHECK(cell(*reader, rows[1], "yaw") == Approx(deg_to_rad(-120)));
  CHECK(cell(*reader, rows[1], "time") == Approx(1.025));
}

TEST_CASE("sources at different rates merge onto the primary source's times", "[io][log][merge]") {
  TempDir dir;
  dir.write("fast.csv", "t,accel_x\n0,1\n0.5,2\n1.0,3\n1.5,4\n2.0,5\n");
  // Starts after the primary, then a 2.3 s gap, longer than max_gap_s.
  dir.write("slow.csv", "t,h,yaw_deg\n0.2,1,350\n1.2,2,10\n3.5,0,10\n");
  const auto format_path = dir.write("f.json", R"({
    "angle_unit": "deg", "max_gap_s": 2.0, "defaults": {"time": {"column": "t"}},
    "sources": [
      {"file": "fast.csv", "columns": [{"source": "accel_x", "canonical": "accel_x"}]},
      {"file": "slow.csv", "columns": [{"source": "h", "canonical": "heave_motion"}, {"source": "yaw_deg", "canonical": "yaw"}]}]})");
  const auto reader = wavedir::io::open_log(dir.path(), format_path);
  CHECK(reader->columns() == std::vector<std::string>{"time", "accel_x", "yaw", "heave_motion"});
  std::vector<std::int64_t> lines;
  const auto rows = read_rows(*reader, &lines);
  // t = 0 precedes the slow source and is dropped. At 0.5: w = 0.3 -> heave 1.3, yaw 350 + 0.3
  // * 20 = 356 = -4 deg (across north, not through 180). At 1.0: w = 0.8 -> 1.8, 366 = 6 deg.
  // 1.5 and 2.0 fall in the gap: NaN.
  REQUIRE(rows.size() == 4);
  CHECK(lines == std::vector<std::int64_t>{3, 4, 5, 6});
  CHECK(rows[0][0] == 0.5);
  CHECK(rows[0][1] == 2.0);
  CHECK(rows[0][3] == Approx(1.3));
  CHECK(same_angle(rows[0][2], deg_to_rad(-4)));
  CHECK(rows[1][3] == Approx(1.8));
  CHECK(same_angle(rows[1][2], deg_to_rad(6)));
  CHECK(std::isnan(rows[2][3]));
  CHECK(std::isnan(rows[2][2]));
  CHECK(rows[3][0] == 2.0);
  CHECK(rows[3][1] == 5.0);
  CHECK(std::isnan(rows[3][3]));
}

TEST_CASE("the sbgBasicLogger format merges the sample export onto a uniform grid", "[io][log][merge][sbg]") {
  auto format = wavedir::io::load_format(kSourceDir + "/configs/formats/sbg-basic-logger.json");
  const std::string input = kSourceDir + "/tests/fixtures/sbg";

  SECTION("at the shipped 40 Hz") {
    const auto reader = wavedir::io::open_log(input, format);
    CHECK(reader->rate_hz() == 40.0);
    const auto rows = read_rows(*reader);
    REQUIRE(rows.size() == 17);  // 1.0 s to 1.4 s every 25 ms
    CHECK(rows.back()[0] == Approx(1.4));
  }

  SECTION("at 10 Hz, every value computed by hand") {
    format.rate_hz = 10;
    const auto reader = wavedir::io::open_log(input, format);
    CHECK(reader->columns() == std::vector<std::string>{"time",   "accel_x",   "accel_y", "accel_z", "gyro_x",       "gyro_y",       "gyro_z",
                                                        "mag_x",  "mag_y",     "mag_z",   "north_vel", "east_vel",   "down_vel",     "alt",
                                                        "roll",   "pitch",     "yaw",     "w_quat",  "x_quat",       "y_quat",       "z_quat",
                                                        "heave_period", "heave_motion", "heave_accel", "lat", "lon"});
    std::vector<std::int64_t> lines;
    const auto rows = read_rows(*reader, &lines);
    REQUIRE(rows.size() == 5);
    CHECK(lines == std::vector<std::int64_t>{3, 4, 5, 6, 7});  // header and units rows first
    const double yaw_deg[] = {172, -178, -168, -159, -150};     // 172 -> -168 the short way, through 180
    const double north[] = {1, 1.5, 2, 2.5, 3};
    const double alt[] = {10, 10, 10, 11, 12};
    const double heave[] = {0.1, 0, -0.1, 0.1, 0.3};
    const double s = std::sqrt(0.5);
    const double quaternion[5][4] = {{1, 0, 0, 0}, {s, 0, 0, s}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, -1}};
    for (int k = 0; k < 5; ++k) {
      const auto& row = rows[static_cast<std::size_t>(k)];
      INFO("row " << k);
      CHECK(cell(*reader, row, "time") == Approx(1.0 + 0.1 * k));
      CHECK(cell(*reader, row, "accel_x") == Approx(0.1 * k).margin(1e-12));
      CHECK(cell(*reader, row, "accel_z") == Approx(-9.81));
      CHECK(cell(*reader, row, "gyro_x") == Approx(deg_to_rad(1)));
      CHECK(cell(*reader, row, "gyro_z") == Approx(deg_to_rad(10 * k)).margin(1e-12));
      CHECK(cell(*reader, row, "mag_x") == Approx(0.5));
      CHECK(cell(*reader, row, "roll") == Approx(deg_to_rad(k)).margin(1e-12));
      CHECK(cell(*reader, row, "pitch") == Approx(deg_to_rad(1)));
      CHECK(same_angle(cell(*reader, row, "yaw"), deg_to_rad(yaw_deg[k])));
      CHECK(cell(*reader, row, "north_vel") == Approx(north[k]));
      CHECK(cell(*reader, row, "down_vel") == Approx(0.1));
      CHECK(cell(*reader, row, "alt") == Approx(alt[k]));
      CHECK(cell(*reader, row, "lat") == Approx(48));
      CHECK(cell(*reader, row, "lon") == Approx(-4));
      CHECK(cell(*reader, row, "heave_period") == Approx(8));
      CHECK(cell(*reader, row, "heave_motion") == Approx(heave[k]).margin(1e-12));
      CHECK(cell(*reader, row, "heave_accel") == Approx(2 * heave[k]).margin(1e-12));
      const char* q_names[] = {"w_quat", "x_quat", "y_quat", "z_quat"};
      for (int i = 0; i < 4; ++i) CHECK(cell(*reader, row, q_names[i]) == Approx(quaternion[k][i]).margin(1e-12));
    }
  }

  SECTION("a missing source file is named") {
    TempDir dir;
    dir.write("imuData.txt", wavedir::test::read_text(input + "/imuData.txt"));
    CHECK_THROWS_WITH(wavedir::io::open_log(dir.path(), format), Catch::Contains(dir.file("euler.txt")) && Catch::Contains("cannot open"));
  }
}

TEST_CASE("an sbgECom 4.0 export (Euler angles in rad) reads as the same log as the 5.x one", "[io][log][sbg][units]") {
  const std::string formats = kSourceDir + "/configs/formats/";
  auto five = wavedir::io::load_format(formats + "sbg-basic-logger.json");
  auto four = wavedir::io::load_format(formats + "sbg-basic-logger-4.json");
  five.rate_hz = four.rate_hz = 10;
  const auto reader5 = wavedir::io::open_log(kSourceDir + "/tests/fixtures/sbg", five);
  const auto reader4 = wavedir::io::open_log(kSourceDir + "/tests/fixtures/sbg-4", four);
  REQUIRE(reader4->columns() == reader5->columns());
  const auto rows5 = read_rows(*reader5), rows4 = read_rows(*reader4);
  REQUIRE(rows4.size() == 5);
  REQUIRE(rows5.size() == 5);
  for (std::size_t k = 0; k < rows4.size(); ++k)
    for (std::size_t c = 0; c < rows4[k].size(); ++c) {
      INFO("row " << k << " column " << reader4->columns()[c]);
      CHECK(rows4[k][c] == Approx(rows5[k][c]).margin(1e-8));  // the fixture's radians have 9 decimals
    }
  // By hand: 4.0 writes yaw 172 deg as 3.001966313 rad, read as it is (not divided by 57.3);
  // 5.x writes 172, read as 172 * pi / 180 = 3.0019663134.
  CHECK(cell(*reader4, rows4[0], "yaw") == Approx(3.001966313).margin(1e-12));
  CHECK(cell(*reader5, rows5[0], "yaw") == Approx(3.0019663134).margin(1e-10));
  CHECK(cell(*reader4, rows4[2], "roll") == Approx(0.034906585).margin(1e-12));  // 2 deg at t = 1.2 s
}

TEST_CASE("a units row that disagrees with the format fails naming the file, the column and both units", "[io][log][sbg][units]") {
  const std::string formats = kSourceDir + "/configs/formats/";
  // Before: the 5.x format read a 4.0 export silently, its angles 57.3 times too small.
  const std::string four = kSourceDir + "/tests/fixtures/sbg-4";
  try {
    wavedir::io::open_log(four, formats + "sbg-basic-logger.json");
    FAIL("expected a DataError");
  } catch (const DataError& e) {
    CHECK(e.exit_code() == 1);
    CHECK_THAT(e.what(), Catch::StartsWith(four + "/euler.txt:2:3: column 'roll' is in '(rad)' by the units row, but the format file " +
                                           formats + "sbg-basic-logger.json expects '(deg)'"));
  }
  CHECK_THROWS_WITH(wavedir::io::open_log(kSourceDir + "/tests/fixtures/sbg", formats + "sbg-basic-logger-4.json"),
                    Catch::Contains("euler.txt:2:3: column 'roll' is in '(deg)' by the units row") && Catch::Contains("expects '(rad)'"));
  // Any column, not only angles: accelerations in g where the format says m.s^-2.
  TempDir dir;
  const auto log = dir.write("imu.txt", "timestamp\taccelX\n(us)\t(g)\n0\t1\n");
  const auto format = dir.write("f.json", R"J({"defaults": {"separator": "\t", "units_row": true, "time": {"column": "timestamp", "unit": "(us)", "scale": 1e-6}},
    "sources": [{"file": "imu.txt", "columns": [{"source": "accelX", "canonical": "accel_x", "unit": "(m.s^-2)"}]}]})J");
  CHECK_THROWS_WITH(wavedir::io::open_log(log, format), log + ":2:2: column 'accelX' is in '(g)' by the units row, but the format file " + format +
                                                            " expects '(m.s^-2)': this export is not the layout that format describes (docs/formats.md lists the shipped formats)");
  const auto iso = dir.write("iso.txt", "timestamp\taccelX\n(yyyy-mm-ddThh:mm:ss.sssZ)\t(m.s^-2)\n0\t1\n");
  CHECK_THROWS_WITH(wavedir::io::open_log(iso, format), Catch::Contains("column 'timestamp' is in '(yyyy-mm-ddThh:mm:ss.sssZ)'"));
}

TEST_CASE("the IMU short format reads imuShort.txt as imuData.txt", "[io][log][sbg]") {
  const std::string formats = kSourceDir + "/configs/formats/";
  const auto data = wavedir::io::open_log(kSourceDir + "/tests/fixtures/sbg", formats + "sbg-basic-logger.json");
  const auto shorts = wavedir::io::open_log(kSourceDir + "/tests/fixtures/sbg-imushort", formats + "sbg-basic-logger-imushort.json");
  REQUIRE(shorts->columns() == data->columns());
  const auto a = read_rows(*data), b = read_rows(*shorts);
  REQUIRE(b.size() == 17);
  CHECK(a == b);
  CHECK(shorts->path() == kSourceDir + "/tests/fixtures/sbg-imushort/imuShort.txt");
}

TEST_CASE("a wrapping microsecond clock is unwrapped", "[io][log]") {
  TempDir dir;
  // 2^32 us = 4294.967296 s: the counter restarts from 0 between the second and third rows.
  const auto log = dir.write("imu.txt", "timestamp\taccelX\n4294867296\t1\n4294967000\t2\n       704\t3\n");
  const auto format_path = dir.write("f.json", R"({"defaults": {"separator": "\t", "time": {"column": "timestamp", "scale": 1e-6, "wrap": 4294967296}},
    "sources": [{"file": "imu.txt", "columns": [{"source": "accelX", "canonical": "accel_x"}]}]})");
  const auto reader = wavedir::io::open_log(log, format_path);
  const auto rows = read_rows(*reader);
  REQUIRE(rows.size() == 3);
  CHECK(rows[1][0] - rows[0][0] == Approx(0.099704));
  CHECK(rows[2][0] - rows[1][0] == Approx(0.001));
}

TEST_CASE("a uniform grid whose rate is too high for the log's times is refused, not repeated forever", "[io][log]") {
  TempDir dir;
  // At t = 1e9 s a double resolves 1.2e-7 s: 1e300 Hz would give t, t, t, ... without end.
  const auto log = dir.write("a.csv", "time,x\n1e9,1\n1000000001,2\n");
  const auto format_path = dir.write("f.json", R"({"rate_hz": 1e300, "time_base": "uniform",
    "sources": [{"file": "a.csv", "columns": [{"source": "x", "canonical": "accel_x"}]}]})");
  const auto reader = wavedir::io::open_log(log, format_path);
  std::vector<double> row;
  REQUIRE(reader->next(row));
  CHECK(row[0] == 1e9);
  CHECK_THROWS_WITH(reader->next(row), Catch::StartsWith(format_path + ": /rate_hz: ") && Catch::Contains("does not advance past 1000000000"));
  // A rate the times resolve advances as usual.
  const auto ok_path = dir.write("ok.json", R"({"rate_hz": 2, "time_base": "uniform",
    "sources": [{"file": "a.csv", "columns": [{"source": "x", "canonical": "accel_x"}]}]})");
  const auto rows = read_rows(*wavedir::io::open_log(log, ok_path));
  REQUIRE(rows.size() == 3);
  CHECK(rows[1][0] == 1e9 + 0.5);
  CHECK(rows[1][1] == 1.5);
}

TEST_CASE("bad data in a format's source names the source file, line and column", "[io][log]") {
  TempDir dir;
  const auto format_path = dir.write("f.json", R"({"sources": [{"file": "a.csv", "skip_lines": 1,
      "columns": [{"source": "x", "canonical": "accel_x"}, {"source": "q", "canonical": "alt"}]}]})");
  const auto missing = dir.write("a.csv", "banner\ntime,x\n0,1\n");
  CHECK_THROWS_WITH(wavedir::io::open_log(missing, format_path), missing + ":2: missing column 'q'");
  const auto bad = dir.write("a.csv", "banner\ntime,x,q\n0,1,2\n1,1,two\n");
  // Sources are read one sample ahead (to bracket grid times), so the error may come one row early.
  CHECK_THROWS_WITH(read_rows(*wavedir::io::open_log(bad, format_path)), bad + ":4:3: non-numeric value 'two' in column 'q'");
}

TEST_CASE("canonical.json reads a canonical log exactly as no format does", "[io][log]") {
  TempDir dir;
  std::string header, values;
  for (const auto& name : wavedir::io::canonical_log_columns()) {
    if (name == "lat" || name == "lon" || name == "wave_dir_deg" || name.rfind("disp_", 0) == 0) continue;  // optional
    header += (header.empty() ? "" : ",") + name;
    values += (values.empty() ? "" : ",") + std::to_string(values.size() * 0.25);
  }
  const auto log = dir.write("log.csv", header + "\n" + values + "\n" + values + "\n");
  const auto plain = wavedir::io::open_log(log);
  const auto formatted = wavedir::io::open_log(log, kSourceDir + "/configs/formats/canonical.json");
  CHECK(formatted->columns() == plain->columns());
  CHECK(read_rows(*formatted) == read_rows(*plain));
}
