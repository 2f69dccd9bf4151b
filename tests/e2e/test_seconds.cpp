// Windows in seconds end to end (docs/design.md §4, "Resampling"): window.duration_s and
// window.rate_hz resample pool-small to 5 Hz windows of 4 s; a model trained on them scores
// a 40 Hz log the same in eval (the batch window stage) as in eval --causal and predict (the
// streaming Predictor); a rate above the logs' and an n that disagrees with duration_s are
// refused, naming the key, with nothing written.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "json_schema.hpp"
#include "pool_small.hpp"
#include "run_command.hpp"
#include "run_ok.hpp"
#include "stream_fixture.hpp"
#include "temp_dir.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/io/safetensors.hpp"

using Json = nlohmann::json;
using wavedir::test::file_exists;
using wavedir::test::read_text;
using wavedir::test::run_ok;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    out.push_back(cells);
  }
  return out;
}

// 40 s straight at 1 m/s, 40 Hz: one transect for segment, steady for the stream, nothing
// for clean to drop.
std::string straight_log() {
  std::string text = wavedir::test::stream_csv_header();
  for (int i = 0; i < 1600; ++i) text += wavedir::test::stream_csv_line(wavedir::test::stream_log_row(i / 40.0, 0.7, 1.0));
  return text;
}

const std::string kSeconds = " --set window.duration_s=4 --set window.rate_hz=5";

}  // namespace

TEST_CASE("windows in seconds: batch eval, eval --causal and predict agree on a log", "[e2e][seconds]") {
  TempDir dir;
  const std::string inputs = wavedir::test::pool_small_segments(dir);
  const std::string win = dir.file("win");
  const Json w = run_ok("window --config " + source_path("configs/window/body-trajectory.json") + kSeconds + inputs +
                        " --out " + win);
  CHECK(w["results"]["n"] == 20);
  CHECK(w["results"]["rate_hz"] == 5.0);
  CHECK(w["results"]["resample"]["input_rate_hz"] == 40.0);
  CHECK(w["results"]["resample"]["cutoff_hz"] == 1.25);
  CHECK(w["results"]["duration_s"] == 4.0);
  CHECK(wavedir::test::validate_report(w).empty());  // docs/schemas/window.schema.json
  const auto set = wavedir::data::load_windows(win + "/train.safetensors");
  CHECK(set.n == 20);
  CHECK(set.steps == 19);
  CHECK(set.rate_hz == 5.0);
  REQUIRE(set.count > 10);
  CHECK(set.info["resample"]["rate_hz"] == 5.0);

  const std::string model = dir.file("m.safetensors");
  run_ok("train --set train.model.hidden=4 --set train.epochs=2 --set train.batch_size=64 --data " + win + " --out " + model);
  const auto file = wavedir::io::SafetensorsFile::load(model);
  CHECK(file.metadata.at("n") == "20");
  CHECK(Json::parse(file.metadata.at("windows_info"))["resample"]["input_rate_hz"] == 40.0);

  const std::string log = dir.write("straight.csv", straight_log());
  run_ok("eval --model " + model + " --data " + log + " --predictions " + dir.file("batch.csv") + " --report " + dir.file("b.json"));
  run_ok("eval --causal --model " + model + " --data " + log + " --predictions " + dir.file("causal.csv") + " --report " +
         dir.file("c.json"));
  const auto p = run_wavedir("predict --model " + model + " --input " + log + " --out " + dir.file("pred.csv"));
  INFO(p.err);
  REQUIRE(p.exit_code == 0);

  const auto batch = csv_rows(read_text(dir.file("batch.csv")));
  const auto causal = csv_rows(read_text(dir.file("causal.csv")));
  const auto streamed = csv_rows(read_text(dir.file("pred.csv")));
  REQUIRE(batch.at(0) == causal.at(0));
  // 40 s at 5 Hz from t = 0: 200 resampled rows, the first window's target the 20th (t = 3.8 s).
  REQUIRE(streamed.size() == 1 + 181);
  REQUIRE(causal.size() == batch.size());
  REQUIRE(batch.size() == streamed.size());
  const auto& columns = batch[0];
  REQUIRE(columns.at(0) == "time");
  for (std::size_t i = 1; i < batch.size(); ++i) {
    INFO("row " << i);
    CHECK(std::stod(batch[i][0]) == Approx(3.8 + 0.2 * static_cast<double>(i - 1)).margin(1e-9));
    for (std::size_t k = 0; k < columns.size(); ++k) {
      INFO(columns[k]);
      if (batch[i][k] == "nan") {
        CHECK(causal[i][k] == "nan");
        continue;
      }
      // The same resampled rows (time, yaw, truth, position exactly); the model's output through
      // the batch forward and through the stream's projected rows agree to float rounding.
      CHECK(std::stod(causal[i][k]) == Approx(std::stod(batch[i][k])).margin(1e-5));
      CHECK(std::stod(streamed[i][k]) == Approx(std::stod(causal[i][k])).margin(1e-9));
    }
    CHECK(causal[i][0] == batch[i][0]);
    CHECK(causal[i][1] == batch[i][1]);
  }
}

TEST_CASE("windows in seconds: a rate above the logs', or an n that disagrees, is refused with nothing written",
          "[e2e][seconds]") {
  TempDir dir;
  const std::string inputs = wavedir::test::pool_small_segments(dir);
  const std::string cfg = " --config " + source_path("configs/window/body-trajectory.json");
  {
    const auto r = run_wavedir("window" + cfg + " --set window.rate_hz=80" + inputs + " --out " + dir.file("w1"));
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("/window/rate_hz") && Catch::Contains("80 Hz") && Catch::Contains("40 Hz"));
    CHECK_FALSE(file_exists(dir.file("w1/train.safetensors")));
  }
  {  // the rate stated: `check` and every command report it before any work
    const auto r = run_wavedir("window" + cfg + kSeconds + " --set window.n=12" + inputs + " --out " + dir.file("w2"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("/window/n") && Catch::Contains("duration_s"));
    CHECK_FALSE(file_exists(dir.file("w2/train.safetensors")));
    const auto c = run_wavedir("check" + cfg + kSeconds + " --set window.n=12");
    CHECK(c.exit_code == 2);
    CHECK_THAT(c.err, Catch::Contains("/window/n"));
  }
  {  // the logs' rate: known once they are read
    const auto r = run_wavedir("window" + cfg + " --set window.duration_s=4 --set window.n=12" + inputs + " --out " + dir.file("w3"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("/window/n") && Catch::Contains("160 rows at 40 Hz"));
    CHECK_FALSE(file_exists(dir.file("w3/train.safetensors")));
  }
  {
    const auto r = run_wavedir("window" + cfg + " --set window.duration_s=0.1 --set window.rate_hz=5" + inputs + " --out " +
                               dir.file("w4"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("/window/duration_s") && Catch::Contains("at least 2"));
  }
  {  // a rate within 2 % of the logs' is the logs' rows as they are: the same windows as null
    run_ok("window" + cfg + inputs + " --out " + dir.file("a"));
    run_ok("window" + cfg + " --set window.rate_hz=39.5" + inputs + " --out " + dir.file("b"));
    const auto a = wavedir::data::load_windows(dir.file("a/train.safetensors"));
    const auto b = wavedir::data::load_windows(dir.file("b/train.safetensors"));
    CHECK(a.X == b.X);
    CHECK_FALSE(b.info.contains("resample"));
  }
}

// The MLP on spectral input (docs/spectral.md "Spectral features") through the CLI: trained on
// 4 s windows at 5 Hz (19 input rows, bins 0.26 Hz apart: bands 0.6 to 2.4 Hz), it scores a log the same in
// batch eval as in predict (the stream feeds its input stage the same windows); windows without
// heave are refused naming the feature, with nothing written.
TEST_CASE("spectral input: train, eval and predict agree, and windows without heave are refused", "[e2e][seconds][spectral]") {
  TempDir dir;
  const std::string inputs = wavedir::test::pool_small_segments(dir);
  const std::string cfg = " --config " + source_path("configs/window/body-trajectory.json") +
                          " --set window.duration_s=4 --set window.rate_hz=5";
  const std::string win = dir.file("win");
  run_ok("window" + cfg + inputs + " --out " + win);
  const std::string spectral = " --set train.model.type=mlp --set train.model.input=spectral --set train.model.units=[8]"
                               " --set train.model.bands_hz=[0.6,1.2,2.4] --set train.epochs=2";
  const std::string model = dir.file("m.safetensors");
  const Json t = run_ok("train" + spectral + " --data " + win + " --out " + model);
  CHECK(t["results"]["model"]["input"] == "spectral");
  CHECK(t["results"]["model"]["window"]["rate_hz"] == 5.0);
  const std::string log = dir.write("straight.csv", straight_log());
  run_ok("eval --model " + model + " --data " + log + " --predictions " + dir.file("batch.csv") + " --report " + dir.file("b.json"));
  const auto p = run_wavedir("predict --model " + model + " --input " + log + " --out " + dir.file("pred.csv"));
  INFO(p.err);
  REQUIRE(p.exit_code == 0);
  const auto batch = csv_rows(read_text(dir.file("batch.csv")));
  const auto streamed = csv_rows(read_text(dir.file("pred.csv")));
  REQUIRE(batch.size() == streamed.size());
  REQUIRE(batch.size() > 100);
  const auto& columns = batch[0];
  const auto at = std::find(columns.begin(), columns.end(), "rel_pred_deg");
  REQUIRE(at != columns.end());
  const auto k = static_cast<std::size_t>(at - columns.begin());
  for (std::size_t i = 1; i < batch.size(); ++i) {
    INFO("row " << i);
    CHECK(std::stod(streamed[i][k]) == Approx(std::stod(batch[i][k])).margin(1e-3));
  }

  const std::string no_heave = dir.file("no-heave");
  run_ok("window" + cfg + " --set 'window.features=[\"accel_x\",\"pitch_sine\",\"roll_sine\"]'" + inputs + " --out " + no_heave);
  const auto r = run_wavedir("train" + spectral + " --data " + no_heave + " --out " + dir.file("x.safetensors"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("lack heave_motion") && Catch::Contains("window.features"));
  CHECK_FALSE(file_exists(dir.file("x.safetensors")));
}
