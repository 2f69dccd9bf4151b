// Format-file extensions for wave-buoy exports: time from UTC calendar columns, a header row
// that begins with the comment character, column names with spaces (docs/formats.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/io/format.hpp"
#include "wavedir/io/log_reader.hpp"

using Catch::Detail::Approx;
using wavedir::ConfigError;
using wavedir::DataError;
using wavedir::test::TempDir;

namespace {

const std::string kSourceDir = WAVEDIR_SOURCE_DIR;

std::vector<std::vector<double>> read_all(wavedir::io::LogReader& reader) {
  std::vector<std::vector<double>> rows;
  std::vector<double> row;
  while (reader.next(row)) rows.push_back(row);
  return rows;
}

}  // namespace

TEST_CASE("CsvReader: a header that begins with the comment character, names with spaces", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("d.csv", "\n# year,month, x (m), y(m)\n# a later comment\n2024,2, 0.5,-1\n");
  wavedir::io::CsvOptions options;
  options.comment = '#';
  options.header_in_comment = true;
  wavedir::io::CsvReader reader(path, options);
  CHECK(reader.header() == std::vector<std::string>{"year", "month", "x (m)", "y(m)"});
  REQUIRE(reader.next());
  CHECK(reader.line() == 4);
  CHECK(reader.number(reader.require_column("x (m)")) == 0.5);
  CHECK_FALSE(reader.next());
  // Without the comment character on the header line it is an error naming the line.
  const auto plain = dir.write("p.csv", "year,month\n2024,2\n");
  CHECK_THROWS_WITH(wavedir::io::CsvReader(plain, options), Catch::Contains(plain + ":1") && Catch::Contains("comment character '#'"));
}

TEST_CASE("calendar time columns give seconds since 1970 (UTC)", "[io][log]") {
  TempDir dir;
  // 1970-01-01 00:00:00.000 is 0; 2000-03-01 is day 11017 (951868800 s); 2024-02-29 12:34:56.789
  // is day 19782: 19782 x 86400 + 45296.789 = 1709210096.789 s; 1969-12-31 23:59:59 is -1 s.
  const auto log = dir.write("d.csv",
                             "y,mo,d,h,mi,s,ms,z\n1970,1,1,0,0,0,0,1\n2000,3,1,0,0,0,0,2\n2024,2,29,12,34,56,789,3\n1969,12,31,23,59,59,0,4\n");
  const auto format = dir.write("f.json", R"({"sources": [{"file": "d.csv",
    "time": {"calendar": {"year": "y", "month": "mo", "day": "d", "hour": "h", "minute": "mi", "second": "s", "millisecond": "ms"}},
    "columns": [{"source": "z", "canonical": "disp_up"}]}]})");
  const auto reader = wavedir::io::open_log(log, format);
  CHECK(reader->columns() == std::vector<std::string>{"time", "disp_up"});
  const auto rows = read_all(*reader);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0][0] == 0.0);
  CHECK(rows[1][0] == 951868800.0);
  CHECK(rows[2][0] == Approx(1709210096.789).margin(1e-6));
  CHECK(rows[3][0] == -1.0);
  CHECK(rows[2][1] == 3.0);
  // A month out of range gives a NaN time (which clean and spectral treat as a bad row).
  const auto bad = dir.write("d.csv", "y,mo,d,h,mi,s,ms,z\n2024,13,1,0,0,0,0,1\n");
  const auto bad_rows = read_all(*wavedir::io::open_log(bad, format));
  REQUIRE(bad_rows.size() == 1);
  CHECK(std::isnan(bad_rows[0][0]));
}

TEST_CASE("calendar and header_in_comment errors name the format file and key", "[io][format]") {
  TempDir dir;
  const auto both = dir.write("a.json", R"({"sources": [{"file": "d.csv", "time": {"column": "t", "calendar": {"year": "y", "month": "m", "day": "d"}},
    "columns": [{"source": "z", "canonical": "disp_up"}]}]})");
  CHECK_THROWS_AS(wavedir::io::load_format(both), ConfigError);
  CHECK_THROWS_WITH(wavedir::io::load_format(both), Catch::Contains("/sources/0/time/calendar") && Catch::Contains("not both"));
  const auto no_day = dir.write("b.json", R"({"sources": [{"file": "d.csv", "time": {"calendar": {"year": "y", "month": "m"}},
    "columns": [{"source": "z", "canonical": "disp_up"}]}]})");
  CHECK_THROWS_WITH(wavedir::io::load_format(no_day), Catch::Contains("/sources/0/time/calendar/day"));
  const auto typo = dir.write("c.json", R"({"sources": [{"file": "d.csv", "time": {"calendar": {"year": "y", "month": "m", "day": "d", "minutes": "mi"}},
    "columns": [{"source": "z", "canonical": "disp_up"}]}]})");
  CHECK_THROWS_WITH(wavedir::io::load_format(typo), Catch::Contains("did you mean 'minute'"));
  const auto no_comment = dir.write("e.json", R"({"sources": [{"file": "d.csv", "header_in_comment": true,
    "columns": [{"source": "z", "canonical": "disp_up"}]}]})");
  CHECK_THROWS_WITH(wavedir::io::load_format(no_comment), Catch::Contains("/sources/0/header_in_comment"));
}

TEST_CASE("spotter-displacement.json reads Spotter's displacement CSV", "[io][log]") {
  TempDir dir;
  const auto log = dir.write("displacement.csv",
                             "# year,month,day,hour,min,sec,msec, x (m), y(m), z(m)\n"
                             "2023,1,5,12,0,0,0, 0.10,-0.20, 0.30\n"
                             "2023,1,5,12,0,0,400, 0.11,-0.21, 0.31\n");
  const auto reader = wavedir::io::open_log(log, kSourceDir + "/configs/formats/spotter-displacement.json");
  CHECK(reader->columns() == std::vector<std::string>{"time", "disp_east", "disp_north", "disp_up"});
  CHECK(reader->rate_hz() == 2.5);
  const auto rows = read_all(*reader);
  REQUIRE(rows.size() == 2);
  // 2023-01-05 is day 19362: 19362 x 86400 + 12 h = 1672920000 s.
  CHECK(rows[0] == std::vector<double>{1672920000.0, 0.10, -0.20, 0.30});
  CHECK(rows[1][0] == Approx(1672920000.4).margin(1e-6));
  CHECK(rows[1][1] == 0.11);  // x is east
  CHECK(rows[1][2] == -0.21);  // y is north
}
