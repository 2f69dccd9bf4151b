#include <catch2/catch.hpp>

#include <string>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/io/atomic_file.hpp"

using wavedir::DataError;
using wavedir::io::AtomicFile;
using wavedir::test::TempDir;

TEST_CASE("AtomicFile writes to a hidden temp file in the target folder and renames on commit", "[io][atomic]") {
  TempDir dir;
  const std::string target = dir.file("out.csv");
  AtomicFile file(target);
  file.write("hello ");
  file.write(std::string_view("world"));
  CHECK_FALSE(wavedir::test::file_exists(target));
  REQUIRE(wavedir::test::file_exists(file.temp_path()));
  CHECK(file.temp_path().rfind(dir.path() + "/.out.csv.", 0) == 0);
  file.commit();
  CHECK(wavedir::test::read_text(target) == "hello world");
  CHECK(dir.entries() == std::vector<std::string>{"out.csv"});
}

TEST_CASE("AtomicFile destroyed without commit leaves nothing behind and keeps the old file", "[io][atomic]") {
  TempDir dir;
  const std::string target = dir.write("out.txt", "previous");
  {
    AtomicFile file(target);
    file.write("partial");
  }
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
  CHECK(wavedir::test::read_text(target) == "previous");
}

TEST_CASE("AtomicFile replaces an existing file on commit", "[io][atomic]") {
  TempDir dir;
  const std::string target = dir.write("out.txt", "previous");
  wavedir::io::write_file_atomic(target, "new");
  CHECK(wavedir::test::read_text(target) == "new");
  CHECK(dir.entries().size() == 1);
}

TEST_CASE("AtomicFile moves keep exactly one owner of the temp file", "[io][atomic]") {
  TempDir dir;
  AtomicFile first(dir.file("a.txt"));
  AtomicFile second(std::move(first));
  second.write("x");
  second.commit();
  CHECK(wavedir::test::read_text(dir.file("a.txt")) == "x");
  CHECK(dir.entries() == std::vector<std::string>{"a.txt"});
}

TEST_CASE("AtomicFile names the target when its folder does not exist", "[io][atomic]") {
  TempDir dir;
  const std::string target = dir.file("missing/out.txt");
  try {
    AtomicFile file(target);
    FAIL("expected a DataError");
  } catch (const DataError& error) {
    CHECK_THAT(error.what(), Catch::Contains(target) && Catch::Contains("cannot create"));
  }
}

TEST_CASE("AtomicFile refuses a second commit", "[io][atomic]") {
  TempDir dir;
  AtomicFile file(dir.file("a.txt"));
  file.commit();
  CHECK_THROWS_AS(file.commit(), DataError);
  CHECK_THROWS_AS(file.write("late"), DataError);
}

TEST_CASE("read_file returns the bytes and names a missing path", "[io][atomic]") {
  TempDir dir;
  std::string binary("a\0b\r\n", 5);
  const std::string path = dir.write("bytes.bin", binary);
  CHECK(wavedir::io::read_file(path) == binary);
  CHECK_THROWS_WITH(wavedir::io::read_file(dir.file("nope")), Catch::Contains(dir.file("nope")) && Catch::Contains("cannot open"));
}
