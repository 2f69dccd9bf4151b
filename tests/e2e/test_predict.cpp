// `wavedir predict` end to end: one output line per row once a window is full, a garbled line,
// a gap and a stationary stretch each restart the window with one warning and the stream goes
// on, output appears while the input is still open, and `eval --causal` scores the same numbers.
#include <catch2/catch.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "stream_fixture.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/metrics/predictions.hpp"

using namespace wavedir;
using test::run_wavedir;
using test::TempDir;

namespace {

constexpr int kN = 10;
constexpr double kDt = 1.0 / test::kStreamRateHz;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// 30 s straight, a garbled line, 10 s, a 2 s gap, 10 s, 12 s at rest, 20 s straight.
struct Log {
  std::string text;
  int rows = 0;
};
Log events_log() {
  Log log;
  log.text = test::stream_csv_header();
  double t = 0.0;
  auto run = [&](double seconds, double speed) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i, t += kDt) {
      log.text += test::stream_csv_line(test::stream_log_row(t, 0.4, speed));
      ++log.rows;
    }
  };
  run(30.0, 1.0);
  log.text += "31.2,0.1,oops\n";
  t += kDt;
  run(10.0, 1.0);
  t += 2.0;
  run(10.0, 1.0);
  run(12.0, 0.0);
  run(20.0, 1.0);
  return log;
}

// Straight legs joined by 2.5 s turns at 0.8 rad/s (a 10-row window spans 41 deg of heading,
// beyond segment's 15 deg around its mean): steady and unsteady estimates both.
std::string legs_log() {
  std::string text = test::stream_csv_header();
  double yaw = 0.3;
  for (int i = 0; i < 900; ++i) {
    const double t = i * kDt, phase = std::fmod(t, 30.0);
    if (phase >= 20.0 && phase < 22.5) yaw += 0.8 * kDt;
    text += test::stream_csv_line(test::stream_log_row(t, yaw, 1.0));
  }
  return text;
}

std::string model_file(const TempDir& dir) {
  const auto path = dir.file("m.safetensors");
  test::save_stream_checkpoint(path, {{"type", "lstm"}}, kN);
  return path;
}

}  // namespace

TEST_CASE("predict: a line per row after the first window, and bad line, gap and rest each restart it once", "[e2e][predict]") {
  TempDir dir;
  const auto model = model_file(dir);
  const auto log = events_log();
  const auto input = dir.write("log.csv", log.text);
  const auto r = run_wavedir("predict --model " + model + " --input " + input);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = lines_of(r.out);
  // The predictions columns, the position (no fix in this log: dead-reckoned), then steady.
  auto columns = metrics::prediction_columns();
  for (const char* c : {"north_m", "east_m", "steady"}) columns.push_back(c);
  REQUIRE(split(lines.at(0)) == columns);
  // One warning each, and nothing else restarted the window.
  CHECK(count_of(r.err, "window restarted") == 3);
  CHECK(count_of(r.err, "non-numeric value 'oops'") == 1);
  CHECK(count_of(r.err, "gap of") == 1);
  CHECK(count_of(r.err, "stationary from") == 1);
  // The first estimate is row n-1's (t = 0.9 s); each restart costs n-1 rows without output,
  // and the stationary stretch costs its rows after the first 3 s + 5 s as well.
  const auto first = split(lines.at(1));
  CHECK(std::stod(first[0]) == Approx((kN - 1) * kDt));
  const int estimates = static_cast<int>(lines.size()) - 1;
  CHECK(estimates < log.rows - 4 * (kN - 1));
  CHECK(estimates > log.rows - 4 * (kN - 1) - 80);
  // Every line: yaw 0.4 rad, truth 30 deg; the absolute estimate is yaw - rel_pred.
  int moving = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto c = split(lines[i]);
    REQUIRE(c.size() == columns.size());
    CHECK(std::stod(c[1]) == Approx(rad_to_deg(0.4)));
    CHECK(std::stod(c[2]) == Approx(rad_to_deg(wrap_pi(0.4 - deg_to_rad(30.0)))));
    CHECK(std::stod(c[7]) == Approx(wrap360(std::stod(c[1]) - std::stod(c[3]))).margin(1e-9));
    CHECK(std::stod(c[6]) == Approx(std::hypot(std::stod(c[4]), std::stod(c[5]))));
    CHECK(c[9].empty());  // a model of the paper's loss: no interval
    CHECK((c[12] == "1" || c[12] == "0"));
    CHECK((c[8].empty() == (c[12] == "0")));
    // Until the rest (52.1 s) the vehicle ran at 1 m/s on heading 0.4 rad from t = 0, and the
    // track goes straight across the garbled line and the gap: (t cos 0.4, t sin 0.4).
    const double t = std::stod(c[0]);
    if (t < 52.0) {
      ++moving;
      CHECK(std::stod(c[10]) == Approx(t * std::cos(0.4)).margin(1e-9));
      CHECK(std::stod(c[11]) == Approx(t * std::sin(0.4)).margin(1e-9));
    }
  }
  CHECK(moving > 400);
  // Standard input (a pipe) gives the same lines.
  const std::string piped_out = dir.file("piped.csv");
  const std::string cmd = "cat '" + input + "' | '" WAVEDIR_BINARY "' --log-level error predict --model '" + model + "' > '" +
                          piped_out + "'";
  CHECK(std::system(cmd.c_str()) == 0);
  CHECK(test::read_text(piped_out) == r.out);
  // --out writes the same file.
  const auto to_file = run_wavedir("predict --model " + model + " --input " + input + " --out " + dir.file("p.csv"));
  CHECK(to_file.exit_code == 0);
  CHECK(test::read_text(dir.file("p.csv")) == r.out);
}

TEST_CASE("predict: output appears while the input is still open", "[e2e][predict]") {
  TempDir dir;
  const auto model = model_file(dir);
  int to_child[2], from_child[2];
  REQUIRE(pipe(to_child) == 0);
  REQUIRE(pipe(from_child) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    dup2(to_child[0], 0);
    dup2(from_child[1], 1);
    close(to_child[1]);
    close(from_child[0]);
    execl(WAVEDIR_BINARY, WAVEDIR_BINARY, "--log-level", "error", "predict", "--model", model.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(to_child[0]);
  close(from_child[1]);
  signal(SIGPIPE, SIG_IGN);
  std::string in = test::stream_csv_header();
  for (int i = 0; i < kN + 4; ++i) in += test::stream_csv_line(test::stream_log_row(i * kDt, 0.4, 1.0));
  REQUIRE(write(to_child[1], in.data(), in.size()) == static_cast<ssize_t>(in.size()));
  // Header + 5 estimates (rows n-1 ... n+3) must arrive with the input still open.
  std::string out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (lines_of(out).size() < 6 && std::chrono::steady_clock::now() < deadline) {
    pollfd p{from_child[0], POLLIN, 0};
    if (poll(&p, 1, 200) > 0) {
      char buf[4096];
      const ssize_t got = read(from_child[0], buf, sizeof buf);
      if (got <= 0) break;
      out.append(buf, static_cast<std::size_t>(got));
    }
  }
  CHECK(lines_of(out).size() == 6);
  // One more row, one more line, still with the input open.
  const auto row = test::stream_csv_line(test::stream_log_row((kN + 4) * kDt, 0.4, 1.0));
  REQUIRE(write(to_child[1], row.data(), row.size()) == static_cast<ssize_t>(row.size()));
  while (lines_of(out).size() < 7 && std::chrono::steady_clock::now() < deadline) {
    pollfd p{from_child[0], POLLIN, 0};
    if (poll(&p, 1, 200) > 0) {
      char buf[4096];
      const ssize_t got = read(from_child[0], buf, sizeof buf);
      if (got <= 0) break;
      out.append(buf, static_cast<std::size_t>(got));
    }
  }
  CHECK(lines_of(out).size() == 7);
  close(to_child[1]);
  int status = 0;
  waitpid(pid, &status, 0);
  close(from_child[0]);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("predict and eval --causal give the same numbers on a log", "[e2e][predict]") {
  TempDir dir;
  const auto model = model_file(dir);
  const auto input = dir.write("legs.csv", legs_log());
  const auto p = run_wavedir("predict --model " + model + " --input " + input + " --out " + dir.file("pred.csv"));
  REQUIRE(p.exit_code == 0);
  const auto e = run_wavedir("eval --causal --model " + model + " --data " + input + " --report " + dir.file("r.json") +
                             " --predictions " + dir.file("eval.csv"));
  INFO(e.err);
  REQUIRE(e.exit_code == 0);
  const auto streamed = lines_of(test::read_text(dir.file("pred.csv")));
  const auto scored = lines_of(test::read_text(dir.file("eval.csv")));
  // eval's columns are predict's without `steady`, the dead-reckoned position included.
  auto columns = split(streamed.at(0));
  REQUIRE(columns.back() == "steady");
  columns.pop_back();
  REQUIRE(split(scored.at(0)) == columns);
  REQUIRE(columns.size() == 12);
  // eval scores the steady lines of predict's output, in order, with the same values.
  std::vector<std::vector<std::string>> steady;
  for (std::size_t i = 1; i < streamed.size(); ++i) {
    auto c = split(streamed[i]);
    if (c.back() == "1") steady.push_back(c);
  }
  REQUIRE(steady.size() > 100);
  REQUIRE(steady.size() + 50 < streamed.size() - 1);  // the turns are not steady
  REQUIRE(scored.size() == steady.size() + 1);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < steady.size(); ++i) {
    const auto c = split(scored[i + 1]);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      // A value that does not exist: an empty cell in predict's lines, "nan" in eval's CSV
      // (interval_68_deg of a model of the paper's loss).
      if (steady[i][k].empty())
        CHECK(c[k] == "nan");
      else
        CHECK(std::stod(c[k]) == Approx(std::stod(steady[i][k])).margin(1e-9));
    }
    const double err = wrap_pi(deg_to_rad(std::stod(steady[i][3]) - std::stod(steady[i][2])));
    sum_sq += err * err;
  }
  // The angular score by hand from predict's lines.
  std::ifstream report(dir.file("r.json"));
  const auto j = nlohmann::json::parse(report);
  CHECK(j["results"]["windows"].get<std::size_t>() == steady.size());
  CHECK(j["metrics"]["angular_score_deg"].get<double>() ==
        Approx(rad_to_deg(std::sqrt(sum_sq / static_cast<double>(steady.size())))).epsilon(1e-9));
}

TEST_CASE("predict: a log with a fix gives its lat, lon, and the report names the columns", "[e2e][predict]") {
  TempDir dir;
  const auto model = model_file(dir);
  std::string text = test::stream_csv_header();
  text.insert(text.size() - 1, ",lat,lon");
  for (int i = 0; i < 2 * kN; ++i) {
    auto row = test::stream_log_row(i * kDt, 0.4, 1.0);
    row.push_back(-33.5 + 1e-5 * i);
    row.push_back(151.25 + 2e-5 * i);
    text += test::stream_csv_line(row);
  }
  const auto r = run_wavedir("predict --model " + model + " --input " + dir.write("fix.csv", text) + " --report " +
                             dir.file("r.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == static_cast<std::size_t>(kN + 2));  // header + rows n-1 ... 2n-1
  auto columns = metrics::prediction_columns();
  for (const char* c : {"lat", "lon", "steady"}) columns.push_back(c);
  REQUIRE(split(lines[0]) == columns);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto c = split(lines[k]);
    const double i = static_cast<double>(kN - 2 + k);  // the target row's index
    CHECK(std::stod(c[0]) == Approx(i * kDt));
    CHECK(std::stod(c[10]) == Approx(-33.5 + 1e-5 * i).epsilon(1e-12));
    CHECK(std::stod(c[11]) == Approx(151.25 + 2e-5 * i).epsilon(1e-12));
  }
  std::ifstream report(dir.file("r.json"));
  const auto j = nlohmann::json::parse(report);
  CHECK(j["results"]["columns"].get<std::vector<std::string>>() == columns);
  CHECK(j["results"]["estimates"].get<int>() == kN + 1);
}

TEST_CASE("predict: usage and data errors", "[e2e][predict]") {
  TempDir dir;
  const auto model = model_file(dir);
  auto r = run_wavedir("predict --model " + model + " --input " + dir.write("bad.csv", "time,yaw\n0,0\n"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("no column 'roll'"));
  r = run_wavedir("predict --model " + model + " --set eval.smooth_s=-1 --input " + dir.file("bad.csv"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("smooth_s"));
}

TEST_CASE("predict: eval.fuse refuses a model without concentrations by name, nothing written", "[e2e][predict]") {
  TempDir dir;
  const auto model = model_file(dir);  // train.loss "mse"
  const auto log = dir.write("legs.csv", legs_log());
  for (const std::string& command : {"predict --input " + log + " --out " + dir.file("p.csv"),
                                    "eval --causal --data " + log + " --predictions " + dir.file("p.csv") + " --report " + dir.file("r.json")}) {
    const auto r = run_wavedir(command + " --model " + model + " --set eval.fuse.window_s=60");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("/eval/fuse/window_s") && Catch::Contains("von_mises"));
    CHECK_FALSE(test::file_exists(dir.file("p.csv")));
    CHECK_FALSE(test::file_exists(dir.file("r.json")));
  }
}
