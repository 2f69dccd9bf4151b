// A site and a platform set per run (docs/formats.md), end to end through the real CLI: a site's
// declination with --set format.yaw_offset_deg in place of the format file's value, and a
// moored hull through clean, refused by the default config naming the stationary rule and the
// preset, kept whole by configs/clean/moored.json.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/io/csv.hpp"

using Catch::Detail::Approx;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

constexpr int kRows = 1200;  // 120 s at 10 Hz

// A hull's INS export in degrees: gentle roll and pitch, a heading of 10 deg swinging by 5 deg
// over a minute, a velocity of `speed_mps` north with a 1 cm/s wobble.
std::string hull_log(double speed_mps) {
  const double two_pi = 2.0 * M_PI;
  std::string text = "t,roll,pitch,yaw,vn,ve\n";
  for (int i = 0; i < kRows; ++i) {
    const double t = i / 10.0;
    for (const double v : {t, 2.0 * std::sin(two_pi * 0.2 * t), std::sin(two_pi * 0.17 * t + 1.0), 10.0 + 5.0 * std::sin(two_pi * t / 60.0),
                           speed_mps + 0.01 * std::sin(two_pi * 0.2 * t), 0.01 * std::cos(two_pi * 0.2 * t)}) {
      wavedir::io::append_number(text, v);
      text += ',';
    }
    text.back() = '\n';
  }
  return text;
}

// The export's format file, written for a site of 20 deg declination.
constexpr const char* kFormat = R"({"format_version": 1, "name": "hull-ins", "angle_unit": "deg", "yaw_offset_deg": 20,
  "sources": [{"file": "hull.csv", "time": {"column": "t"}, "columns": [
    {"source": "roll", "canonical": "roll"}, {"source": "pitch", "canonical": "pitch"}, {"source": "yaw", "canonical": "yaw"},
    {"source": "vn", "canonical": "north_vel"}, {"source": "ve", "canonical": "east_vel"}]}]})";

// The yaw column of a cleaned CSV, deg.
std::vector<double> yaw_deg(const std::string& path) {
  wavedir::io::CsvReader reader(path);
  const int yaw = reader.require_column("yaw");
  std::vector<double> out;
  while (reader.next()) out.push_back(wavedir::rad_to_deg(reader.number(yaw)));
  return out;
}

}  // namespace

TEST_CASE("format.yaw_offset_deg: --set replaces the format file's declination in clean", "[e2e][formats]") {
  TempDir dir;
  const auto log = dir.write("hull.csv", hull_log(2.0));
  const auto format = dir.write("hull-ins.json", kFormat);
  auto r = run_wavedir("clean --input " + log + " --format " + format + " --out " + dir.file("file.csv") + " --report " +
                       dir.file("file.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  r = run_wavedir("clean --input " + log + " --format " + format + " --set format.yaw_offset_deg=12.5 --out " + dir.file("site.csv") +
                  " --report " + dir.file("site.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto by_file = yaw_deg(dir.file("file.csv")), by_site = yaw_deg(dir.file("site.csv"));
  REQUIRE(by_file.size() == static_cast<std::size_t>(kRows));
  REQUIRE(by_site.size() == by_file.size());
  // Row 0 has yaw 10 deg: 10 + 20 by the format file, 10 + 12.5 with the override (not 10 + 20 + 12.5).
  CHECK(by_file[0] == Approx(30.0).margin(1e-9));
  CHECK(by_site[0] == Approx(22.5).margin(1e-9));
  for (std::size_t i = 0; i < by_file.size(); ++i) {
    INFO("row " << i);
    CHECK(by_site[i] - by_file[i] == Approx(-7.5).margin(1e-9));
  }
  // The report records the override; a run without one has no `format` section.
  const auto site = nlohmann::json::parse(wavedir::test::read_text(dir.file("site.json")));
  CHECK(site["config"]["format"]["yaw_offset_deg"] == 12.5);
  const auto file = nlohmann::json::parse(wavedir::test::read_text(dir.file("file.json")));
  CHECK_FALSE(file["config"].contains("format"));

  // A canonical CSV (no --format) is read as it is: the override is an error naming the key.
  r = run_wavedir("clean --input " + dir.file("file.csv") + " --set format.yaw_offset_deg=12.5 --out " + dir.file("again.csv"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("format.yaw_offset_deg") && Catch::Contains("--format"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("again.csv")));
  // Out of range is refused by the declaration, naming the JSON pointer.
  r = run_wavedir("clean --input " + log + " --format " + format + " --set format.yaw_offset_deg=200 --out " + dir.file("bad.csv"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/format/yaw_offset_deg"));
}

TEST_CASE("configs/clean/moored.json: a moored hull fails the default clean naming the preset, and keeps its rows with it",
          "[e2e][formats]") {
  TempDir dir;
  const auto log = dir.write("hull.csv", hull_log(0.0));  // moored: 1 cm/s of wobble, no way
  const auto format = dir.write("hull-ins.json", kFormat);
  auto r = run_wavedir("clean --input " + log + " --format " + format + " --out " + dir.file("default.csv"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("clean kept 0 of 1200 rows") && Catch::Contains("1200 were dropped as stationary") &&
                        Catch::Contains("clean.stationary.speed_mps") && Catch::Contains("configs/clean/moored.json"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("default.csv")));

  r = run_wavedir("clean --config " + source_path("configs/clean/moored.json") + " --input " + log + " --format " + format + " --out " +
                  dir.file("moored.csv") + " --report " + dir.file("moored.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto report = nlohmann::json::parse(wavedir::test::read_text(dir.file("moored.json")));
  CHECK(report["counts"]["rows_in"] == kRows);
  CHECK(report["counts"]["rows_out"] == kRows);
  CHECK(report["counts"]["rows_dropped"]["stationary"] == 0);
  CHECK(yaw_deg(dir.file("moored.csv")).size() == static_cast<std::size_t>(kRows));
}
