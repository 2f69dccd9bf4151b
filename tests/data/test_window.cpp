#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "temp_dir.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/data/resample.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/io/safetensors.hpp"

using namespace wavedir;
using namespace wavedir::data;

namespace {

// A log with the given transect ids per row, time step 0.125 s and optional gaps (+1 s before
// the rows listed).
LogColumns layout(const std::vector<int>& transect_of_row, const std::set<int>& gap_before = {}) {
  LogColumns log;
  double t = 0;
  for (std::size_t i = 0; i < transect_of_row.size(); ++i) {
    if (gap_before.count(static_cast<int>(i))) t += 1.0;
    log.time.push_back(t);
    t += 0.125;
    log.yaw.push_back(0.0);
    log.transect.push_back(transect_of_row[i]);
    log.piece.push_back(0.0);
    log.wave_dir_rad.push_back(0.0);
  }
  return log;
}

std::vector<int> runs(std::initializer_list<std::pair<int, int>> id_count) {
  std::vector<int> out;
  for (auto [id, count] : id_count) out.insert(out.end(), static_cast<std::size_t>(count), id);
  return out;
}

}  // namespace

TEST_CASE("windows_in_run: floor((rows - n) / stride) + 1", "[window]") {
  CHECK(windows_in_run(25, 10, 1) == 16);
  CHECK(windows_in_run(25, 10, 3) == 6);  // starts 0, 3, 6, 9, 12, 15 (15 + 9 = 24 is the last row)
  CHECK(windows_in_run(10, 10, 5) == 1);
  CHECK(windows_in_run(9, 10, 1) == 0);
}

TEST_CASE("windows never cross a transect or a time gap", "[window]") {
  // Transect 0: 25 rows; transect 1: 5 rows (too short); transect 2: 20 rows with a gap after 10.
  std::vector<LogColumns> logs = {layout(runs({{0, 25}, {1, 5}, {2, 20}}), {40})};
  const auto w1 = enumerate_windows(logs, 10, 1, 1.5 * 0.125);
  CHECK(w1.size() == 16 + 0 + 1 + 1);
  const auto w3 = enumerate_windows(logs, 10, 3, 1.5 * 0.125);
  CHECK(w3.size() == 6 + 0 + 1 + 1);
  for (const auto& w : w1) {
    // Every row of a window belongs to the window's transect and no step inside is a gap.
    for (std::int64_t r = w.start; r < w.start + 10; ++r) CHECK(logs[0].transect[r] == w.transect);
    CHECK(logs[0].time[w.start + 9] - logs[0].time[w.start] == Approx(9 * 0.125));
  }
}

TEST_CASE("block split holds out each transect's tail with no shared rows", "[window][split]") {
  std::vector<LogColumns> logs = {layout(runs({{0, 60}, {1, 60}}))};
  const auto windows = enumerate_windows(logs, 10, 1, 0.2);
  REQUIRE(windows.size() == 2 * 51);
  WindowConfig c;
  c.n = 10;
  c.split.method = "block";
  c.split.test_fraction = 0.2;
  const auto s = split_windows(windows, c, 1);
  // Per transect: round(0.2 * 51) = 10 test windows (starts 41..50); training windows must end
  // before row 41, i.e. start <= 31: 32 windows; starts 32..40 are dropped.
  CHECK(s.test.size() == 20);
  CHECK(s.train.size() == 64);
  for (auto i : s.train) {
    for (auto j : s.test) {
      if (windows[i].transect != windows[j].transect) continue;
      CHECK(windows[i].start + 9 < windows[j].start);
    }
  }
}

TEST_CASE("trajectory and transect splits hold out whole groups", "[window][split]") {
  std::vector<LogColumns> logs = {layout(runs({{0, 30}, {1, 30}})), layout(runs({{0, 30}})),
                                  layout(runs({{0, 30}, {1, 30}}))};
  const auto windows = enumerate_windows(logs, 10, 1, 0.2);
  WindowConfig c;
  c.split.method = "trajectory";
  c.split.test_trajectories = {1};
  auto s = split_windows(windows, c, 3);
  CHECK(s.test.size() == 21);
  for (auto i : s.test) CHECK(windows[i].trajectory == 1);
  for (auto i : s.train) CHECK(windows[i].trajectory != 1);

  c.split.test_trajectories.clear();
  c.split.method = "transect";
  c.split.seed = 3;
  s = split_windows(windows, c, 3);
  std::set<std::pair<int, int>> train_groups, test_groups;
  for (auto i : s.train) train_groups.insert({windows[i].trajectory, windows[i].transect});
  for (auto i : s.test) test_groups.insert({windows[i].trajectory, windows[i].transect});
  CHECK(!test_groups.empty());
  for (const auto& g : test_groups) CHECK(train_groups.count(g) == 0);

  c.split.method = "trajectory";
  CHECK_THROWS_AS(split_windows(windows, c, 1), ConfigError);
}

TEST_CASE("random split is seeded and takes the test fraction", "[window][split]") {
  std::vector<LogColumns> logs = {layout(runs({{0, 109}}))};
  const auto windows = enumerate_windows(logs, 10, 1, 0.2);
  REQUIRE(windows.size() == 100);
  WindowConfig c;
  c.split.seed = 5;
  const auto a = split_windows(windows, c, 1), b = split_windows(windows, c, 1);
  CHECK(a.test == b.test);
  CHECK(a.test.size() == 20);
  c.split.seed = 6;
  CHECK(split_windows(windows, c, 1).test != a.test);
}

namespace {
// A segmented log: 20 rows at 8 Hz, yaw constant, transect 0, features = accel_x = row index.
std::string write_segmented(test::TempDir& dir, const std::string& name, double yaw_deg) {
  const std::string path = dir.file(name);
  io::CsvWriter w(path, {"time", "yaw", "accel_x", "alt", "north_vel", "east_vel", "transect"});
  for (int i = 0; i < 20; ++i) {
    w.row({i / 8.0, yaw_deg * M_PI / 180.0, static_cast<double>(i), 100.0 + (i % 2), 3.0, 4.0, 0.0});
  }
  w.commit();
  return path;
}
}  // namespace

TEST_CASE("labels: rel = wrap(yaw - wave_dir) as (cos, sin), sign by side", "[window][conventions]") {
  test::TempDir dir;
  // Heading north, waves from the east (starboard): rel = -90 deg -> (0, -1).
  const auto starboard = write_segmented(dir, "a.csv", 0.0);
  // Heading north, waves from the west (port): rel = +90 deg -> (0, +1).
  const auto port = write_segmented(dir, "b.csv", 0.0);
  WindowConfig c;
  c.n = 5;
  c.features = nlohmann::json::array({"accel_x", "alt", "speed"});
  c.wave_dir_deg = nlohmann::json::array({90.0, 270.0});
  c.split.method = "trajectory";
  c.split.test_trajectories = {1};
  c.standardize = "per_split";
  const auto r = make_windows({starboard, port}, c);
  REQUIRE(r.train.count == 16);
  REQUIRE(r.test.count == 16);
  CHECK(r.train.y[0] == Approx(0.0).margin(1e-7));
  CHECK(r.train.y[1] == Approx(-1.0));
  CHECK(r.test.y[0] == Approx(0.0).margin(1e-7));
  CHECK(r.test.y[1] == Approx(1.0));
  // The target row of window 0 is row 4 (t = 0.5 s); the inputs are rows 0..3.
  CHECK(r.train.time[0] == Approx(0.5));
  CHECK(r.train.rate_hz == Approx(8.0));
  // Statistics over every (window, step): accel_x takes k..k+3 in window k = 0..15: mean 7.5 + 1.5.
  CHECK(r.train.feature_mean[0] == Approx(9.0));
  // speed = hypot(3, 4) = 5 everywhere: a constant feature keeps std 1 and standardizes to 0.
  CHECK(r.train.feature_mean[2] == Approx(5.0));
  CHECK(r.train.feature_std[2] == Approx(1.0));
  CHECK(r.train.X[2] == Approx(0.0).margin(1e-6));
  // alt enters as its deviation from its window's mean (100.5): +-0.5 before standardization.
  CHECK(r.train.feature_mean[1] == 0.0);
  CHECK(r.train.feature_std[1] == Approx(0.5));
}

TEST_CASE("window files round-trip through safetensors", "[window]") {
  test::TempDir dir;
  const auto a = write_segmented(dir, "a.csv", 30.0);
  WindowConfig c;
  c.n = 4;
  c.features = "body";
  c.wave_dir_deg = 290.0;
  c.split.test_fraction = 0.25;
  // "body" needs columns this small log lacks: the error names the file and the column.
  try {
    make_windows({a}, c);
    FAIL("expected a DataError");
  } catch (const DataError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("a.csv:1: missing column 'accel_y'"));
  }
  c.features = nlohmann::json::array({"accel_x", "speed"});
  const auto r = make_windows({a}, c);
  write_window_outputs(r, dir.path());
  std::string sha;
  const auto back = load_windows(dir.file("train.safetensors"), &sha);
  CHECK(sha == sha256_file_hex(dir.file("train.safetensors")));  // hashed as it was read
  CHECK(back.count == r.train.count);
  CHECK(back.X == r.train.X);
  CHECK(back.y == r.train.y);
  CHECK(back.feature_names == r.train.feature_names);
  CHECK(back.feature_mean == r.train.feature_mean);
  CHECK(back.n == 4);
  CHECK(back.info["split"]["method"] == "random");
}

TEST_CASE("make_windows hashes each input as it reads it, as sha256_file_hex does", "[window]") {
  test::TempDir dir;
  // Past the rows the loader sizes its columns from (a few hundred) and past one read.
  const std::string path = dir.file("long.csv");
  io::CsvWriter w(path, {"time", "yaw", "accel_x", "transect"});
  for (int i = 0; i < 20000; ++i) w.row({i / 8.0, 0.1 * std::sin(i * 0.01), std::cos(i * 0.37) * 1e3 + i, 0.0});
  w.commit();
  const auto short_log = write_segmented(dir, "a.csv", 30.0);
  WindowConfig c;
  c.n = 5;
  c.features = nlohmann::json::array({"accel_x"});
  c.wave_dir_deg = 0.0;
  c.split.test_fraction = 0.0;
  std::vector<std::string> sha;
  const auto r = make_windows({path, short_log}, c, &sha);
  REQUIRE(sha.size() == 2);
  CHECK(sha[0] == sha256_file_hex(path));
  CHECK(sha[1] == sha256_file_hex(short_log));
  CHECK(r.report["sources"][0]["rows"] == 20000);
  // Not asked for: the same windows.
  const auto again = make_windows({path, short_log}, c);
  CHECK(again.train.X == r.train.X);
  CHECK(again.train.count == 19996 + 16);
}

TEST_CASE("alt is causal: the deviation from the mean of the window's own input rows", "[window][causal]") {
  // alt = 100 + t^2 on 40 rows at 8 Hz; windows of n = 5 (4 input rows). Hand values for
  // window 0 (rows 0..3, t = 0, 0.125, 0.25, 0.375): alt - 100 = 0, 0.015625, 0.0625, 0.140625,
  // mean 0.0546875, deviations -0.0546875, -0.0390625, 0.0078125, 0.0859375.
  test::TempDir dir;
  auto write = [&](const std::string& name, double tail) {
    const std::string path = dir.file(name);
    io::CsvWriter w(path, {"time", "yaw", "alt", "transect"});
    for (int i = 0; i < 40; ++i) {
      const double t = i / 8.0;
      w.row({t, 0.0, 100.0 + t * t + (i >= 20 ? tail : 0.0), 0.0});
    }
    w.commit();
    return path;
  };
  WindowConfig c;
  c.n = 5;
  c.features = nlohmann::json::array({"alt"});
  c.wave_dir_deg = 0.0;
  c.split.test_fraction = 0.0;
  const auto a = make_windows({write("a.csv", 0.0)}, c);
  const auto b = make_windows({write("b.csv", 50.0)}, c);  // later rows changed
  REQUIRE(a.train.count == 36);
  const double sd = a.train.feature_std[0];
  const double expect[] = {-0.0546875, -0.0390625, 0.0078125, 0.0859375};
  for (int k = 0; k < 4; ++k) CHECK(a.train.X[k] * sd == Approx(expect[k]).epsilon(1e-5));
  // Windows that end before row 20 do not see the change after it (the whole-transect mean did).
  for (int k = 0; k < 15 * 4; ++k) CHECK(a.train.X[k] * sd == Approx(b.train.X[k] * b.train.feature_std[0]).margin(1e-6));
  CHECK(a.report["feature_definition_version"] == kFeatureDefinitionVersion);
  CHECK(a.train.info["feature_definition_version"] == 2);
  CHECK(a.report["features_carry_heading"] == false);
}

TEST_CASE("features_carry_heading: yaw, its sin/cos, quaternion, magnetometer, north/east velocity, lat, lon",
          "[window][schema]") {
  CHECK(features_carry_heading(resolve_features("paper", "/f")));
  CHECK_FALSE(features_carry_heading(resolve_features("body", "/f")));
  for (const char* f : {"yaw", "yaw_sine", "lat", "lon", "x_quat", "mag_y", "north_vel", "east_vel"})
    CHECK(features_carry_heading({"accel_x", f}));
  CHECK_FALSE(features_carry_heading({"accel_x", "roll_sine", "down_vel", "alt", "speed", "heave_motion"}));
}

TEST_CASE("window files carry the target row's position: lat/lon from a fix, else north/east metres", "[window]") {
  test::TempDir dir;
  // No fix: dead reckoning from north_vel 3 and east_vel 4 m/s at 8 Hz. The target of window 0
  // (n = 5) is row 4, t = 0.5 s: north 1.5 m, east 2 m; window 3's target row 7: 2.625, 3.5.
  const auto no_fix = write_segmented(dir, "a.csv", 0.0);
  WindowConfig c;
  c.n = 5;
  c.features = nlohmann::json::array({"accel_x"});
  c.wave_dir_deg = 0.0;
  c.split.test_fraction = 0.0;
  auto r = make_windows({no_fix}, c);
  REQUIRE(r.train.count == 16);
  CHECK(r.train.lat.empty());
  REQUIRE(r.train.north_m.size() == 16);
  CHECK(r.train.north_m[0] == Approx(1.5));
  CHECK(r.train.east_m[0] == Approx(2.0));
  CHECK(r.train.north_m[3] == Approx(2.625));
  CHECK(r.train.east_m[3] == Approx(3.5));

  // A fix: lat 59 + 0.0001 i, lon 10 + 0.0002 i. Kept as degrees; the north/east metres behind
  // a mixed set are R dlat and R cos(lat0) dlon with R = 6371008.8 m: row 4 gives
  // 6371008.8 * 0.0004 * pi / 180 = 44.47803 m north, 6371008.8 * cos(59 deg) * 0.0008 * pi / 180
  // = 45.81576 m east.
  const std::string fix = dir.file("fix.csv");
  {
    io::CsvWriter w(fix, {"time", "yaw", "accel_x", "lat", "lon", "transect"});
    for (int i = 0; i < 20; ++i) w.row({i / 8.0, 0.0, static_cast<double>(i), 59.0 + 1e-4 * i, 10.0 + 2e-4 * i, 0.0});
    w.commit();
  }
  r = make_windows({fix}, c);
  REQUIRE(r.train.lat.size() == 16);
  CHECK(r.train.north_m.empty());
  CHECK(r.train.lat[0] == Approx(59.0004));
  CHECK(r.train.lon[0] == Approx(10.0008));
  write_window_outputs(r, dir.path());
  const auto back = load_windows(dir.file("train.safetensors"));
  CHECK(back.lat == r.train.lat);
  CHECK(back.lon == r.train.lon);
  CHECK(back.north_m.empty());

  // One log with a fix and one without: north/east metres for both.
  r = make_windows({fix, no_fix}, c);
  REQUIRE(r.train.count == 32);
  CHECK(r.train.lat.empty());
  REQUIRE(r.train.north_m.size() == 32);
  CHECK(r.train.north_m[0] == Approx(44.47803).epsilon(1e-6));
  CHECK(r.train.east_m[0] == Approx(45.81576).epsilon(1e-6));
  CHECK(r.train.north_m[16] == Approx(1.5));
}

TEST_CASE("a window file whose 'n' is not a plain integer is refused, naming the file", "[window][bad-input]") {
  test::TempDir dir;
  const float X[3] = {0, 0, 0};
  const float y[2] = {1, 0};
  const double t[1] = {0}, yaw[1] = {0};
  const std::int32_t g[1] = {0};
  for (const std::string n : {"10abc", "ten", "", "1"}) {
    const std::string path = dir.file("w.safetensors");
    io::save_safetensors(path,
                         {{"format", "wavedir.windows"}, {"format_version", "1"}, {"feature_names", R"(["a"])"},
                          {"n", n}, {"rate_hz", "8"}, {"standardization", R"({"mean": [], "std": []})"},
                          {"info", "{}"}},
                         {{"X", io::DType::F32, {1, 3, 1}, X},
                          {"y", io::DType::F32, {1, 2}, y},
                          {"time", io::DType::F64, {1}, t},
                          {"yaw", io::DType::F64, {1}, yaw},
                          {"transect", io::DType::I32, {1}, g},
                          {"trajectory", io::DType::I32, {1}, g}});
    CHECK_THROWS_WITH(load_windows(path), Catch::Contains("w.safetensors: window metadata 'n' must be an integer >= 2, got \"" + n + "\""));
  }
}

TEST_CASE("a window file with NaN inputs or targets, or duplicate metadata keys, is refused naming the file and the tensor",
          "[window][bad-input]") {
  test::TempDir dir;
  float X[6] = {0, 0, 0, 0, 0, 0};
  float y[4] = {1, 0, 1, 0};
  const double t[2] = {0, 1}, yaw[2] = {0, 0};
  const std::int32_t g[2] = {0, 0};
  const std::string path = dir.file("w.safetensors");
  const auto write = [&](const std::string& info) {
    io::save_safetensors(path,
                         {{"format", "wavedir.windows"}, {"format_version", "1"}, {"feature_names", R"(["a"])"},
                          {"n", "4"}, {"rate_hz", "8"}, {"standardization", R"({"mean": [], "std": []})"},
                          {"info", info}},
                         {{"X", io::DType::F32, {2, 3, 1}, X},
                          {"y", io::DType::F32, {2, 2}, y},
                          {"time", io::DType::F64, {2}, t},
                          {"yaw", io::DType::F64, {2}, yaw},
                          {"transect", io::DType::I32, {2}, g},
                          {"trajectory", io::DType::I32, {2}, g}});
  };
  write("{}");
  CHECK_NOTHROW(load_windows(path));
  X[4] = std::nanf("");
  write("{}");
  // Before: eval failed with "evaluation samples: cos_pred[0] is not finite", train with a NaN loss.
  CHECK_THROWS_WITH(load_windows(path), path + ": tensor 'X' holds a non-finite value (nan) in window 1 (element 4): the window file is damaged");
  X[4] = 0;
  y[1] = INFINITY;
  write("{}");
  CHECK_THROWS_WITH(load_windows(path), Catch::StartsWith(path + ": tensor 'y' holds a non-finite value (inf) in window 0"));
  y[1] = 0;
  write(R"({"split": "random", "split": "block"})");
  CHECK_THROWS_WITH(load_windows(path), path + ": metadata 'info': /split: duplicate key 'split' (JSON would keep only the last value)");
}

TEST_CASE("window refuses a non-finite feature cell, naming file, line and column", "[window][bad-input]") {
  test::TempDir dir;
  const std::string path = dir.file("a.csv");
  {
    io::CsvWriter w(path, {"time", "yaw", "accel_x", "north_vel", "east_vel", "transect"});
    for (int i = 0; i < 20; ++i) w.row({i / 8.0, 0.0, i == 5 ? std::nan("") : 1.0, i == 9 ? INFINITY : 1.0, 0.0, 0.0});
    w.commit();
  }
  WindowConfig c;
  c.n = 5;
  c.wave_dir_deg = 0.0;
  c.split.test_fraction = 0.0;
  // Data row 5 is line 7 (the header is line 1); accel_x is the third column.
  c.features = nlohmann::json::array({"accel_x"});
  CHECK_THROWS_WITH(make_windows({path}, c), Catch::StartsWith(path + ":7:3: feature 'accel_x' is not a finite number"));
  // A derived feature names the column it came from: north_vel (column 4) on data row 9, line 11.
  c.features = nlohmann::json::array({"speed"});
  CHECK_THROWS_WITH(make_windows({path}, c), Catch::StartsWith(path + ":11:4: feature 'speed' is not a finite number"));
}

TEST_CASE("window in seconds: rate_hz below the logs' resamples each gap-free run with data::Resampler", "[window][resample]") {
  test::TempDir dir;
  // 40 Hz, two runs of 10 s split by a 0.5 s gap; accel_x a ramp, yaw across +-180 deg.
  const std::string path = dir.file("s.csv");
  std::vector<std::array<double, 3>> rows;  // time, yaw, accel_x
  {
    io::CsvWriter w(path, {"time", "yaw", "accel_x", "transect"});
    for (int i = 0; i < 800; ++i) {
      const double t = i / 40.0 + (i >= 400 ? 0.5 : 0.0);
      const double yaw = wrap_pi(deg_to_rad(175.0 + 2.0 * t)), x = 0.1 * t;
      w.row({t, yaw, x, 0.0});
      rows.push_back({t, yaw, x});
    }
    w.commit();
  }
  WindowConfig c;
  c.duration_s = 2.0;
  c.rate_hz = 5.0;
  c.features = nlohmann::json::array({"accel_x"});
  c.wave_dir_deg = 0.0;
  c.split.test_fraction = 0.0;
  const auto r = make_windows({path}, c);
  CHECK(r.train.n == 10);  // round(2 s x 5 Hz)
  CHECK(r.train.rate_hz == 5.0);
  CHECK(r.input_rate_hz == 40.0);
  CHECK(r.train.info["resample"]["cutoff_hz"] == 1.25);
  CHECK(r.report["resample"]["input_rate_hz"] == 40.0);
  // Each run: 10 s at 5 Hz from its first row, 50 grid points (0 .. 9.8 s); 41 windows of 10.
  REQUIRE(r.train.count == 2 * 41);
  // The same rows through one Resampler, reset at the gap, give the windows' target rows: the
  // window stage's time and yaw are the resampler's, bit for bit.
  Resampler ref(ResampleSpec::design(40.0, 5.0), resample_angle_channels({"accel_x"}));
  std::vector<double> t_out, yaw_out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i == 400) ref.reset();
    const double x[2] = {rows[i][2], rows[i][1]};
    const std::size_t k = ref.push(rows[i][0], x);
    for (std::size_t j = 0; j < k; ++j) {
      t_out.push_back(ref.output_time(j));
      yaw_out.push_back(ref.output(j)[1]);
    }
  }
  REQUIRE(t_out.size() == 100);
  CHECK(t_out[50] == rows[400][0]);  // the grid restarts at the run's first row
  for (std::int64_t w = 0; w < r.train.count; ++w) {
    const std::size_t target = static_cast<std::size_t>(w < 41 ? w + 9 : 50 + (w - 41) + 9);
    CHECK(r.train.time[static_cast<std::size_t>(w)] == t_out[target]);
    CHECK(r.train.yaw[static_cast<std::size_t>(w)] == yaw_out[target]);
    CHECK(std::abs(r.train.yaw[static_cast<std::size_t>(w)]) > deg_to_rad(140.0));  // 175 to 216 deg: never towards 0
  }
  // Within 2 % of the logs' rate: the rows as they are, as with rate_hz null.
  WindowConfig same = c;
  same.duration_s = 0.0;
  same.rate_hz = 39.5;
  const auto s = make_windows({path}, same);
  CHECK(s.train.n == 10);
  CHECK(s.train.rate_hz == 39.5);
  CHECK_FALSE(s.train.info.contains("resample"));
  // Above it: refused, naming the key and both rates.
  WindowConfig fast = c;
  fast.rate_hz = 50.0;
  CHECK_THROWS_AS(make_windows({path}, fast), DataError);
  CHECK_THROWS_WITH(make_windows({path}, fast), Catch::Contains("/window/rate_hz: 50 Hz is above the logs' rate 40 Hz"));
  // duration_s and an n that disagrees: a ConfigError naming both keys.
  WindowConfig both = c;
  both.n = 12;
  CHECK_THROWS_AS(make_windows({path}, both), ConfigError);
  CHECK_THROWS_WITH(make_windows({path}, both), Catch::Contains("/window/n: n = 12 and duration_s = 2"));
  both.n = 10;  // the default yields to duration_s
  CHECK(make_windows({path}, both).train.n == 10);
}
