// Memory that does not grow with the log (docs/reliability.md): clean, segment and predict run
// on generated logs of two lengths, and their peak resident set (wait4's ru_maxrss) must be
// the same within a small margin. clean gets the worst case: a log that is one slow run with
// stationary.min_duration_s = 1e9, so every row is held back until the end of the log.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "child_process.hpp"
#include "long_log.hpp"
#include "stream_fixture.hpp"
#include "temp_dir.hpp"

using namespace wavedir;
using test::TempDir;

namespace {

constexpr long kMarginKib = 3 * 1024;    // allocator and page-cache noise between two runs
constexpr long kCeilingKib = 96 * 1024;  // far below what holding a million rows would take

long peak_kib(const std::vector<std::string>& args, const TempDir& logs, int stdin_fd = -1) {
  const pid_t pid = test::spawn_wavedir(args, "/dev/null", logs.file("err.txt"), stdin_fd);
  if (stdin_fd >= 0) ::close(stdin_fd);
  const auto end = test::wait_child(pid, 600.0);
  INFO(test::read_text(logs.file("err.txt")));
  REQUIRE(end.exited);
  REQUIRE(end.exit_code == 0);
  return end.max_rss_kib;
}

// predict's standard input: `rows` rows of the streaming fixture from a child process (its
// pid in `writer`).
int generated_stream(std::int64_t rows, pid_t& writer) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(fds[0]);
    std::string text = test::stream_csv_header();
    for (std::int64_t i = 0; i < rows; ++i) {
      text += test::stream_csv_line(test::stream_log_row(static_cast<double>(i) / test::kStreamRateHz, 0.4, 1.0));
      if (text.size() >= (1 << 16) || i + 1 == rows) {
        for (std::size_t done = 0; done < text.size();) {
          const ssize_t wrote = ::write(fds[1], text.data() + done, text.size() - done);
          if (wrote <= 0) ::_exit(1);
          done += static_cast<std::size_t>(wrote);
        }
        text.clear();
      }
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  writer = pid;
  return fds[0];
}

}  // namespace

TEST_CASE("clean, segment and predict hold memory independent of the log's length", "[e2e][memory][slow]") {
  TempDir dir, logs;
  ::signal(SIGCHLD, SIG_DFL);
  const std::vector<std::int64_t> lengths = {1000000, 2000000};
  std::vector<long> clean_kib, segment_kib, predict_kib;
  for (const auto rows : lengths) {
    const auto slow = dir.file("slow.csv"), moving = dir.file("moving.csv");
    test::write_long_log(slow, rows, test::Motion::Slow);
    clean_kib.push_back(peak_kib({"--log-level", "error", "clean", "--input", slow, "--out", dir.file("clean.csv"), "--set",
                                  "clean.stationary.min_duration_s=1e9"},
                                 logs));
    ::unlink(slow.c_str());
    ::unlink(dir.file("clean.csv").c_str());
    test::write_long_log(moving, rows, test::Motion::Moving);
    segment_kib.push_back(peak_kib({"--log-level", "error", "segment", "--input", moving, "--out", dir.file("seg.csv")}, logs));
    ::unlink(moving.c_str());
    ::unlink(dir.file("seg.csv").c_str());
  }
  // predict costs microseconds per row (a model step), so its two streams are shorter.
  const auto model = dir.file("m.safetensors");
  test::save_stream_checkpoint(model, {{"type", "lstm"}}, 10);
  for (const std::int64_t rows : {100000, 400000}) {
    pid_t writer = -1;
    const int stream = generated_stream(rows, writer);
    predict_kib.push_back(peak_kib({"--log-level", "error", "predict", "--model", model}, logs, stream));
    CHECK(test::wait_child(writer, 60.0).exit_code == 0);
  }
  for (const auto* kib : {&clean_kib, &segment_kib, &predict_kib}) {
    INFO("peak resident set, KiB: clean " << clean_kib[0] << " -> " << clean_kib[1] << ", segment " << segment_kib[0]
                                          << " -> " << segment_kib[1] << ", predict " << predict_kib[0] << " -> "
                                          << predict_kib[1]);
    CHECK((*kib)[1] <= (*kib)[0] + kMarginKib);
    CHECK((*kib)[1] < kCeilingKib);
  }
}
