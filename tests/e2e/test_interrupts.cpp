// Ctrl-C and SIGTERM end every command with exit 130 and no output: late in a run (clean and
// segment hash their input as they read it, before committing), and
// while a command is blocked reading a FIFO or standard input (reads return at the signal).
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "long_log.hpp"
#include "run_command.hpp"
#include "stream_fixture.hpp"
#include "temp_dir.hpp"

using namespace wavedir;
using test::TempDir;

namespace {

// Runs `args` and sends `sig` once the command has read `after_bytes` (its I/O counter);
// returns how it ended. Fails the test when the command ended before reading that much.
test::ChildEnd signal_after_reading(const std::vector<std::string>& args, std::int64_t after_bytes, int sig,
                                    const TempDir& logs) {
  const pid_t pid = test::spawn_wavedir(args, logs.file("out.txt"), logs.file("err.txt"));
  std::int64_t read = 0;
  while ((read = test::bytes_read(pid)) >= 0 && read < after_bytes) std::this_thread::sleep_for(std::chrono::microseconds(200));
  INFO("bytes read when signalled: " << read << " of " << after_bytes);
  REQUIRE(read >= after_bytes);
  ::kill(pid, sig);
  return test::wait_child(pid, 30.0);
}

}  // namespace

TEST_CASE("SIGINT late in clean or segment exits 130 and leaves no output", "[e2e][interrupt]") {
  TempDir dir, logs;
  const auto raw = dir.file("raw.csv");
  const std::int64_t size = test::write_long_log(raw, 300000, test::Motion::Moving);
  const std::vector<std::string> clean = {"--log-level", "error", "clean", "--input", raw, "--out", dir.file("out.csv")};
  // clean and segment read their input once, hashing it as they go. The signal comes when more
  // than half of the read is done (once, a command that hashed after committing its output was
  // hashing by then, ignored the signal and exited 0), or early.
  SECTION("clean, 60% into its read") {
    const auto end = signal_after_reading(clean, size * 6 / 10, SIGINT, logs);
    REQUIRE(end.exited);
    CHECK(end.exit_code == 130);
    CHECK_THAT(test::read_text(logs.file("err.txt")), Catch::Contains("interrupted"));
  }
  SECTION("clean, a quarter into its read") {
    const auto end = signal_after_reading(clean, size / 4, SIGINT, logs);
    REQUIRE(end.exited);
    CHECK(end.exit_code == 130);
  }
  SECTION("segment, 50% into its read") {
    const std::vector<std::string> segment = {"--log-level", "error", "segment", "--input", raw, "--out", dir.file("out.csv")};
    const auto end = signal_after_reading(segment, size / 2, SIGINT, logs);
    REQUIRE(end.exited);
    CHECK(end.exit_code == 130);
  }
  // No output and no temporary file: the folder holds the input only.
  CHECK(dir.entries() == std::vector<std::string>{"raw.csv"});
}

TEST_CASE("SIGINT, SIGTERM and SIGHUP end a command blocked reading a FIFO or standard input within a second", "[e2e][interrupt]") {
  TempDir dir, logs;
  ::signal(SIGPIPE, SIG_IGN);
  const auto model = dir.file("m.safetensors");
  test::save_stream_checkpoint(model, {{"type", "lstm"}}, 10);
  const auto fifo = dir.file("in.fifo");
  const auto transects = logs.write("transects.json", "[[0, 10]]");
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    for (const std::string what : {"clean, no writer yet", "segment --transects, writer idle", "check --config, writer idle",
                                   "predict, standard input idle"}) {
      INFO((sig == SIGINT ? "SIGINT: " : sig == SIGTERM ? "SIGTERM: " : "SIGHUP: ") << what);
      ::unlink(fifo.c_str());
      REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
      int writer = -1, pipe_fds[2] = {-1, -1};
      std::vector<std::string> args = {"--log-level", "error"};
      int stdin_fd = -1;
      if (what.rfind("clean", 0) == 0) {
        args.insert(args.end(), {"clean", "--input", fifo, "--out", dir.file("out.csv")});
      } else if (what.rfind("predict", 0) == 0) {
        REQUIRE(::pipe(pipe_fds) == 0);
        REQUIRE(::write(pipe_fds[1], "time,acc", 8) == 8);  // half a header line, then nothing
        stdin_fd = pipe_fds[0];
        args.insert(args.end(), {"predict", "--model", model, "--out", dir.file("out.csv")});
      } else {
        // O_RDWR opens a FIFO without waiting for a reader; the command then waits for data.
        writer = ::open(fifo.c_str(), O_RDWR);
        REQUIRE(writer >= 0);
        REQUIRE(::write(writer, "time,yaw", 8) == 8);
        if (what.rfind("segment", 0) == 0) {
          // Manual transects: the idle FIFO is read once, as with automatic ones.
          args.insert(args.end(), {"segment", "--input", fifo, "--transects", transects, "--out", dir.file("out.csv")});
        } else {
          args.insert(args.end(), {"check", "--config", fifo});
        }
      }
      const pid_t pid = test::spawn_wavedir(args, logs.file("out.txt"), logs.file("err.txt"), stdin_fd);
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      const auto signalled = std::chrono::steady_clock::now();
      ::kill(pid, sig);
      const auto end = test::wait_child(pid, 3.0);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
      if (writer >= 0) ::close(writer);
      for (int fd : pipe_fds)
        if (fd >= 0) ::close(fd);
      CHECK(end.exited);
      CHECK(end.exit_code == 130);
      CHECK(seconds < 1.0);
      CHECK_THAT(test::read_text(logs.file("err.txt")), Catch::Contains("interrupted"));
      CHECK_FALSE(test::file_exists(dir.file("out.csv")));
    }
  }
  ::unlink(fifo.c_str());
  CHECK(dir.entries() == std::vector<std::string>{"m.safetensors"});
}

TEST_CASE("automatic segment reads a FIFO once, as it streams", "[e2e][interrupt]") {
  TempDir dir;
  ::signal(SIGPIPE, SIG_IGN);
  const auto fifo = dir.file("in.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // 30 s at 10 Hz on one heading at 1 m/s: one transect of every row (min_duration_s 8).
  std::string log = "time,roll,pitch,yaw,north_vel,east_vel\n";
  for (int i = 0; i < 300; ++i) log += std::to_string(i / 10.0) + ",0.01,0.02,0.5,1,0\n";
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);  // waits for segment to open it
    if (fd < 0) return;
    for (std::size_t done = 0; done < log.size();) {
      const ssize_t wrote = ::write(fd, log.data() + done, log.size() - done);
      if (wrote <= 0) break;
      done += static_cast<std::size_t>(wrote);
    }
    ::close(fd);
  });
  const auto r = test::run_wavedir("--log-level error segment --input " + fifo + " --out " + dir.file("out.csv"));
  writer.join();
  ::unlink(fifo.c_str());
  REQUIRE(r.exit_code == 0);
  const auto report = nlohmann::json::parse(r.out);
  CHECK(report["inputs"][0]["sha256"] == "");
  CHECK(report["counts"]["rows_in"] == 300);
  CHECK(report["counts"]["rows_out"] == 300);
  CHECK(report["results"]["transects"].size() == 1);
}

TEST_CASE("clean reads a FIFO once, as it streams: the report gives it no hash", "[e2e][interrupt]") {
  TempDir dir;
  ::signal(SIGPIPE, SIG_IGN);
  const auto fifo = dir.file("in.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string log = "time,roll,pitch,yaw,north_vel,east_vel\n";
  for (int i = 0; i < 200; ++i) log += std::to_string(i / 10.0) + ",0.01,0.02,0.5,1,0\n";
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);  // waits for clean to open it
    if (fd < 0) return;
    for (std::size_t done = 0; done < log.size();) {
      const ssize_t wrote = ::write(fd, log.data() + done, log.size() - done);
      if (wrote <= 0) break;
      done += static_cast<std::size_t>(wrote);
    }
    ::close(fd);
  });
  const auto r = test::run_wavedir("--log-level error clean --input " + fifo + " --out " + dir.file("out.csv"));
  writer.join();
  REQUIRE(r.exit_code == 0);
  const auto report = nlohmann::json::parse(r.out);
  CHECK(report["inputs"][0]["sha256"] == "");
  CHECK(report["inputs"][0]["rows"] == 200);
  CHECK(report["counts"]["rows_out"] == 200);
}

TEST_CASE("clean.deployment reads a record twice: a buoy's record from a FIFO is refused, nothing written", "[e2e][interrupt]") {
  TempDir dir;
  ::signal(SIGPIPE, SIG_IGN);
  const auto fifo = dir.file("buoy.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string log = "time,disp_up,disp_north,disp_east\n";
  for (int i = 0; i < 200; ++i) log += std::to_string(i / 2.5) + ",0.1,0.2,0.3\n";
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);  // waits for clean to open it
    if (fd < 0) return;
    for (std::size_t done = 0; done < log.size();) {
      const ssize_t wrote = ::write(fd, log.data() + done, log.size() - done);
      if (wrote <= 0) break;
      done += static_cast<std::size_t>(wrote);
    }
    ::close(fd);
  });
  const auto r = test::run_wavedir("clean --config " + test::source_path("configs/clean/buoy.json") + " --input " + fifo + " --out " +
                                   dir.file("out.csv"));
  writer.join();
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(fifo + ": clean.deployment reads a displacement record twice") &&
                        Catch::Contains("cannot be read again (a pipe?)"));
  CHECK_FALSE(test::file_exists(dir.file("out.csv")));
}
