#include <catch2/catch.hpp>

#include <string>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/io/format.hpp"

using wavedir::ConfigError;
using wavedir::test::TempDir;

namespace {

// The ConfigError message for a format file holding `text` ("" when it loads).
std::string config_error_of(const TempDir& dir, const std::string& text) {
  const auto path = dir.write("f.json", text);
  try {
    wavedir::io::load_format(path);
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    return message.rfind(path + ": ", 0) == 0 ? message.substr(path.size() + 2) : "(not naming the file) " + message;
  }
  return "";
}

const std::string kSource = R"({"file": "a.csv", "columns": [{"source": "x", "canonical": "accel_x"}]})";

}  // namespace

TEST_CASE("load_format reads a format file with defaults inherited by its sources", "[io][format]") {
  TempDir dir;
  const auto path = dir.write("f.json", R"({"format_version": 1, "name": "demo", "frame": "ENU", "angle_unit": "deg",
    "rate_hz": 50, "time_base": "uniform", "max_gap_s": 0.5,
    "defaults": {"separator": "\t", "units_row": true, "time": {"column": "ts", "scale": 1e-6}},
    "sources": [)" + kSource + R"(, {"file": "b.csv", "separator": ";", "quaternion": {"columns": ["a", "b", "c", "d"], "order": "xyzw"}}]})");
  const auto format = wavedir::io::load_format(path);
  CHECK(format.name == "demo");
  CHECK(format.frame == wavedir::io::Frame::ENU);
  CHECK(format.angle_unit == wavedir::io::AngleUnit::Deg);
  CHECK(format.rate_unit == wavedir::io::AngleUnit::Rad);
  CHECK(format.time_base == wavedir::io::TimeBase::Uniform);
  CHECK(format.max_gap_s == 0.5);
  REQUIRE(format.sources.size() == 2);
  CHECK(format.sources[0].separator == '\t');
  CHECK(format.sources[0].units_row);
  CHECK(format.sources[0].time_column == "ts");
  CHECK(format.sources[0].time_scale == 1e-6);
  CHECK(format.sources[0].columns[0].scale == 1.0);
  CHECK(format.sources[1].separator == ';');
  CHECK(format.sources[1].quaternion_columns == std::vector<std::string>{"a", "b", "c", "d"});
  CHECK(format.sources[1].quaternion_order == wavedir::io::QuaternionOrder::XYZW);
}

TEST_CASE("the shipped format files load", "[io][format]") {
  const std::string dir = std::string(WAVEDIR_SOURCE_DIR) + "/configs/formats/";
  const auto sbg = wavedir::io::load_format(dir + "sbg-basic-logger.json");
  CHECK(sbg.sources.size() == 6);
  CHECK(sbg.sources[0].file == "imuData.txt");
  CHECK(sbg.sources[0].separator == '\t');
  CHECK(sbg.angle_unit == wavedir::io::AngleUnit::Deg);
  CHECK(sbg.rate_unit == wavedir::io::AngleUnit::Deg);
  // Every unit of the sbgBasicLogger formats is stated, for the reader to check.
  for (const char* name : {"sbg-basic-logger.json", "sbg-basic-logger-4.json", "sbg-basic-logger-imushort.json"}) {
    INFO(name);
    const auto f = wavedir::io::load_format(dir + name);
    REQUIRE(f.sources.size() == 6);
    for (const auto& source : f.sources) {
      CHECK(source.time_unit == "(us)");
      for (const auto& column : source.columns) CHECK_FALSE(column.unit.empty());
    }
  }
  CHECK(wavedir::io::load_format(dir + "sbg-basic-logger-4.json").angle_unit == wavedir::io::AngleUnit::Rad);
  CHECK(wavedir::io::load_format(dir + "sbg-basic-logger-4.json").sources[1].columns[2].unit == "(rad)");
  CHECK(wavedir::io::load_format(dir + "sbg-basic-logger.json").sources[1].columns[2].unit == "(deg)");
  CHECK(wavedir::io::load_format(dir + "sbg-basic-logger-imushort.json").sources[0].file == "imuShort.txt");
  const auto canonical = wavedir::io::load_format(dir + "canonical.json");
  CHECK(canonical.sources.at(0).columns.size() == wavedir::io::canonical_log_columns().size() - 1);
}

TEST_CASE("bad format files are ConfigErrors naming the file and the JSON pointer", "[io][format]") {
  TempDir dir;
  CHECK(config_error_of(dir, R"({"sources": [{"file": "a.csv", "colums": []}]})") ==
        "/sources/0/colums: unknown key 'colums' (did you mean 'columns'?)");
  CHECK(config_error_of(dir, R"({"rate_hz": "40", "sources": [)" + kSource + "]}") == "/rate_hz: expected a number");
  CHECK(config_error_of(dir, R"({"rate_hz": -1, "sources": [)" + kSource + "]}") == "/rate_hz: must be positive");
  CHECK(config_error_of(dir, R"({"frame": "END", "sources": [)" + kSource + "]}") ==
        "/frame: 'END' is not one of \"NED\", \"ENU\" (did you mean 'ENU'?)");
  CHECK(config_error_of(dir, R"({"time_base": "uniform", "sources": [)" + kSource + "]}") ==
        "/rate_hz: required (a positive number) for \"time_base\": \"uniform\"");
  CHECK(config_error_of(dir, R"({"sources": []})") == "/sources: expected a non-empty array of source files (the first one is the primary source)");
  CHECK(config_error_of(dir, R"({"sources": [{"columns": []}]})") == "/sources/0/file: missing (required)");
  CHECK(config_error_of(dir, R"({"sources": [{"file": "a", "columns": [{"source": "y", "canonical": "yawn"}]}]})") ==
        "/sources/0/columns/0/canonical: 'yawn' is not a canonical column (did you mean 'yaw'?)");
  CHECK(config_error_of(dir, R"({"sources": [{"file": "a", "columns": [{"source": "t", "canonical": "time"}]}]})") ==
        "/sources/0/columns/0/canonical: 'time' comes from the source's \"time\" settings, not from a column");
  CHECK(config_error_of(dir, R"({"sources": [)" + kSource + "," + kSource + "]}") == "/sources/1/columns/0/canonical: 'accel_x' is produced twice");
  CHECK(config_error_of(dir, R"({"defaults": {"separator": "ab"}, "sources": [)" + kSource + "]}") ==
        "/defaults/separator: expected a single character (a tab is \"\\t\")");
  CHECK(config_error_of(dir, R"({"sources": [{"file": "a", "quaternion": {"columns": ["a", "b"]}}]})") ==
        "/sources/0/quaternion/columns: expected four source column names, in the order \"wxyz\"");
  CHECK(config_error_of(dir, R"({"sources": [{"file": "a", "time": {"scale": 0}, "columns": []}]})") == "/sources/0/time/scale: must be positive");
  CHECK(config_error_of(dir, R"({"format_version": 2, "sources": [)" + kSource + "]}") ==
        "/format_version: format version 2 is not supported (this wavedir reads version 1)");
  CHECK(config_error_of(dir, R"({"format_version": 4294967297, "sources": [)" + kSource + "]}") ==
        "/format_version: format version 4294967297 is not supported (this wavedir reads version 1)");
  CHECK(config_error_of(dir, R"({"sources": [{"file": "a"}]})") == "/sources/0/columns: a source must map at least one column");
  CHECK(config_error_of(dir, R"({"rate_hz": 40, "rate_hz": 50, "sources": [)" + kSource + "]}") ==
        "/rate_hz: duplicate key 'rate_hz' (JSON would keep only the last value)");
  const auto broken = dir.write("broken.json", R"({"sources": [)");
  CHECK_THROWS_WITH(wavedir::io::load_format(broken), Catch::StartsWith(broken + ":1:14: invalid JSON"));
  CHECK(config_error_of(dir, "[1]") == "/: expected an object");
}

TEST_CASE("a column's unit needs a header and must agree with angle_unit and rate_unit", "[io][format][units]") {
  TempDir dir;
  // Without a units row a unit is checked against the header name ("outx(mm)"); a file without
  // a header row has nothing to check it against.
  CHECK(config_error_of(dir, R"J({"sources": [{"file": "a", "columns": [{"source": "y", "canonical": "yaw", "unit": "(rad)"}]}]})J").empty());
  CHECK(config_error_of(dir, R"J({"sources": [{"file": "a", "column_names": ["t", "y"], "columns": [{"source": "y", "canonical": "yaw", "unit": "(rad)"}]}]})J") ==
        "/sources/0/columns/0/unit: cannot be checked: the file has no header row (\"column_names\") and so no units");
  CHECK(config_error_of(dir, R"J({"sources": [{"file": "a", "units_row": true, "time": {"unit": "(us)"}, "quaternion": {"columns": ["a", "b", "c", "d"], "unit": "(au)"}}]})J")
            .empty());
  CHECK(config_error_of(dir, R"J({"sources": [{"file": "a", "time": {"unit": "(us)"}, "columns": [{"source": "x", "canonical": "accel_x"}]}]})J").empty());
  CHECK(config_error_of(dir, R"J({"angle_unit": "deg", "sources": [{"file": "a", "units_row": true, "columns": [{"source": "y", "canonical": "yaw", "unit": "(rad)"}]}]})J") ==
        "/sources/0/columns/0/unit: '(rad)' contradicts \"angle_unit\": \"deg\"");
  CHECK(config_error_of(dir, R"J({"sources": [{"file": "a", "units_row": true, "columns": [{"source": "g", "canonical": "gyro_z", "unit": "(deg.s^-1)"}]}]})J") ==
        "/sources/0/columns/0/unit: '(deg.s^-1)' contradicts \"rate_unit\": \"rad/s\"");
  // A unit wavedir does not classify (here a unit of speed) is still checked against the units row, not against angle_unit.
  CHECK(config_error_of(dir, R"J({"sources": [{"file": "a", "units_row": true, "columns": [{"source": "v", "canonical": "north_vel", "unit": "(m.s^-1)"}]}]})J")
            .empty());
}

TEST_CASE("units compare without spaces and one pair of enclosing brackets", "[io][format][units]") {
  using wavedir::io::same_unit;
  CHECK(same_unit("(deg)", "deg"));
  CHECK(same_unit("[deg]", " (deg) "));
  CHECK(same_unit("(m.s^-2)", "(m.s^-2)"));
  CHECK_FALSE(same_unit("(deg)", "(rad)"));
  CHECK_FALSE(same_unit("(deg.s^-1)", "(deg)"));
  CHECK_FALSE(same_unit("", "(deg)"));
}

TEST_CASE("a missing format file is a ConfigError naming it", "[io][format]") {
  TempDir dir;
  CHECK_THROWS_AS(wavedir::io::load_format(dir.file("none.json")), ConfigError);
  CHECK_THROWS_WITH(wavedir::io::load_format(dir.file("none.json")), Catch::StartsWith(dir.file("none.json") + ": cannot open"));
}
