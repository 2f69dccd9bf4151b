#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/io/csv.hpp"

using wavedir::DataError;
using wavedir::io::CsvOptions;
using wavedir::io::CsvReader;
using wavedir::io::CsvWriter;
using wavedir::test::TempDir;

namespace {

// The message of the DataError that `action` throws ("" when it throws nothing).
template <typename Action>
std::string data_error_of(Action action) {
  try {
    action();
  } catch (const DataError& error) {
    return error.what();
  }
  return "";
}

std::vector<std::vector<double>> read_all(CsvReader& reader) {
  std::vector<std::vector<double>> rows;
  while (reader.next()) {
    std::vector<double> row;
    for (std::size_t c = 0; c < reader.field_count(); ++c) row.push_back(reader.number(static_cast<int>(c)));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("CsvReader reads header, fields and numbers with their line numbers", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("a.csv", "time,x, y \n0,1.5,-2\n\n0.25, 3e2 ,+4\n");
  CsvReader reader(path);
  CHECK(reader.header() == std::vector<std::string>{"time", "x", "y"});
  CHECK(reader.column_index("y") == 2);
  CHECK(reader.column_index("z") == -1);
  REQUIRE(reader.next());
  CHECK(reader.line() == 2);
  CHECK(reader.number(1) == 1.5);
  CHECK(reader.number(2) == -2.0);
  REQUIRE(reader.next());
  CHECK(reader.line() == 4);  // the blank line 3 is skipped but counted
  CHECK(reader.field(1) == "3e2");
  CHECK(reader.number(1) == 300.0);
  CHECK(reader.number(2) == 4.0);
  CHECK_FALSE(reader.next());
  CHECK_FALSE(reader.next());
}

TEST_CASE("CsvReader reads nan, NaN, inf, -inf and empty cells", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("a.csv", "a,b,c,d,e\nnan,NaN,inf,-inf,\n");
  CsvReader reader(path);
  REQUIRE(reader.next());
  CHECK(std::isnan(reader.number(0)));
  CHECK(std::isnan(reader.number(1)));
  CHECK(reader.number(2) == std::numeric_limits<double>::infinity());
  CHECK(reader.number(3) == -std::numeric_limits<double>::infinity());
  CHECK(std::isnan(reader.number(4)));
}

TEST_CASE("CsvReader::numbers_of converts the columns it is given as number() does, by column number", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("a.csv", "a,b,c,d\n1.5,2.5,-3,4e2\n 1.5 , 7 ,+3,\"8\"\n,nan,inf,-inf\n1,1e999,2,3\n1,y,x,4\n");
  CsvReader reader(path);
  const std::vector<int> columns = {3, 0, 1};  // any order, any subset
  while (reader.next()) {
    double row[4] = {-1, -1, -1, -1};
    if (reader.line() == 6) {
      // The first bad cell in the order given is the error, as number() words it.
      const std::string expected = data_error_of([&] { reader.number(1); });
      CHECK(expected == path + ":6:2: non-numeric value 'y' in column 'b'");
      CHECK(data_error_of([&] { reader.numbers_of(columns, row); }) == expected);
      CHECK(data_error_of([&] { reader.numbers_of({2, 1}, row); }) == path + ":6:3: non-numeric value 'x' in column 'c'");
      continue;
    }
    reader.numbers_of(columns, row);
    for (const int c : columns) {
      const double expected = reader.number(c);
      CHECK((std::isnan(expected) ? std::isnan(row[c]) : row[c] == expected));
    }
    CHECK(row[2] == -1);  // not asked for: untouched
  }
  CHECK_THROWS_AS(reader.numbers_of({4}, nullptr), std::out_of_range);
}

TEST_CASE("CsvReader::numbers with unused columns checks their cells as number() does", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("a.csv", "a,b,c,d\n1.5,2.5,-3,4e2\n1.5, 7 ,+3,\"8\"\n1,nan,inf,-inf\n1,1e999,2,3\n1,2,x,4\n");
  CsvReader reader(path);
  const std::vector<unsigned char> used = {1, 0, 0, 0};
  double row[4];
  REQUIRE(reader.next());
  reader.numbers(row, 4, used);
  CHECK(row[0] == 1.5);  // used: its value
  CHECK(row[1] == 0.0);  // plain and unused: checked, not converted
  CHECK(row[2] == 0.0);
  CHECK(row[3] == 0.0);
  REQUIRE(reader.next());
  reader.numbers(row, 4, used);  // not plain: converted, as number() does
  CHECK(row[1] == 7.0);
  CHECK(row[2] == 3.0);
  CHECK(row[3] == 8.0);
  REQUIRE(reader.next());
  reader.numbers(row, 4, used);  // non-finite cells keep their value, so a caller still sees them
  CHECK(std::isnan(row[1]));
  CHECK(row[2] == std::numeric_limits<double>::infinity());
  CHECK(row[3] == -std::numeric_limits<double>::infinity());
  REQUIRE(reader.next());
  reader.numbers(row, 4, used);
  CHECK(row[1] == std::numeric_limits<double>::infinity());  // out of range: as strtod reads it
  REQUIRE(reader.next());
  CHECK(data_error_of([&] { reader.numbers(row, 4, used); }) == path + ":6:3: non-numeric value 'x' in column 'c'");
  CHECK_THROWS_AS(reader.numbers(row, 4, std::vector<unsigned char>(3, 1)), std::out_of_range);
}

TEST_CASE("CsvReader with sha256 hashes the file's bytes as it reads them", "[io][csv]") {
  TempDir dir;
  // Over three 1 MiB read chunks, so that the hash spans refills; and a file read only in part.
  std::string text = "\xEF\xBB\xBFtime,x\r\n";
  for (int i = 0; text.size() < (std::size_t{3} << 20); ++i) text += std::to_string(i) + ",0.125\r\n\n";
  const auto path = dir.write("a.csv", text);
  CsvOptions options;
  options.sha256 = true;
  {
    CsvReader reader(path, options);
    std::int64_t rows = 0;
    while (reader.next()) ++rows;
    CHECK(rows > 100000);
    CHECK(reader.sha256_hex() == wavedir::sha256_file_hex(path));
    CHECK(reader.sha256_hex() == wavedir::sha256_file_hex(path));  // the same when asked again
  }
  {
    CsvReader reader(path, options);
    REQUIRE(reader.next());
    CHECK(reader.sha256_hex() == wavedir::sha256_file_hex(path));  // the rest is read for it
    CHECK_FALSE(reader.next());
  }
  CHECK(CsvReader(path).sha256_hex().empty());  // not asked for
}

TEST_CASE("CsvReader refuses a file with a NUL byte in its first MiB, though it reads in smaller pieces", "[io][csv]") {
  TempDir dir;
  std::string text = "time,x\n";
  while (text.size() < (std::size_t{2} << 20)) text += "1.25,2.5\n";
  for (const std::size_t at : {std::size_t{10}, std::size_t{300} << 10, (std::size_t{1} << 20) - 1}) {
    std::string bad = text;
    bad[at] = '\0';
    const auto path = dir.write("bad.csv", bad);
    CHECK(data_error_of([&] { CsvReader reader(path); }) == path + ": not a text file; use --format with a binary format (docs/formats.md)");
  }
  // Past the first MiB it is a bad cell like any other.
  std::string late = text;
  late[(std::size_t{1} << 20) + 3] = '\0';
  const auto path = dir.write("late.csv", late);
  CsvReader reader(path);
  CHECK_THAT(data_error_of([&] {
               while (reader.next()) reader.number(0), reader.number(1);
             }),
             Catch::Contains("non-numeric value"));
}

TEST_CASE("CsvReader handles CRLF, a missing final newline, a BOM and quoted names", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("a.csv", "\xEF\xBB\xBF\"time\",x\r\n1,2\r\n3,4");
  CsvReader reader(path);
  CHECK(reader.header() == std::vector<std::string>{"time", "x"});
  CHECK(read_all(reader) == std::vector<std::vector<double>>{{1, 2}, {3, 4}});
}

TEST_CASE("CsvReader options: separator, banner lines, units row, comments", "[io][csv]") {
  TempDir dir;
  const auto path = dir.write("a.txt", "banner one\nbanner two\nt\tv\n(s)\t(m)\n# a comment\n1\t2\n");
  CsvOptions options;
  options.separator = '\t';
  options.skip_lines = 2;
  options.units_row = true;
  options.comment = '#';
  CsvReader reader(path, options);
  CHECK(reader.header() == std::vector<std::string>{"t", "v"});
  REQUIRE(reader.next());
  CHECK(reader.line() == 6);
  CHECK(reader.number(1) == 2.0);
}

TEST_CASE("CsvReader keeps lines that straddle its 1 MiB read chunks and lines longer than a chunk", "[io][csv]") {
  TempDir dir;
  std::string text = "a,b\n";
  const int rows = 200000;  // about 2.6 MB: several chunk boundaries
  for (int i = 0; i < rows; ++i) text += std::to_string(i) + "," + std::to_string(i * 0.5) + "\n";
  const std::string long_name(3 << 20, 'x');  // a 3 MiB cell forces the buffer to grow
  text += long_name + ",1\n";
  const auto path = dir.write("big.csv", text);
  CsvReader reader(path);
  for (int i = 0; i < rows; ++i) {
    REQUIRE(reader.next());
    REQUIRE(reader.number(0) == i);
    REQUIRE(reader.number(1) == i * 0.5);
  }
  REQUIRE(reader.next());
  CHECK(reader.field(0).size() == long_name.size());
  CHECK(reader.line() == rows + 2);
  CHECK_FALSE(reader.next());
}

TEST_CASE("CsvReader errors name the file, line and column", "[io][csv]") {
  TempDir dir;

  SECTION("cannot open") {
    const auto missing = dir.file("missing.csv");
    CHECK_THAT(data_error_of([&] { CsvReader reader(missing); }), Catch::StartsWith(missing + ": cannot open"));
  }
  SECTION("CR-only line endings are named as such, not as duplicate columns") {
    const auto path = dir.write("mac.csv", "time,yaw\r0,1\r0.1,1\r");
    CHECK_THAT(data_error_of([&] { CsvReader reader(path); }),
               Catch::StartsWith(path + ":1: lines end with a carriage return alone"));
  }
  SECTION("empty file") {
    const auto path = dir.write("empty.csv", "");
    CHECK(data_error_of([&] { CsvReader reader(path); }) == path + ": empty file");
    const auto blank = dir.write("blank.csv", "\n  \n");
    CHECK(data_error_of([&] { CsvReader reader(blank); }) == blank + ": empty file");
  }
  SECTION("missing column, with a suggestion") {
    const auto path = dir.write("a.csv", "time,yaw\n1,2\n");
    CsvReader reader(path);
    CHECK(data_error_of([&] { reader.require_column("yaww"); }) == path + ":1: missing column 'yaww' (did you mean 'yaw'?)");
    CHECK(data_error_of([&] { reader.require_column("roll"); }) == path + ":1: missing column 'roll'");
    CHECK(reader.require_column("yaw") == 1);
  }
  SECTION("non-numeric cell names line, column and column name") {
    const auto path = dir.write("a.csv", "time,yaw\n1,2\n2,abc\n");
    CsvReader reader(path);
    REQUIRE(reader.next());
    REQUIRE(reader.next());
    CHECK(reader.number(0) == 2.0);
    CHECK(data_error_of([&] { reader.number(1); }) == path + ":3:2: non-numeric value 'abc' in column 'yaw'");
  }
  SECTION("trailing garbage after a number is non-numeric") {
    const auto path = dir.write("a.csv", "x\n1.5m\n");
    CsvReader reader(path);
    REQUIRE(reader.next());
    CHECK_THAT(data_error_of([&] { reader.number(0); }), Catch::Contains(":2:1: non-numeric value '1.5m'"));
  }
  SECTION("wrong number of fields") {
    const auto path = dir.write("a.csv", "a,b,c\n1,2,3\n1,2\n");
    CsvReader reader(path);
    REQUIRE(reader.next());
    CHECK(data_error_of([&] { reader.next(); }) == path + ":3: expected 3 fields, found 2");
  }
  SECTION("duplicate column") {
    const auto path = dir.write("a.csv", "a,b,a\n");
    CHECK(data_error_of([&] { CsvReader reader(path); }) == path + ":1:3: duplicate column 'a'");
  }
}

TEST_CASE("append_number gives the shortest text that reads back to the same double", "[io][csv]") {
  const std::vector<double> values = {0.1, 1.0 / 3.0, -2.5e-310, 1e300, 123456789.0, -0.0, 40.0};
  for (double value : values) {
    std::string text;
    wavedir::io::append_number(text, value);
    CHECK(std::strtod(text.c_str(), nullptr) == value);
    CHECK(text.size() <= 24);
  }
  std::string text;
  wavedir::io::append_number(text, 0.1);
  CHECK(text == "0.1");
  text.clear();
  wavedir::io::append_number(text, 3.0);
  CHECK(text == "3");
  text.clear();
  wavedir::io::append_number(text, std::nan(""));
  text += ',';
  wavedir::io::append_number(text, std::numeric_limits<double>::infinity());
  text += ',';
  wavedir::io::append_number(text, -std::numeric_limits<double>::infinity());
  CHECK(text == "nan,inf,-inf");
}

TEST_CASE("CsvWriter writes atomically and its output reads back exactly", "[io][csv]") {
  TempDir dir;
  const auto path = dir.file("out.csv");
  const std::vector<std::vector<double>> rows = {{0.0, 0.1, -1e-20}, {1.0 / 3.0, std::nan(""), 2.0}};
  {
    CsvWriter writer(path, {"time", "x", "y"});
    for (const auto& row : rows) writer.row(row);
    CHECK_FALSE(wavedir::test::file_exists(path));
    writer.commit();
  }
  CHECK(wavedir::test::read_text(path) == "time,x,y\n0,0.1,-1e-20\n0.3333333333333333,nan,2\n");
  CsvReader reader(path);
  const auto back = read_all(reader);
  REQUIRE(back.size() == 2);
  CHECK(back[0] == rows[0]);
  CHECK(back[1][0] == rows[1][0]);
  CHECK(std::isnan(back[1][1]));
}

TEST_CASE("CsvWriter left without commit leaves no file and refuses a wrong row size", "[io][csv]") {
  TempDir dir;
  {
    CsvWriter writer(dir.file("out.csv"), {"a", "b"});
    writer.row({1.0, 2.0});
    CHECK_THROWS_AS(writer.row({1.0}), std::invalid_argument);
  }
  CHECK(dir.entries().empty());
  CHECK_THROWS_AS(CsvWriter(dir.file("x.csv"), {"a,b"}), std::invalid_argument);
  CHECK(dir.entries().empty());
}
