// End-to-end: the built `wavedir` binary on files the tests write.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/version.hpp"

using wavedir::test::run_wavedir;
using wavedir::test::TempDir;

namespace {

// A raw log in the canonical schema: 8 Hz, 3 straight legs of 25 s at 1 m/s (headings 0, 120,
// 240), after 10 s at rest; a regular heave of 0.1 m at 2 s period.
std::string write_raw_log(const TempDir& dir, const std::string& name, double heading_offset_deg = 0.0) {
  std::ostringstream os;
  os.precision(17);
  os << "time,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z,north_vel,east_vel,down_vel,alt,"
        "roll,pitch,yaw,w_quat,x_quat,y_quat,z_quat,heave_period,heave_motion,heave_accel\n";
  const int rows = 8 * (10 + 75);
  for (int i = 0; i < rows; ++i) {
    const double t = i / 8.0;
    const bool moving = t >= 10.0;
    const int leg = moving ? std::min(2, static_cast<int>((t - 10.0) / 25.0)) : 0;
    const double yaw = (leg * 120.0 + heading_offset_deg) * M_PI / 180.0;
    const double w = 2 * M_PI / 2.0, heave = 0.05 * std::sin(w * t);
    const double speed = moving ? 1.0 : 0.0;
    const double roll = 0.02 * std::sin(w * t + leg), pitch = 0.03 * std::cos(w * t + leg);
    const double wrapped_yaw = std::atan2(std::sin(yaw), std::cos(yaw));
    os << t << "," << 0.1 * std::sin(w * t) << "," << 0.05 * std::cos(w * t) << "," << -9.81 + w * w * heave << ","
       << 0.01 << "," << -0.01 << ",0," << std::cos(yaw) << "," << -std::sin(yaw) << ",0.5," << speed * std::cos(yaw)
       << "," << speed * std::sin(yaw) << "," << -0.05 * w * std::cos(w * t) << "," << 10.0 + heave << "," << roll
       << "," << pitch << "," << wrapped_yaw << "," << std::cos(yaw / 2) << ",0,0," << std::sin(yaw / 2) << ",2.0,"
       << heave << "," << -w * w * heave << "\n";
  }
  return dir.write(name, os.str());
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("version flag names the commit and build flags, help lists every command", "[e2e]") {
  auto r = run_wavedir("--version");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains(std::string("commit ") + wavedir::git_commit()));
  CHECK_THAT(r.out, Catch::Contains("native="));
  r = run_wavedir("--help");
  CHECK(r.exit_code == 0);
  for (const char* c : {"simulate", "clean", "segment", "window", "train", "eval", "sweep", "compare", "spectral",
                        "predict", "check"})
    CHECK_THAT(r.out, Catch::Contains(c));
}

TEST_CASE("unknown flags and commands are fatal usage errors", "[e2e]") {
  TempDir dir;
  const auto raw = write_raw_log(dir, "raw.csv");
  auto r = run_wavedir("clean --input " + raw + " --out " + dir.file("c.csv") + " --frobnicate");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--frobnicate"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("c.csv")));
  r = run_wavedir("cleen");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains("unknown command 'cleen' (did you mean 'clean'?)"));
  r = run_wavedir("frobnicate --input x");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown command 'frobnicate'"));
}

TEST_CASE("config errors name the file and key, all at once, before any work", "[e2e]") {
  TempDir dir;
  const auto raw = write_raw_log(dir, "raw.csv");
  const auto cfg = dir.write("bad.json", R"({"clean": {"gap": 1, "spike": {"threshold": -3}}})");
  auto r = run_wavedir("clean --input " + raw + " --out " + dir.file("c.csv") + " --config " + cfg +
                       " --set clean.stationary.speed_mps=fast");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.json: /clean/gap: unknown key (did you mean /clean/gap_s?)"));
  CHECK_THAT(r.err, Catch::Contains("/clean/spike/threshold: value -3 is below the minimum 1"));
  CHECK_THAT(r.err, Catch::Contains("--set clean.stationary.speed_mps: /clean/stationary/speed_mps: expected a number"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("c.csv")));
}

TEST_CASE("a duplicate key or a number beyond a double in a config, --set or transects file is exit 2 naming it",
          "[e2e][json]") {
  TempDir dir;
  const auto raw = write_raw_log(dir, "raw.csv");
  const std::string out = dir.file("c.csv");
  const auto dup = dir.write("dup.json", R"({"clean": {"gap_s": 1, "gap_s": 2}})");
  auto r = run_wavedir("clean --input " + raw + " --out " + out + " --config " + dup);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("dup.json: /clean/gap_s: duplicate key 'gap_s'"));
  const auto huge = dir.write("huge.json", R"({"clean": {"gap_s": 1e400}})");
  r = run_wavedir("clean --input " + raw + " --out " + out + " --config " + huge);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("huge.json: /clean/gap_s: number 1e400 is out of range"));
  r = run_wavedir("clean --input " + raw + " --out " + out + " --set clean.gap_s=1e400");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--set clean.gap_s: /clean/gap_s: number 1e400 is out of range"));
  CHECK_THAT(r.err, !Catch::Contains("internal error"));
  CHECK_FALSE(wavedir::test::file_exists(out));
  // segment's manual transects file.
  r = run_wavedir("clean --input " + raw + " --out " + out);
  REQUIRE(r.exit_code == 0);
  const auto transects = dir.write("t.json", "[[0, 1e400]]");
  r = run_wavedir("segment --input " + out + " --transects " + transects + " --out " + dir.file("s.csv"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("t.json: /0/1: number 1e400 is out of range"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("s.csv")));
}

TEST_CASE("bad data: one clear error with file, line and column, exit 1, no output", "[e2e]") {
  TempDir dir;
  const std::string header = "time,roll,pitch,yaw,north_vel,east_vel\n";
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"nonnumeric.csv", header + "0,0,0,0,1,0\n0.1,0,abc,0,1,0\n", "nonnumeric.csv:3:3: non-numeric value 'abc' in column 'pitch'"},
      {"fields.csv", header + "0,0,0,0,1,0\n0.1,0,0,0,1\n", "fields.csv:3: expected 6 fields, found 5"},
      {"empty.csv", "", "empty.csv: empty file"},
      {"missing.csv", "time,roll,pitch,north_vel,east_vel\n0,0,0,1,0\n", "missing.csv:1: missing column 'yaw'"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const auto in = dir.write(c.name, c.text);
    const auto out = dir.file("out_" + c.name);
    const auto r = run_wavedir("clean --input " + in + " --out " + out);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains(c.expected));
    CHECK(r.out.empty());
    CHECK_FALSE(wavedir::test::file_exists(out));
  }
  // Nothing but the inputs is left in the folder: no temporary files either.
  CHECK(dir.entries().size() == cases.size());
}

TEST_CASE("clean, segment and window on real files", "[e2e]") {
  TempDir dir;
  const auto raw_a = write_raw_log(dir, "a.csv"), raw_b = write_raw_log(dir, "b.csv", 45.0);
  const std::string raw_a_text = wavedir::test::read_text(raw_a);
  for (const std::string k : {"a", "b"}) {
    auto r = run_wavedir("clean --input " + dir.file(k + ".csv") + " --out " + dir.file(k + "_clean.csv") +
                         " --report " + dir.file(k + "_clean.json"));
    REQUIRE(r.exit_code == 0);
    const auto report = read_json(dir.file(k + "_clean.json"));
    CHECK(report["command"] == "clean");
    CHECK(report["counts"]["rows_in"] == 8 * 85);
    // The 10 s at rest are stationary: the centred 3 s mean speed stays below 0.2 m/s until
    // t = 10 - 1.5 + 0.6 = 9.1 s, rows 0..72.
    CHECK(report["counts"]["rows_dropped"]["stationary"].get<int>() == Approx(73).margin(1));
    CHECK(report["inputs"][0]["sha256"].get<std::string>().size() == 64);
    CHECK(nlohmann::json::parse(r.out) == report);
    r = run_wavedir("segment --input " + dir.file(k + "_clean.csv") + " --out " + dir.file(k + "_seg.csv") +
                    " --report " + dir.file(k + "_seg.json"));
    REQUIRE(r.exit_code == 0);
    const auto seg = read_json(dir.file(k + "_seg.json"));
    REQUIRE(seg["results"]["transects"].size() == 3);
    CHECK(seg["results"]["transects"][1]["mean_heading_deg"].get<double>() ==
          Approx(k == "a" ? 120.0 : 165.0).margin(0.5));
  }
  CHECK(wavedir::test::read_text(raw_a) == raw_a_text);  // inputs are never modified

  const auto r = run_wavedir("window --input " + dir.file("a_seg.csv") + " --input " + dir.file("b_seg.csv") +
                             " --out " + dir.file("win") +
                             " --set window.wave_dir_deg=290 --set window.split.method=trajectory"
                             " --set window.split.test_trajectories=[1] --set window.features=body");
  REQUIRE(r.exit_code == 0);
  const auto report = read_json(dir.file("win/report.json"));
  CHECK(report["results"]["rate_hz"].get<double>() == Approx(8.0));
  CHECK(report["results"]["test_trajectories"] == nlohmann::json::array({1}));
  CHECK(report["config"]["window"]["features"] == "body");
  CHECK(wavedir::test::file_exists(dir.file("win/train.safetensors")));
  CHECK(wavedir::test::file_exists(dir.file("win/test.safetensors")));
}

TEST_CASE("a failed window command leaves no output folder behind", "[e2e]") {
  TempDir dir;
  const auto seg = dir.write("seg.csv", "time,yaw,transect\n0,0,0\n0.125,0,0\n");
  const auto r = run_wavedir("window --input " + seg + " --out " + dir.file("win") + " --set window.wave_dir_deg=10");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("seg.csv:1: missing column 'accel_x'"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("win")));
}

TEST_CASE("Ctrl-C exits 130 and leaves no partial output", "[e2e]") {
  TempDir dir;
  // The sea scenario takes seconds; SIGINT after 0.5 s interrupts it mid-way.
  const std::string cmd = "timeout --preserve-status -s INT 0.5 '" + std::string(WAVEDIR_BINARY) + "' simulate --config '" +
                          wavedir::test::source_path("configs/sim/sea.json") + "' --out '" + dir.file("sea") +
                          "' >/dev/null 2>'" + dir.file("err.txt") + "'";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_THAT(wavedir::test::read_text(dir.file("err.txt")), Catch::Contains("interrupted"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("sea")));
}

TEST_CASE("a flag is an alias of its declared parameter: same range, errors name the key", "[e2e][params]") {
  TempDir dir;
  // The config is resolved before the model is read, so placeholder files are enough.
  const auto model = dir.write("m.safetensors", "x");
  const auto data = dir.write("test.safetensors", "x");
  const std::string eval = "eval --model " + model + " --data " + data + " --report " + dir.file("e.json");
  auto r = run_wavedir(eval + " --smooth 4000");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--smooth (eval.smooth_s): /eval/smooth_s: value 4000 is above the maximum 3600"));
  // The same limit through --set: one declaration.
  r = run_wavedir(eval + " --set eval.smooth_s=4000");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--set eval.smooth_s: /eval/smooth_s: value 4000 is above the maximum 3600"));
  r = run_wavedir(eval + " --reference-dir 360");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/eval/reference_dir_deg"));
  r = run_wavedir("compare --data " + dir.path() + " --out " + dir.file("cmp") + " --jobs 0");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--jobs (compare.jobs): /compare/jobs: value 0 is below the minimum 1"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("cmp")));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("e.json")));
}

TEST_CASE("each command's help ends with the parameters of the sections it reads", "[e2e][params]") {
  auto r = run_wavedir("train --help");
  CHECK(r.exit_code == 0);
  for (const char* s : {"Parameters of section 'train'", "train.lr (number, default", "train.epochs (integer, default",
                        "train.model", "Parameters of section 'clean'", "Parameters of section 'segment'"})
    CHECK_THAT(r.out, Catch::Contains(s));
  CHECK_THAT(r.out, !Catch::Contains("Parameters of section 'eval'"));
  r = run_wavedir("eval --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("--smooth NUMBER"));
  CHECK_THAT(r.out, Catch::Contains("= --set eval.smooth_s; number, default 16.0, [0, 3600]"));
  CHECK_THAT(r.out, Catch::Contains("eval.mape_floor (number, default"));
  r = run_wavedir("compare --help");
  CHECK_THAT(r.out, Catch::Contains("= --set compare.jobs; integer, default 1, [1, 256]"));
  CHECK_THAT(r.out, Catch::Contains("Parameters of section 'compare'"));
  r = run_wavedir("spectral --help");
  CHECK_THAT(r.out, Catch::Contains("= --set spectral.mode"));
  r = run_wavedir("sweep --help");
  CHECK_THAT(r.out, Catch::Contains("= --set sweep.shard"));
}

TEST_CASE("simulate refuses vehicle settings its integrator step cannot resolve: exit 2, the key, no output", "[e2e][sim]") {
  TempDir dir;
  const auto r = run_wavedir("simulate --config " + wavedir::test::source_path("configs/sim/pool-small.json") +
                             " --set simulate.integrator_step_s=0.04 --set simulate.vehicle.roll_period_s=0.2 --out " +
                             dir.file("sim"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/simulate/vehicle/roll_period_s"));
  CHECK(r.out.empty());
  CHECK_FALSE(wavedir::test::file_exists(dir.file("sim")));
}

TEST_CASE("check reports a rule across keys before any work, naming the file or --set and the key", "[e2e][cli]") {
  // A step without a window: each key is valid alone, the pair is not.
  auto r = run_wavedir("check --set spectral.step_s=10");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--set: /spectral/step_s: given without spectral.window_s"));
  wavedir::test::TempDir dir;
  const std::string cfg = dir.file("cfg.json");
  std::ofstream(cfg) << R"({"simulate": {"faults": {"dropout_min_s": 2, "dropout_max_s": 1}},
                            "spectral": {"window_s": 20, "segment_s": 16}})";
  r = run_wavedir("check --config " + cfg);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(cfg + ": /simulate/faults/dropout_max_s: smaller than dropout_min_s"));
  CHECK_THAT(r.err, Catch::Contains(cfg + ": /spectral/window_s: "));
  // A vehicle the integrator step cannot resolve is named by its key.
  r = run_wavedir("check --set simulate.vehicle.thrust_time_constant_s=0.01 --set simulate.integrator_step_s=0.05");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/simulate/vehicle/thrust_time_constant_s"));
  CHECK(run_wavedir("check --set spectral.window_s=64 --set spectral.segment_s=16 --set spectral.step_s=10").exit_code == 0);
}

TEST_CASE("check reports a sweep grid value its section refuses, before any sweep runs", "[e2e][cli]") {
  auto r = run_wavedir(R"(check --set 'sweep.grid={"train.lr": [0.001, 0], "window.n": [10]}')");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/sweep/grid/train.lr/1: train.lr = 0"));
  r = run_wavedir(R"(check --set 'sweep.grid={"train.lrr": [0.001]}')");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("did you mean \"train.lr\"?"));
  CHECK(run_wavedir(R"(check --set 'sweep.grid={"train.lr": [0.001, 0.0001]}')").exit_code == 0);
}
