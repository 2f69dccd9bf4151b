// read_text_file: configs, transects, tolerances, reports and trial files are read whole, so
// the reader bounds them: a file that is not text fails at its first block, one larger than its
// kind may be fails before it is read (a regular file) or at the block that passes the bound
// (a stream, which has no size); the error is the caller's kind (exit 2 or 1).
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/text_file.hpp"

using namespace wavedir;

namespace {

std::string error_of(const std::string& path, std::size_t max_bytes, TextFileRole role, int expected_exit) {
  try {
    read_text_file(path, max_bytes, "config file", role);
  } catch (const Error& e) {
    CHECK(e.exit_code() == expected_exit);
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("read_text_file returns a text file whole, across blocks", "[core][text_file]") {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "{\"line\": " + std::to_string(i) + "}\n";  // 300 KB: several blocks
  const auto path = dir.write("t.json", text);
  CHECK(read_text_file(path, kConfigTextMaxBytes, "config file", TextFileRole::Config) == text);
  CHECK(read_text_file(dir.write("empty.json", ""), kConfigTextMaxBytes, "config file", TextFileRole::Config).empty());
  CHECK(read_text_file(path, text.size(), "config file", TextFileRole::Config) == text);  // the bound is inclusive
}

TEST_CASE("read_text_file refuses a file with a NUL byte, at its first block or later", "[core][text_file]") {
  test::TempDir dir;
  const auto early = dir.write("early.json", std::string("{\"a\":\0 1}", 9));
  CHECK(error_of(early, kConfigTextMaxBytes, TextFileRole::Config, 2) == early + ": not a text file (a NUL byte at offset 5)");
  const auto late = dir.write("late.json", std::string(70000, ' ') + std::string(1, '\0'));
  CHECK(error_of(late, kConfigTextMaxBytes, TextFileRole::Data, 1) == late + ": not a text file (a NUL byte at offset 70000)");
  // /dev/zero: a device without a size, all NUL bytes; refused at its first block.
  CHECK(error_of("/dev/zero", kConfigTextMaxBytes, TextFileRole::Config, 2) == "/dev/zero: not a text file (a NUL byte at offset 0)");
}

TEST_CASE("read_text_file refuses a regular file over the bound before reading it", "[core][text_file]") {
  test::TempDir dir;
  // A sparse gigabyte: no disk and no time to make, all NUL bytes; its size refuses it first.
  const auto sparse = dir.write("sparse.json", "");
  REQUIRE(::truncate(sparse.c_str(), 1L << 30) == 0);
  const auto start = std::chrono::steady_clock::now();
  CHECK(error_of(sparse, kConfigTextMaxBytes, TextFileRole::Config, 2) ==
        sparse + ": more than the 16 MiB a config file may have (1073741824 bytes)");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::milliseconds(100));
  const auto text = dir.write("big.json", std::string(1000, ' '));
  CHECK(error_of(text, 999, TextFileRole::Data, 1) == text + ": more than the 999 bytes a config file may have (1000 bytes)");
}

TEST_CASE("read_text_file refuses a stream over the bound at the block that passes it", "[core][text_file]") {
  ::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  // A writer that never stops (text, no NUL byte), until the reader closes the pipe.
  std::thread writer([fd = fds[1]] {
    const std::string block(1 << 16, 'x');
    while (::write(fd, block.data(), block.size()) > 0) {
    }
    ::close(fd);
  });
  const std::string path = "/dev/fd/" + std::to_string(fds[0]);
  const std::string message = error_of(path, std::size_t{1} << 20, TextFileRole::Config, 2);
  ::close(fds[0]);
  writer.join();
  CHECK_THAT(message, Catch::StartsWith(path + ": more than the 1 MiB a config file may have (at least "));
}

TEST_CASE("read_text_file names a file it cannot open", "[core][text_file]") {
  test::TempDir dir;
  CHECK(error_of(dir.file("none.json"), kConfigTextMaxBytes, TextFileRole::Config, 2) ==
        dir.file("none.json") + ": cannot open the file (No such file or directory)");
}
