// Held-back output rows (clean's slow runs): bounded memory, the same bytes as writing them
// directly, and a run as long as the log held without holding it in memory.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "temp_dir.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/pending_rows.hpp"
#include "wavedir/io/csv.hpp"

using namespace wavedir;
using namespace wavedir::data;

TEST_CASE("held rows come out in order, formatted as CsvWriter writes them, from memory and from the file", "[clean]") {
  test::TempDir dir;
  const auto out = dir.file("out.csv");
  io::CsvWriter writer(out, {"a", "b", "c"});
  PendingRows held(out, 16);  // 16 bytes: the second row already goes to the temporary file
  const double first[] = {0.5, -2.0};
  held.add("1", first, 2);  // "1,0.5,-2"
  CHECK_FALSE(held.spilled());
  const double second[] = {3.0, 0.25, 1e300};
  held.add("", second, 3);  // "3,0.25,1e+300"
  CHECK(held.spilled());
  CHECK(held.rows() == 2);
  held.clear();  // forgotten: neither row reaches the output
  CHECK_FALSE(held.spilled());
  CHECK(held.rows() == 0);
  const double third[] = {7.0};
  held.add("x,y", third, 1);
  held.add("", second, 3);
  CHECK(held.spilled());
  held.flush_to(writer);
  CHECK(held.rows() == 0);
  writer.row_after_text("9,9", first, 1);
  writer.commit();
  CHECK(test::read_text(out) == "a,b,c\nx,y,7\n3,0.25,1e+300\n9,9,0.5\n");
  // The temporary file was unlinked when created: only the output is in the folder.
  CHECK(dir.entries() == std::vector<std::string>{"out.csv"});
}

namespace {

// 60,000 rows at 8 Hz at 0.05 m/s (slow), a 10 s gap (the speed average does not reach across
// it), then 100 rows at 1 m/s. Constant attitude, so every row's derived columns are the same.
std::string write_long_slow_log(const test::TempDir& dir) {
  const auto path = dir.file("raw.csv");
  io::CsvWriter w(path, {"time", "roll", "pitch", "yaw", "north_vel", "east_vel"});
  for (int i = 0; i < 60100; ++i) {
    const double t = i / 8.0 + (i >= 60000 ? 10.0 : 0.0);
    w.row(std::vector<double>{t, 0.1, -0.2, 1.0, i < 60000 ? 0.05 : 1.0, 0.0});
  }
  w.commit();
  return path;
}

CleanConfig long_run_config(double min_duration_s) {
  CleanConfig c = clean_binder().read(params::with_defaults(clean_section(), nlohmann::json::object()));
  c.stationary.min_duration_s = min_duration_s;
  c.min_kept_share = 0.0;  // dropping the run keeps 100 of 60,100 rows, and that is the point here
  c.spike.channels.clear();  // the log has none of them
  return c;
}

}  // namespace

TEST_CASE("clean: a slow run longer than the memory for held rows is kept or dropped whole", "[clean]") {
  test::TempDir dir;
  const auto raw = write_long_slow_log(dir);
  // Each held row is about 150 bytes, so the 60,000-row run (7,500 s) goes past the 4 MiB
  // held in memory.
  SECTION("shorter than min_duration_s: kept, every row as it would have been written") {
    const auto r = clean_log(raw, "", dir.file("clean.csv"), long_run_config(1e9));
    CHECK(r.rows_out == 60100);
    CHECK(r.dropped.at("stationary") == 0);
    CHECK(r.pieces == 2);
    CHECK(r.duration_out_s == 7499.875 + 12.375);
    std::string derived;
    for (double v : {std::sin(1.0), std::cos(1.0), std::sin(0.1), std::cos(0.1), std::sin(-0.2), std::cos(-0.2)}) {
      derived += ',';
      io::append_number(derived, v);
    }
    std::string expected = "time,roll,pitch,yaw,north_vel,east_vel,yaw_sine,yaw_cosine,roll_sine,roll_cosine,pitch_sine,pitch_cosine,piece\n";
    for (int i = 0; i < 60100; ++i) {
      io::append_number(expected, i / 8.0 + (i >= 60000 ? 10.0 : 0.0));
      expected += i < 60000 ? ",0.1,-0.2,1,0.05,0" : ",0.1,-0.2,1,1,0";
      expected += derived + (i < 60000 ? ",0\n" : ",1\n");
    }
    CHECK(test::read_text(dir.file("clean.csv")) == expected);
  }
  SECTION("lasting min_duration_s after 5,000 s held: dropped, and the output goes on as if never held") {
    const auto r = clean_log(raw, "", dir.file("clean.csv"), long_run_config(5000.0));
    CHECK(r.rows_out == 100);
    CHECK(r.dropped.at("stationary") == 60000);
    CHECK(r.pieces == 1);
    CHECK(r.duration_out_s == 12.375);
    const auto text = test::read_text(dir.file("clean.csv"));
    CHECK(text.substr(text.find('\n') + 1, 8) == "7510,0.1");  // the first fast row, piece 0
    CHECK(text.substr(text.size() - 3) == ",0\n");
  }
  CHECK(dir.entries() == std::vector<std::string>{"clean.csv", "raw.csv"});
}
