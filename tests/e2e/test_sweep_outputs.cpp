// What a sweep leaves in its output folder when it cannot finish, and how large a sweep may
// be: a grid above sweep.max_points is refused before any work; the plan of a large grid
// answers SIGINT and SIGTERM within a second; a failed sweep or sweep merge removes the folders
// it made (its finished trials stay, for a rerun); and a second sweep on a folder that one is
// writing is refused at once instead of building the same window set beside it.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

// sweep.grid=... with 100 x 100 x 100 = 10^6 configurations of valid values.
std::string million_grid() {
  std::string axis;
  for (int v = 2; v < 102; ++v) axis += (axis.empty() ? "" : ", ") + std::to_string(v);
  return "sweep.grid={\"window.n\": [" + axis + "], \"train.epochs\": [" + axis + "], \"train.batch_size\": [" + axis + "]}";
}

// The names in `folder`, hidden ones included, sorted.
std::vector<std::string> entries(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("a grid above sweep.max_points is refused at once, exit 2, and nothing is created", "[e2e][sweep]") {
  TempDir dir;
  // Any file passes as the logs: the grid is refused before they are read.
  const std::string any_file = source_path("configs/sweep/smoke.json");
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_wavedir("sweep --set '" + million_grid() + "' --input " + any_file + " --out " + dir.file("out"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/sweep/grid: 1000000 configurations (100 x 100 x 100), more than sweep.max_points = 1000"));
  CHECK(dir.entries().empty());
}

TEST_CASE("the plan of a large grid answers SIGINT and SIGTERM within a second and holds the folder against a second sweep",
          "[e2e][sweep][interrupt]") {
  TempDir dir, logs;
  const std::string any_file = source_path("configs/sweep/paper-table2.json");  // not the --config: one file, one input
  for (const int sig : {SIGINT, SIGTERM}) {
    INFO((sig == SIGINT ? "SIGINT" : "SIGTERM"));
    const std::string out = dir.file("out");
    // Raised knowingly: 10^6 configurations take far longer than a second to plan.
    const pid_t pid = wavedir::test::spawn_wavedir(
        {"--log-level", "error", "sweep", "--set", million_grid(), "--set",
         "sweep.max_points=1000000", "--input", any_file, "--out", out},
        logs.file("out.txt"), logs.file("err.txt"));
    // Planning by now (the output folder and its lock exist before the plan).
    for (int i = 0; i < 200 && !wavedir::test::file_exists(out + "/.wavedir.lock"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    // A second sweep on the same folder is refused while the first holds it, and adds nothing.
    const auto second = run_wavedir("sweep --config " + source_path("configs/sweep/smoke.json") + " --input " + any_file +
                                    " --out " + out);
    CHECK(second.exit_code == 1);
    CHECK_THAT(second.err, Catch::Contains("another wavedir sweep is writing " + out));
    CHECK(entries(out) == std::vector<std::string>{".wavedir.lock"});

    const auto signalled = std::chrono::steady_clock::now();
    ::kill(pid, sig);
    const auto end = wavedir::test::wait_child(pid, 10.0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
    REQUIRE(end.exited);
    CHECK(end.exit_code == 130);
    CHECK(seconds < 1.0);
    CHECK_THAT(wavedir::test::read_text(logs.file("err.txt")), Catch::Contains("interrupted"));
    // The folder it made is gone with its lock.
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("a sweep whose output folder another process has locked is refused, exit 1, the folder untouched", "[e2e][sweep]") {
  TempDir dir;
  const std::string out = dir.file("out");
  fs::create_directories(out);
  const int fd = ::open((out + "/.wavedir.lock").c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  const auto r = run_wavedir("sweep --config " + source_path("configs/sweep/smoke.json") + " --input " +
                             source_path("configs/sweep/paper-table2.json") + " --out " + out);
  ::close(fd);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("another wavedir sweep is writing " + out + " (it holds " + out + "/.wavedir.lock)"));
  CHECK(entries(out) == std::vector<std::string>{".wavedir.lock"});
  // sweep merge into it too.
  fs::create_directories(dir.file("shard"));
  const int again = ::open((out + "/.wavedir.lock").c_str(), O_RDWR);
  REQUIRE(::flock(again, LOCK_EX | LOCK_NB) == 0);
  const auto m = run_wavedir("sweep merge --out " + out + " " + dir.file("shard"));
  ::close(again);
  CHECK(m.exit_code == 1);
  CHECK_THAT(m.err, Catch::Contains("another wavedir sweep is writing " + out));
}

TEST_CASE("a sweep that fails on its data leaves no folder it made: not --out, not trials/ or windows/", "[e2e][sweep]") {
  TempDir dir;
  // A JSON file is no segmented log: windowing it fails when the first trial needs it.
  const std::string not_a_log = source_path("configs/sweep/paper-table2.json");
  const std::string args = "sweep --config " + source_path("configs/sweep/smoke.json") + " --set train.epochs=1 --input " +
                           not_a_log + " --out ";
  auto r = run_wavedir(args + dir.file("new"));
  CHECK(r.exit_code == 1);
  CHECK_FALSE(fs::exists(dir.file("new")));
  // An existing, empty --out stays empty.
  fs::create_directories(dir.file("empty"));
  r = run_wavedir(args + dir.file("empty"));
  CHECK(r.exit_code == 1);
  CHECK(entries(dir.file("empty")).empty());
}
