// End to end (docs/reliability.md "Outputs"): no command overwrites one of its inputs, every
// command's outputs are all or nothing, a folder input is hashed as its files, and a run killed
// with SIGKILL leaves temporaries that the next run writing the same output removes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "stream_fixture.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/data/window_set.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;
using wavedir::test::file_exists;
using wavedir::test::read_text;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

constexpr double kRateHz = 40.0;

// Straight legs of 30 s at 1 m/s, headings 0, 120, 240, 0, ... deg, from stream_log_row.
std::vector<std::vector<double>> leg_rows(double duration_s = 90.0) {
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < static_cast<int>(duration_s * kRateHz); ++i) {
    const double t = i / kRateHz;
    const double yaw = ((static_cast<int>(t / 30.0) % 3) * 120.0) * M_PI / 180.0;
    rows.push_back(wavedir::test::stream_log_row(t, yaw, 1.0));
  }
  return rows;
}

std::string write_raw(const TempDir& dir, const std::string& name, double duration_s = 90.0) {
  std::string text = wavedir::test::stream_csv_header();
  for (const auto& row : leg_rows(duration_s)) text += wavedir::test::stream_csv_line(row);
  return dir.write(name, text);
}

// The same legs as an sbgBasicLogger export (configs/formats/sbg-basic-logger.json): one
// tab-separated file per message, a header row, a units row, the microsecond timestamp
// right-aligned, angles in degrees.
std::string write_sbg_folder(const TempDir& dir, const std::string& name) {
  const auto columns = wavedir::test::stream_log_columns();
  auto col = [&](const std::string& c) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), c) - columns.begin());
  };
  const double deg = 180.0 / M_PI;
  struct Field {
    std::string name, unit, canonical;
    double scale;
  };
  const std::map<std::string, std::vector<Field>> files = {
      {"imuData.txt", {{"accelX", "(m.s^-2)", "accel_x", 1}, {"accelY", "(m.s^-2)", "accel_y", 1},
                       {"accelZ", "(m.s^-2)", "accel_z", 1}, {"gyroX", "(deg.s^-1)", "gyro_x", deg},
                       {"gyroY", "(deg.s^-1)", "gyro_y", deg}, {"gyroZ", "(deg.s^-1)", "gyro_z", deg}}},
      {"euler.txt", {{"roll", "(deg)", "roll", deg}, {"pitch", "(deg)", "pitch", deg}, {"yaw", "(deg)", "yaw", deg}}},
      {"quat.txt", {{"qW", "(au)", "w_quat", 1}, {"qX", "(au)", "x_quat", 1}, {"qY", "(au)", "y_quat", 1},
                    {"qZ", "(au)", "z_quat", 1}}},
      {"nav.txt", {{"velN", "(m.s^-1)", "north_vel", 1}, {"velE", "(m.s^-1)", "east_vel", 1},
                   {"velD", "(m.s^-1)", "down_vel", 1}, {"latitude", "(deg)", "", 0},
                   {"longitude", "(deg)", "", 0}, {"altitude", "(m)", "alt", 1}}},
      {"mag.txt", {{"magX", "(au)", "mag_x", 1}, {"magY", "(au)", "mag_y", 1}, {"magZ", "(au)", "mag_z", 1}}},
      {"shipMotion.txt", {{"heavePeriod", "(s)", "heave_period", 1}, {"heave", "(m)", "heave_motion", 1},
                          {"heaveAccel", "(m.s^-2)", "heave_accel", 1}}},
  };
  const auto rows = leg_rows();
  for (const auto& [file, fields] : files) {
    std::ostringstream os;
    os.precision(12);
    os << "timestamp\tstatus";
    for (const auto& f : fields) os << "\t" << f.name;
    os << "\n(us)\t(na)";
    for (const auto& f : fields) os << "\t" << f.unit;
    os << "\n";
    for (const auto& row : rows) {
      char stamp[24];
      std::snprintf(stamp, sizeof stamp, "%10lld", static_cast<long long>(std::llround(row[0] * 1e6)) + 1000000LL);
      os << stamp << "\t0";
      for (const auto& f : fields) {
        // Latitude and longitude: a fixed point near the pool (the legs' motion is in the velocities).
        const double v = f.canonical.empty() ? (f.name == "latitude" ? 48.0 : -4.0) : row[col(f.canonical)] * f.scale;
        os << "\t" << v;
      }
      os << "\n";
    }
    dir.write(name + "/" + file, os.str());
  }
  return dir.file(name);
}

void require_ok(const std::string& args) {
  const auto r = run_wavedir(args);
  INFO(args << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
}

// raw -> clean -> segment (manual transects) -> window -> train, every file under `dir`.
struct Pipeline {
  std::string raw, clean, transects, seg, win, model;
};

Pipeline pipeline(const TempDir& dir) {
  Pipeline p;
  p.raw = write_raw(dir, "raw.csv");
  p.clean = dir.file("clean.csv");
  p.transects = dir.write("transects.json", "[[0, 29.9], [30, 59.9], [60, 89.9]]");
  p.seg = dir.file("seg.csv");
  p.win = dir.file("win");
  p.model = dir.file("model.safetensors");
  require_ok("clean --input " + p.raw + " --out " + p.clean);
  require_ok("segment --input " + p.clean + " --transects " + p.transects + " --out " + p.seg);
  require_ok("window --input " + p.seg + " --out " + p.win +
             " --set window.n=5 --set window.features=body --set window.wave_dir_deg=30");
  require_ok("train --data " + p.win + " --out " + p.model +
             " --set train.epochs=1 --set 'train.model={\"type\": \"lstm\", \"hidden\": 4, \"layers\": 1}'");
  return p;
}

// Every file below `root` with its bytes (symbolic links as their target's name).
std::map<std::string, std::string> snapshot(const std::string& root) {
  std::map<std::string, std::string> files;
  for (fs::recursive_directory_iterator it(root), end; it != end; ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    if (it->is_symlink()) {
      files[rel] = "-> " + fs::read_symlink(it->path()).string();
    } else if (it->is_regular_file()) {
      files[rel] = read_text(it->path().string());
    } else {
      files[rel] = "<folder>";
    }
  }
  return files;
}

// Names of the files that differ between two snapshots (added, removed or changed).
std::vector<std::string> changed(const std::map<std::string, std::string>& before,
                                 const std::map<std::string, std::string>& after) {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : after)
    if (!before.count(name) || before.at(name) != bytes) names.push_back(name);
  for (const auto& [name, bytes] : before)
    if (!after.count(name)) names.push_back(name);
  return names;
}

// A command line refused before any work, and what its error must say.
struct Refusal {
  std::string args, message;
};

// Each refusal exits 2 with its message, prints no result and leaves every file under `root`
// as it was: nothing written, nothing removed.
void check_refused(const std::string& root, const std::vector<Refusal>& refusals) {
  for (const auto& c : refusals) {
    INFO(c.args);
    const auto before = snapshot(root);
    const auto r = run_wavedir(c.args);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK(r.out.empty());
    CHECK(changed(before, snapshot(root)).empty());
  }
}

// The comma-separated fields of a line.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// Runs `script` with bash -c; returns its exit status.
int bash(const std::string& script) {
  std::string quoted;
  for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return std::system(("bash -c '" + quoted + "'").c_str());
}

}  // namespace

TEST_CASE("every command refuses an output that is one of its inputs, exit 2 before any work, nothing touched",
          "[e2e][outputs]") {
  TempDir dir;
  const auto p = pipeline(dir);
  const std::string test_windows = p.win + "/test.safetensors", train_windows = p.win + "/train.safetensors";
  const auto cfg = dir.write("clean.json", R"({"clean": {"gap_s": 1}})");
  fs::create_symlink(p.raw, dir.file("raw-link.csv"));
  fs::create_hard_link(p.model, dir.file("model-hard.safetensors"));
  fs::create_directories(dir.file("segs"));
  fs::copy_file(p.seg, dir.file("segs/seg.csv"));
  fs::create_directories(dir.file("simcfg"));
  fs::copy_file(source_path("configs/sim/pool-small.json"), dir.file("simcfg/sim.json"));
  const auto clean_report = dir.file("clean-report.json");
  require_ok("clean --input " + p.raw + " --out " + dir.file("c2.csv") + " --report " + clean_report);
  const std::string dotted = dir.path() + "/./win/../raw.csv";
  const std::string body_model = " --set 'train.model={\"type\": \"lstm\", \"hidden\": 4, \"layers\": 1}' --set train.epochs=1";

  const std::vector<Refusal> cases = {
      {"clean --input " + p.raw + " --out " + dir.file("o.csv") + " --report " + p.raw,
       "--report " + p.raw + " is the same file as --input " + p.raw},
      {"clean --input " + p.raw + " --out " + dir.file("o.csv") + " --report " + dir.file("o.csv"),
       "--report " + dir.file("o.csv") + " is the same file as --out " + dir.file("o.csv")},
      {"clean --input " + p.raw + " --config " + cfg + " --out " + dir.file("o.csv") + " --report " + cfg,
       "--report " + cfg + " is the same file as --config " + cfg},
      {"clean --input " + p.raw + " --out " + dotted, "--out " + dotted + " is the same file as --input " + p.raw},
      {"clean --input " + p.raw + " --out " + dir.file("raw-link.csv"),
       "--out " + dir.file("raw-link.csv") + " is the same file as --input " + p.raw},
      {"segment --input " + p.clean + " --transects " + p.transects + " --out " + p.transects,
       "--out " + p.transects + " is the same file as --transects " + p.transects},
      {"segment --input " + p.clean + " --out " + dir.file("s2.csv") + " --report " + p.clean,
       "--report " + p.clean + " is the same file as --input " + p.clean},
      {"window --input " + dir.file("segs/seg.csv") + " --out " + dir.file("segs") + " --set window.wave_dir_deg=30",
       "--out " + dir.file("segs") + " is a folder that holds --input " + dir.file("segs/seg.csv")},
      {"train --data " + p.win + " --out " + train_windows + body_model,
       "--out " + train_windows + " is the same file as --data " + train_windows},
      {"train --data " + train_windows + " --out " + dir.file("m2.safetensors") + " --report " + train_windows + body_model,
       "--report " + train_windows + " is the same file as --data " + train_windows},
      {"train --data " + p.win + " --out " + dir.file("m2.safetensors") + " --epochs-log " + dir.file("m2.safetensors") + body_model,
       "--epochs-log " + dir.file("m2.safetensors") + " is the same file as --out " + dir.file("m2.safetensors")},
      {"eval --model " + p.model + " --data " + test_windows + " --report " + p.model,
       "--report " + p.model + " is the same file as --model " + p.model},
      {"eval --model " + p.model + " --data " + test_windows + " --report " + dir.file("e.json") + " --predictions " + test_windows,
       "--predictions " + test_windows + " is the same file as --data " + test_windows},
      {"spectral --mode vessel --input " + p.seg + " --report " + p.seg, "--report " + p.seg + " is the same file as --input " + p.seg},
      {"predict --model " + p.model + " --input " + p.raw + " --out " + dir.file("model-hard.safetensors"),
       "--out " + dir.file("model-hard.safetensors") + " is the same file as --model " + p.model},
      {"predict --model " + p.model + " --input " + p.raw + " --out " + dir.file("pr.csv") + " --report " + p.raw,
       "--report " + p.raw + " is the same file as --input " + p.raw},
      {"simulate --config " + dir.file("simcfg/sim.json") + " --out " + dir.file("simcfg"),
       "--out " + dir.file("simcfg") + " is a folder that holds --config " + dir.file("simcfg/sim.json")},
      {"compare --data " + p.win + " --out " + p.win, "--out " + p.win + " is a folder that holds --data " + train_windows},
      {"sweep --input " + dir.file("segs/seg.csv") + " --out " + dir.file("segs"),
       "--out " + dir.file("segs") + " is a folder that holds --input " + dir.file("segs/seg.csv")},
      {"sweep --data " + p.win + " --out " + p.win, "--out " + p.win + " is a folder that holds --data " + train_windows},
      {"sweep merge --out " + p.win + " " + p.win, "--out " + p.win + "/sweep.json is inside the folder shard " + p.win},
      {"check --new " + clean_report + " --baseline " + clean_report + " --report " + clean_report,
       "--report " + clean_report + " is the same file as --new " + clean_report},
  };
  check_refused(dir.path(), cases);
}

TEST_CASE("a failed command leaves none of its outputs: every place is checked before any work", "[e2e][outputs]") {
  TempDir dir;
  const auto p = pipeline(dir);
  const std::string model = " --set 'train.model={\"type\": \"lstm\", \"hidden\": 4, \"layers\": 1}' --set train.epochs=1";
  const std::vector<Refusal> cases = {
      // The report's folder is missing: before, clean wrote out.csv and then failed.
      {"clean --input " + p.raw + " --out " + dir.file("out.csv") + " --report " + dir.file("nodir/r.json"),
       "--report " + dir.file("nodir/r.json") + ": the folder " + dir.file("nodir") + " does not exist"},
      {"clean --input " + p.raw + " --out " + dir.file("out.csv") + " --report " + p.win,
       "--report " + p.win + ": is a folder, give a file name"},
      {"segment --input " + p.clean + " --out " + dir.file("s.csv") + " --report " + dir.file("nodir/r.json"),
       "does not exist"},
      // train: a missing report or epochs-log folder, and --out naming a folder, before training.
      {"train --data " + p.win + " --out " + dir.file("m.safetensors") + " --report " + dir.file("nodir/r.json") + model,
       "--report " + dir.file("nodir/r.json") + ": the folder " + dir.file("nodir") + " does not exist"},
      {"train --data " + p.win + " --out " + dir.file("m.safetensors") + " --epochs-log " + dir.file("nodir/e.jsonl") + model,
       "--epochs-log " + dir.file("nodir/e.jsonl") + ": the folder"},
      {"train --data " + p.win + " --out " + dir.path() + "/sub/" + model, "--out " + dir.path() + "/sub/: is a folder, give a file name"},
      {"eval --model " + p.model + " --data " + p.win + "/test.safetensors --report " + dir.file("e.json") + " --predictions " +
           dir.file("nodir/p.csv"),
       "--predictions " + dir.file("nodir/p.csv") + ": the folder"},
      {"spectral --mode vessel --input " + p.seg + " --report " + dir.file("sp.json") + " --series " + dir.file("nodir/s.csv"),
       "--series " + dir.file("nodir/s.csv") + ": the folder"},
      {"predict --model " + p.model + " --input " + p.raw + " --out " + dir.file("pr.csv") + " --report " + dir.file("nodir/r.json"),
       "--report " + dir.file("nodir/r.json") + ": the folder"},
      {"window --input " + p.seg + " --out " + p.raw + " --set window.wave_dir_deg=30", "--out " + p.raw + ": exists and is not a folder"},
      {"simulate --config " + source_path("configs/sim/pool-small.json") + " --out " + p.raw + "/sim",
       "--out " + p.raw + "/sim: cannot be created"},
  };
  check_refused(dir.path(), cases);

  // Zero training windows: exit 1 before training, no checkpoint (incomplete or not).
  wavedir::data::WindowSet empty;
  empty.n = 5;
  empty.steps = 4;
  empty.features = 1;
  empty.rate_hz = kRateHz;
  empty.feature_names = {"accel_x"};
  empty.feature_mean = {0.0};
  empty.feature_std = {1.0};
  wavedir::data::save_windows(empty, dir.file("empty.safetensors"));
  const auto before = snapshot(dir.path());
  const auto r = run_wavedir("train --data " + dir.file("empty.safetensors") + " --out " + dir.file("m.safetensors") + model);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(dir.file("empty.safetensors") + ": no training window to train on"));
  CHECK(changed(before, snapshot(dir.path())).empty());
}

TEST_CASE("multi-file outputs are all or nothing: window's three files, simulate's logs and truth.json", "[e2e][outputs]") {
  TempDir dir;
  const auto p = pipeline(dir);
  // A folder where window's test.safetensors goes: the rename of that one file would fail.
  // Before the transaction, train.safetensors was already in place by then.
  fs::create_directories(dir.file("w2/test.safetensors"));
  auto before = snapshot(dir.path());
  auto r = run_wavedir("window --input " + p.seg + " --out " + dir.file("w2") + " --set window.n=5 --set window.wave_dir_deg=30");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(dir.file("w2/test.safetensors") + ": is a folder"));
  CHECK(changed(before, snapshot(dir.path())).empty());
  // The same for simulate with a folder where truth.json goes (written after the logs).
  fs::create_directories(dir.file("sim/truth.json"));
  before = snapshot(dir.path());
  r = run_wavedir("simulate --config " + source_path("configs/sim/pool-small.json") + " --out " + dir.file("sim"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(dir.file("sim/truth.json") + ": is a folder"));
  CHECK(changed(before, snapshot(dir.path())).empty());
  // And a successful window run replaces all three files together, leaving no temporary.
  fs::remove(dir.file("w2/test.safetensors"));
  require_ok("window --input " + p.seg + " --out " + dir.file("w2") + " --set window.n=5 --set window.wave_dir_deg=30");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.file("w2"))) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"report.json", "test.safetensors", "train.safetensors"});
}

TEST_CASE("a folder input is hashed as its files: clean --format on an sbgBasicLogger folder, eval --data FOLDER",
          "[e2e][outputs][formats]") {
  TempDir dir;
  const auto p = pipeline(dir);
  const auto folder = write_sbg_folder(dir, "sbg");
  const std::string format = source_path("configs/formats/sbg-basic-logger.json");
  // Before, the report hashed the folder as a file: "read error while hashing", exit 1, and
  // the cleaned CSV was left behind.
  auto r = run_wavedir("clean --format " + format + " --input " + folder + " --out " + dir.file("sbg.clean.csv") + " --report " +
                       dir.file("sbg.clean.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto report = Json::parse(read_text(dir.file("sbg.clean.json")));
  CHECK(report["inputs"][0]["path"] == folder);
  CHECK(report["inputs"][0]["sha256"] == wavedir::sha256_folder_hex(folder));
  CHECK(report["counts"]["rows_in"].get<int>() > 3000);
  // eval scores the folder like a log, with the model trained on the same legs as a CSV.
  r = run_wavedir("eval --model " + p.model + " --format " + format + " --data " + folder + " --reference-dir 30 --report " +
                  dir.file("sbg.eval.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto eval = Json::parse(read_text(dir.file("sbg.eval.json")));
  CHECK(eval["inputs"][1]["path"] == folder);
  CHECK(eval["inputs"][1]["sha256"] == wavedir::sha256_folder_hex(folder));
  CHECK(eval["results"]["windows"].get<int>() > 0);
  // Writing into the folder that is the input is refused.
  r = run_wavedir("clean --format " + format + " --input " + folder + " --out " + folder + "/clean.csv");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--out " + folder + "/clean.csv is inside the folder --input " + folder));
}

TEST_CASE("every command line of docs/formats.md runs on the shipped formats and fixtures", "[e2e][formats]") {
  TempDir dir;
  const std::string doc = read_text(source_path("docs/formats.md"));
  // `wavedir clean --input FOLDER --format configs/formats/sbg-basic-logger.json` on the sample
  // export of tests/fixtures/sbg/ (the format's "the input is FOLDER").
  const std::string sbg = source_path("tests/fixtures/sbg");
  REQUIRE_THAT(doc, Catch::Contains("configs/formats/sbg-basic-logger.json"));
  auto r = run_wavedir("clean --input " + sbg + " --format " + source_path("configs/formats/sbg-basic-logger.json") +
                       " --out " + dir.file("sbg.csv") + " --report " + dir.file("sbg.json") + " --set clean.stationary.speed_mps=0");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  if (r.exit_code == 0) CHECK(Json::parse(read_text(dir.file("sbg.json")))["inputs"][0]["sha256"] == wavedir::sha256_folder_hex(sbg));

  // The canonical format on a canonical CSV: the identity.
  const auto raw = write_raw(dir, "raw.csv");
  r = run_wavedir("clean --input " + raw + " --format " + source_path("configs/formats/canonical.json") + " --out " +
                  dir.file("canon.csv"));
  INFO(r.err);
  CHECK(r.exit_code == 0);

  // The worked example: its format file is the JSON block the document gives for logger-v2.json,
  // its log the layout the document shows, in g, degrees and feet.
  const std::string marker = "Its format file, `configs/formats/logger-v2.json`:";
  const auto at = doc.find(marker);
  REQUIRE(at != std::string::npos);
  const auto open = doc.find("```json\n", at), close = doc.find("```", open + 8);
  REQUIRE(open != std::string::npos);
  REQUIRE(close != std::string::npos);
  const auto format = dir.write("logger-v2.json", doc.substr(open + 8, close - open - 8));
  const std::string header_block = "Logger v2.1 export\n";
  REQUIRE_THAT(doc, Catch::Contains(header_block + "time_ms;AccX;"));
  std::ostringstream log;
  log.precision(12);
  log << "Logger v2.1 export\n"
         "time_ms;AccX;AccY;AccZ;GyrX;GyrY;GyrZ;Heading;Pitch;Roll;Vn;Ve;Vd;Height_ft;HeavePer;Heave;HeaveAcc\n"
         "ms;g;g;g;deg/s;deg/s;deg/s;deg;deg;deg;m/s;m/s;m/s;ft;s;m;m/s2\n";
  const auto columns = wavedir::test::stream_log_columns();
  auto value = [&](const std::vector<double>& row, const std::string& c) {
    return row[static_cast<std::size_t>(std::find(columns.begin(), columns.end(), c) - columns.begin())];
  };
  const double g = 9.80665, deg = 180.0 / M_PI;
  for (int i = 0; i < 50 * 60; ++i) {
    const auto row = wavedir::test::stream_log_row(i / 50.0, i < 1500 ? 0.0 : 2.0, 1.0);
    log << i * 20 << ";" << value(row, "accel_x") / g << ";" << value(row, "accel_y") / g << ";" << value(row, "accel_z") / g
        << ";" << value(row, "gyro_x") * deg << ";" << value(row, "gyro_y") * deg << ";" << value(row, "gyro_z") * deg << ";"
        << value(row, "yaw") * deg << ";" << value(row, "pitch") * deg << ";" << value(row, "roll") * deg << ";"
        << value(row, "north_vel") << ";" << value(row, "east_vel") << ";" << value(row, "down_vel") << ";"
        << value(row, "alt") / 0.3048 << ";" << value(row, "heave_period") << ";" << value(row, "heave_motion") << ";"
        << value(row, "heave_accel") << "\n";
  }
  const auto run1 = dir.write("data/run1.csv", log.str());
  r = run_wavedir("clean --input " + run1 + " --format " + format + " --out " + dir.file("run1.clean.csv") + " --report " +
                  dir.file("run1.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(Json::parse(read_text(dir.file("run1.json")))["counts"]["rows_in"] == 3000);
  // By hand, at the first cleaned row's time t0: yaw 0 rad; alt (feet times 0.3048) 12 m plus
  // the heave 0.05 sin(w t0) plus 0.01 t0; accel_z (g times 9.80665) -9.81 + w^2 heave, within
  // the fixture's noise of 0.002.
  std::istringstream cleaned(read_text(dir.file("run1.clean.csv")));
  std::string header_line, first;
  std::getline(cleaned, header_line);
  std::getline(cleaned, first);
  const auto names = split(header_line), cells = split(first);
  REQUIRE(names.size() == cells.size());
  auto cell = [&](const std::string& c) {
    return std::stod(cells[static_cast<std::size_t>(std::find(names.begin(), names.end(), c) - names.begin())]);
  };
  const double t0 = cell("time");
  CHECK(cell("yaw") == Approx(0.0).margin(1e-9));
  CHECK(cell("alt") == Approx(12.0 + 0.05 * std::sin(2 * M_PI / 2.2 * t0) + 0.01 * t0).margin(1e-6));
  const double w = 2 * M_PI / 2.2;
  CHECK(cell("accel_z") == Approx(-9.81 + w * w * 0.05 * std::sin(w * t0)).margin(0.003));

  // Sofar Spotter: `wavedir spectral --mode buoy --input displacement.csv --format
  // configs/formats/spotter-displacement.json --out r.json`.
  REQUIRE_THAT(doc, Catch::Contains("--mode buoy --input displacement.csv --format"));
  r = run_wavedir("spectral --mode buoy --input " + source_path("tests/fixtures/spotter/displacement.csv") + " --format " +
                  source_path("configs/formats/spotter-displacement.json") + " --report " + dir.file("r.json"));
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(file_exists(dir.file("r.json")));
}

TEST_CASE("a run killed with SIGKILL leaves a temporary that the next run writing that output removes",
          "[e2e][outputs]") {
  TempDir dir;
  const auto raw = write_raw(dir, "raw.csv", 600.0);
  const std::string text = read_text(raw);
  // clean reads a FIFO: the header and 3 MB of rows (more than its 1 MiB reads) arrive, then the
  // writer waits, so clean is running with its temporary open when it is killed.
  const std::string fifo = dir.file("in.fifo"), out = dir.file("out.csv");
  REQUIRE(text.size() > 4000000);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  dir.write("head.csv", text.substr(0, text.find('\n', 3000000) + 1));
  const std::string script = "(cat " + dir.file("head.csv") + "; exec sleep 30) > " + fifo + " 2>/dev/null & feeder=$!; " +
                             WAVEDIR_BINARY +
                             " clean --input " + fifo + " --out " + out + " >/dev/null 2>&1 & pid=$!; " +
                             "for i in $(seq 1 1000); do ls " + dir.path() + "/.out.csv.$pid.*.tmp >/dev/null 2>&1 && break; " +
                             "sleep 0.01; done; kill -KILL $pid; wait $pid; echo $? > " + dir.file("rc") + "; echo $pid > " +
                             dir.file("pid") + "; kill $feeder; wait $feeder 2>/dev/null; true";
  REQUIRE(bash(script) == 0);
  CHECK(std::stoi(read_text(dir.file("rc"))) == 128 + 9);
  const std::string killed = std::to_string(std::stol(read_text(dir.file("pid"))));
  std::vector<std::string> stale;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".out.csv." + killed + ".", 0) == 0) stale.push_back(name);
  }
  REQUIRE(stale.size() == 1);  // what SIGKILL leaves
  CHECK_FALSE(file_exists(out));
  // Beside it: a temporary of a live process (this test), another output's, and a user's file.
  const std::string live = ".out.csv." + std::to_string(::getpid()) + ".0.tmp";
  dir.write(live, "a live writer's");
  dir.write(".other.csv." + killed + ".0.tmp", "another output's");
  dir.write("notes.tmp", "the user's");
  require_ok("clean --input " + raw + " --out " + out);
  CHECK(file_exists(out));
  CHECK_FALSE(file_exists(dir.file(stale[0])));
  CHECK(file_exists(dir.file(live)));
  CHECK(file_exists(dir.file(".other.csv." + killed + ".0.tmp")));
  CHECK(file_exists(dir.file("notes.tmp")));
}

TEST_CASE("eval on a raw log removes the scratch folders a killed earlier eval left in TMPDIR", "[e2e][outputs]") {
  TempDir dir;
  const auto p = pipeline(dir);
  const std::string tmp = dir.file("tmp");
  fs::create_directories(tmp);
  // What SIGKILL leaves: the scratch of a process that no longer runs (no pid is this high), beside
  // a live process's scratch (this test's pid) and a user's folder of a similar name.
  const std::string stale = tmp + "/wavedir-eval-99999999-AbC123", live = tmp + "/wavedir-eval-" + std::to_string(::getpid()) + "-XyZ789",
                    user = tmp + "/wavedir-eval-notes";
  for (const auto& d : {stale, live, user}) {
    fs::create_directories(d);
    dir.write(fs::relative(d, dir.path()).string() + "/c.csv", "time\n");
  }
  setenv("TMPDIR", tmp.c_str(), 1);
  const auto r = run_wavedir("eval --model " + p.model + " --data " + p.raw + " --reference-dir 30 --report " + dir.file("raw.eval.json"));
  unsetenv("TMPDIR");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live + "/c.csv"));
  CHECK(fs::exists(user + "/c.csv"));
  int left = 0;  // eval's own scratch is gone too
  for (const auto& e : fs::directory_iterator(tmp)) left += e.path().filename().string().rfind("wavedir-eval-", 0) == 0;
  CHECK(left == 2);
}

TEST_CASE("a sweep removes the window-set and trial temporaries of a killed earlier run", "[e2e][outputs][sweep]") {
  TempDir dir;
  const auto p = pipeline(dir);
  const std::string args = "sweep --input " + p.seg + " --out " + dir.file("sw") +
                           " --set window.n=5 --set window.wave_dir_deg=30 --set window.features=body --set train.epochs=1"
                           " --set 'train.model={\"type\": \"lstm\", \"hidden\": 4, \"layers\": 1}'"
                           " --set 'sweep.grid={\"train.lr\": [0.001]}'";
  require_ok(args);
  // What a run killed while windowing and while writing a trial leaves, with the pid of a
  // process that has exited (this shell's child), beside a live one's.
  REQUIRE(bash("sh -c 'echo $$' > " + dir.file("dead")) == 0);
  const std::string dead = std::to_string(std::stol(read_text(dir.file("dead"))));
  const std::string live = std::to_string(::getpid());
  fs::create_directories(dir.file("sw/windows/.tmp-0123456789abcdef-" + dead + "/sub"));
  dir.write("sw/windows/.tmp-0123456789abcdef-" + dead + "/.train.safetensors." + dead + ".0.tmp", "partial");
  fs::create_directories(dir.file("sw/windows/.tmp-0123456789abcdef-" + live));
  dir.write("sw/trials/.x.json." + dead + ".3.tmp", "partial");
  dir.write("sw/.sweep.json." + dead + ".9.tmp", "partial");
  require_ok(args + " --set 'sweep.seeds=[0, 1]'");  // one more trial to run
  CHECK_FALSE(file_exists(dir.file("sw/windows/.tmp-0123456789abcdef-" + dead)));
  CHECK(file_exists(dir.file("sw/windows/.tmp-0123456789abcdef-" + live)));
  CHECK_FALSE(file_exists(dir.file("sw/trials/.x.json." + dead + ".3.tmp")));
  CHECK_FALSE(file_exists(dir.file("sw/.sweep.json." + dead + ".9.tmp")));
  CHECK(file_exists(dir.file("sw/sweep.json")));
}
