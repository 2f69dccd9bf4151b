// Files that are not what their option names, as a slip of the hand gives them: /dev/zero (a
// device with no size and endless NUL bytes) and a sparse gigabyte (all NUL bytes, made here with
// truncate(2), no disk) as a config, a transects file, a model, a report, a tolerances file or a
// sweep shard's report. Before, each command read the whole of it into memory and grew to
// gigabytes; now the readers are bounded (core/text_file.hpp, io/safetensors.hpp) and every
// command fails at once, with one error naming the file and a flat memory
// (docs/reliability.md "Memory and time on input that is not a log").
#include <catch2/catch.hpp>

#include <unistd.h>

#include <string>
#include <vector>

#include "child_process.hpp"
#include "run_command.hpp"
#include "sanitizers.hpp"
#include "temp_dir.hpp"

using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

constexpr double kMaxSeconds = 1.0;
// The CLI's own footprint is far below; a gigabyte is far above. Under ASan (the CLI is built
// with the tests) its shadow memory and allocator alone take about 60 MB: eval on /dev/zero
// peaked at 65,620 KiB there, against a few MB in Release.
#ifdef WAVEDIR_TEST_UNDER_ASAN
constexpr long kMaxRssKib = 128 * 1024;
#else
constexpr long kMaxRssKib = 64 * 1024;
#endif

struct Case {
  std::string what;
  std::vector<std::string> args;  // "BAD" stands for the file under test
  int exit_code;
  std::string zero_message, sparse_message;  // a fragment of stderr for /dev/zero, for the sparse file
};

void check_fails_fast(const Case& c, const std::string& bad, const std::string& message, const TempDir& logs,
                      long max_rss_kib = kMaxRssKib) {
  std::vector<std::string> args = {"--log-level", "error"};
  for (const auto& a : c.args) args.push_back(a == "BAD" ? bad : a);
  INFO(c.what << " = " << bad);
  const pid_t pid = wavedir::test::spawn_wavedir(args, logs.file("out.txt"), logs.file("err.txt"));
  const auto end = wavedir::test::wait_child(pid, 30.0);
  const std::string err = wavedir::test::read_text(logs.file("err.txt"));
  INFO("stderr: " << err << "seconds: " << end.seconds << ", peak resident set: " << end.max_rss_kib << " KiB");
  REQUIRE(end.exited);
  CHECK(end.exit_code == c.exit_code);
  CHECK_THAT(err, Catch::Contains(bad) && Catch::Contains(message));
  CHECK(err.find("internal error") == std::string::npos);
  CHECK(end.seconds < kMaxSeconds);
  CHECK(end.max_rss_kib < max_rss_kib);
  CHECK(wavedir::test::read_text(logs.file("out.txt")).empty());
}

}  // namespace

TEST_CASE("/dev/zero and a sparse gigabyte as a config, transects, model, report or tolerances fail in a second, flat memory",
          "[e2e][bounded]") {
  TempDir dir, logs;
  const std::string sparse = dir.write("sparse.bin", "");
  REQUIRE(::truncate(sparse.c_str(), 1L << 30) == 0);
  const std::string log = source_path("tests/bad-inputs/transects-duplicate-key/c.csv");
  const std::string report = source_path("tests/regression/baselines/window.json");
  const std::string report_copy = logs.write("baseline.json", wavedir::test::read_text(report));  // one file is one input
  const std::string out = dir.file("out.csv");
  const std::string config_too_large = "more than the 16 MiB a config file may have (1073741824 bytes)";
  const std::vector<Case> cases = {
      {"--config", {"check", "--config", "BAD"}, 2, "not a text file (a NUL byte at offset 0)", config_too_large},
      {"--transects", {"segment", "--input", log, "--transects", "BAD", "--out", out}, 2, "not a text file",
       "more than the 16 MiB a transects file may have"},
      {"--model", {"predict", "--model", "BAD", "--input", log, "--out", out}, 1,
       "not a safetensors file: header length 0", "not a safetensors file: header length 0"},
      {"check --new", {"check", "--new", "BAD", "--baseline", report}, 1, "not a text file",
       "more than the 256 MiB a report may have"},
      {"check --baseline", {"check", "--new", report, "--baseline", "BAD"}, 1, "not a text file",
       "more than the 256 MiB a report may have"},
      {"check --tolerances", {"check", "--new", report, "--baseline", report_copy, "--tolerances", "BAD"}, 2, "not a text file",
       "more than the 16 MiB a tolerances file may have"},
  };
  for (const auto& c : cases) {
    check_fails_fast(c, "/dev/zero", c.zero_message, logs);
    check_fails_fast(c, sparse, c.sparse_message, logs);
  }
  CHECK_FALSE(wavedir::test::file_exists(out));
}

TEST_CASE("a sweep shard whose report is a sparse file fails sweep merge in a second, flat memory, leaving nothing",
          "[e2e][bounded][sweep]") {
  TempDir dir, logs;
  // Over the reports' bound (256 MiB), and under it: refused by its size, then by its first block.
  for (const long bytes : {1L << 30, 100L << 20}) {
    const std::string shard = dir.file("shard-" + std::to_string(bytes));
    const std::string report = dir.write("shard-" + std::to_string(bytes) + "/sweep.json", "");
    REQUIRE(::truncate(report.c_str(), bytes) == 0);
    const std::string expected = bytes == (1L << 30) ? "more than the 256 MiB a report may have" : "not a text file (a NUL byte at offset 0)";
    check_fails_fast({"sweep merge shard", {"sweep", "merge", "--out", dir.file("merged"), shard}, 1, expected, expected}, report,
                     expected, logs);
    CHECK_FALSE(wavedir::test::file_exists(dir.file("merged")));
  }
}

TEST_CASE("/dev/zero, a sparse gigabyte and a file with no line break as a log fail in a second, flat memory",
          "[e2e][bounded]") {
  TempDir dir, logs;
  const std::string sparse = dir.write("sparse.bin", "");
  REQUIRE(::truncate(sparse.c_str(), 1L << 30) == 0);
  // Text, but one "line" of 17 MiB: no log has such a line (the readers stop at 16 MiB).
  const std::string unbroken = dir.write("unbroken.csv", std::string(17u << 20, 'a'));
  const std::string model = source_path("tests/bad-inputs/checkpoint-other-n/m.safetensors");
  const std::string out = dir.file("out.csv"), report = dir.file("out.json");
  const std::string transects = logs.write("transects.json", "[[0, 10]]");
  const std::vector<Case> cases = {
      {"clean --input", {"clean", "--input", "BAD", "--out", out}, 1, "not a text file", "not a text file"},
      // With manual transects segment reads its input once, as it reads a device or a FIFO.
      {"segment --input", {"segment", "--input", "BAD", "--transects", transects, "--out", out}, 1, "not a text file",
       "not a text file"},
      {"spectral --input", {"spectral", "--input", "BAD", "--report", report}, 1, "not a text file", "not a text file"},
      {"predict --input", {"predict", "--model", model, "--input", "BAD", "--out", out}, 1, "not a text file",
       "not a text file"},
      {"eval --data", {"eval", "--model", model, "--data", "BAD", "--report", report}, 1, "not a text file", "not a text file"},
  };
  for (const auto& c : cases) {
    check_fails_fast(c, "/dev/zero", c.zero_message, logs);
    check_fails_fast(c, sparse, c.sparse_message, logs);
    // The line is read up to its bound (16 MiB, held twice while the buffer doubles; more under
    // ASan's shadow memory), never further: bounded by the line bound, not by the file.
    check_fails_fast(c, unbroken, "a line longer than 16 MiB", logs, 4 * 64 * 1024);
  }
  CHECK_FALSE(wavedir::test::file_exists(out));
  CHECK_FALSE(wavedir::test::file_exists(report));
}
