// End to end: the model shipped in datasets/models/ (its card: datasets/models/README.md) loads
// with this build and scores an unseen randomized sea as docs/generalization.md measured it, and
// predict says which column a log lacks. The log is the first trajectory of
// configs/sim/sea-test.json, simulated alone (the same log as in the study's 40).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_schema.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

using wavedir::test::read_text;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

const std::string kModel = "datasets/models/lstm-vm-body-10s-sea-random.safetensors";
const std::string kSeed1 = "datasets/models/lstm-vm-body-10s-sea-random-seed1.safetensors";
const std::string kSeed2 = "datasets/models/lstm-vm-body-10s-sea-random-seed2.safetensors";
const std::string kSpectral60 = "datasets/models/mlp-spectral-body-60s-sea-random.safetensors";

// The CSV without one column, and only its first `rows` data rows.
std::string without_column(const std::string& csv, const std::string& column, std::size_t rows) {
  std::stringstream in(csv);
  std::string line, out;
  std::size_t drop = std::string::npos, count = 0;
  while (std::getline(in, line) && count++ <= rows) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (drop == std::string::npos)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == column) drop = i;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i == drop) continue;
      if (!out.empty() && out.back() != '\n') out += ',';
      out += cells[i];
    }
    out += '\n';
  }
  return out;
}

// Trajectory k of configs/sim/sea-test.json (the same log as in the study's 40), simulated with
// the ones before it into dir/sim.
std::string sea_test_log(const TempDir& dir, int k) {
  const auto r = run_wavedir("simulate --config " + source_path("configs/sim/sea-test.json") +
                             " --set simulate.randomize.trajectories=" + std::to_string(k + 1) + " --out " + dir.file("sim"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  char name[32];
  std::snprintf(name, sizeof name, "sim/traj_%02d.csv", k);
  return dir.file(name);
}

}  // namespace

// Label slow: under the sanitizers the simulation and the model's 1,149 windows take 100 s (the
// sanitizer step runs eval and predict on real models in the ensemble and predict tests).
TEST_CASE("the shipped model scores an unseen sea and names a column a log lacks", "[e2e][model][slow]") {
  TempDir dir;
  const std::string log = sea_test_log(dir, 0);
  wavedir::test::CommandResult r;

  r = run_wavedir("eval --model " + source_path(kModel) + " --data " + log + " --report " + dir.file("e.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto eval = nlohmann::json::parse(read_text(dir.file("e.json")));
  // docs/generalization.md's run: 1,149 windows, angular score 19.14 deg on this log, the
  // constant predictor 96.37, the calibrated intervals holding 70.5 % and 100 % of the truths:
  // the bounds leave room for another CPU's rounding, not for a model that lost what it learned
  // or its calibration.
  CHECK(eval["results"]["windows"].get<int>() > 1000);
  CHECK(eval["metrics"]["angular_score_deg"].get<double>() < 25.0);
  CHECK(eval["results"]["baselines"]["constant"]["angular_score_deg"].get<double>() > 60.0);
  CHECK(eval["metrics"]["coverage_68_pct"].get<double>() > 55.0);
  CHECK(eval["metrics"]["coverage_68_pct"].get<double>() < 85.0);
  CHECK(eval["metrics"]["coverage_95_pct"].get<double>() > 85.0);

  r = run_wavedir("predict --model " + source_path(kModel) + " --input " + log + " --out " + dir.file("p.csv"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string lines = read_text(dir.file("p.csv"));
  CHECK(std::count(lines.begin(), lines.end(), '\n') > 900);  // one estimate every 0.2 s on steady legs
  // Every estimate states its calibrated 68 % interval (a von Mises model: the column is filled).
  {
    std::stringstream rows(lines);
    std::string header, row;
    std::getline(rows, header);
    std::getline(rows, row);
    const auto cells = [](const std::string& line) {
      std::vector<std::string> out;
      std::stringstream fields(line);
      for (std::string cell; std::getline(fields, cell, ',');) out.push_back(cell);
      return out;
    };
    const auto names = cells(header), values = cells(row);
    const auto at = std::find(names.begin(), names.end(), "interval_68_deg");
    REQUIRE(at != names.end());
    const auto index = static_cast<std::size_t>(at - names.begin());
    REQUIRE(index < values.size());
    CHECK(std::stod(values[index]) > 0.0);
  }

  // A log without heave_accel (one of the 16 body features): refused naming it, nothing written.
  const auto lacking = dir.write("lacking.csv", without_column(read_text(log), "heave_accel", 3000));
  r = run_wavedir("predict --model " + source_path(kModel) + " --input " + lacking + " --out " + dir.file("p2.csv"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("the input has no column 'heave_accel', which the model needs"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("p2.csv")));
}

// The card's other rows: the ensemble of the three calibrated seeds and the MLP on 60 s spectral
// features, on the same log (docs/generalization.md: 1,149 windows at 17.07 deg and 568 at 9.03).
// Label slow: under the sanitizers the simulation and three models take minutes.
TEST_CASE("the shipped ensemble and spectral MLP score the unseen sea", "[e2e][model][slow]") {
  TempDir dir;
  const std::string log = sea_test_log(dir, 0);
  wavedir::test::CommandResult r;
  const std::string seeds = " --model " + source_path(kModel) + " --model " + source_path(kSeed1) + " --model " + source_path(kSeed2);
  r = run_wavedir("eval" + seeds + " --data " + log + " --report " + dir.file("ens.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto ens = nlohmann::json::parse(read_text(dir.file("ens.json")));
  CHECK(ens["results"]["windows"].get<int>() > 1000);
  CHECK(ens["metrics"]["angular_score_deg"].get<double>() < 23.0);
  CHECK(ens["results"]["ensemble"]["members"].size() == 3);
  // The card's calibration of the ensemble (configs/eval/shipped-ensemble.json): the same
  // directions, narrower intervals.
  r = run_wavedir("eval" + seeds + " --data " + log + " --config " + source_path("configs/eval/shipped-ensemble.json") + " --report " +
                  dir.file("cal.json"));
  REQUIRE(r.exit_code == 0);
  const auto cal = nlohmann::json::parse(read_text(dir.file("cal.json")));
  CHECK(cal["metrics"]["angular_score_deg"] == ens["metrics"]["angular_score_deg"]);
  CHECK(cal["metrics"]["coverage_68_pct"].get<double>() < ens["metrics"]["coverage_68_pct"].get<double>());
  CHECK(cal["results"]["ensemble"]["calibration"]["kappa_scale"].get<double>() == 1.29);
  r = run_wavedir("eval --model " + source_path(kSpectral60) + " --data " + log + " --report " + dir.file("spec.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto spec = nlohmann::json::parse(read_text(dir.file("spec.json")));
  CHECK(spec["results"]["windows"].get<int>() > 400);
  CHECK(spec["metrics"]["angular_score_deg"].get<double>() < 15.0);
}

// eval.fuse (docs/metrics.md "Fused estimate") on the same log: the report's results.fused holds
// the learned, spectral and fused rows on the windows where both answer; a spectral estimate of
// negligible concentration leaves the learned row, one of overwhelming concentration the
// spectral row (no outliers in either case).
// Label slow: under the sanitizers six simulated trajectories and five evals take minutes.
TEST_CASE("eval.fuse: the fused row beside the learned and spectral ones on the same windows", "[e2e][model][fused][slow]") {
  TempDir dir;
  wavedir::test::CommandResult r;
  // traj_05: the first of sea-test's logs whose spectral windows are not all flagged.
  const std::string base = "eval --model " + source_path(kModel) + " --data " + sea_test_log(dir, 5) +
                           " --set eval.fuse.window_s=60 --set eval.fuse.outlier=0";
  const auto fused_block = [&](const std::string& kappa, const std::string& name) {
    const auto e = run_wavedir(base + " --set eval.fuse.kappa=" + kappa + " --report " + dir.file(name));
    INFO(e.err);
    REQUIRE(e.exit_code == 0);
    const auto report = nlohmann::json::parse(read_text(dir.file(name)));
    CHECK(wavedir::test::validate_report(report).empty());  // docs/schemas/eval.schema.json's results.fused
    return report["results"]["fused"];
  };
  const auto weak = fused_block("1e-6", "weak.json");
  REQUIRE(weak["windows"].get<int>() > 10);
  const auto median = [](const nlohmann::json& row) { return row["median_abs_err_deg"].get<double>(); };
  CHECK(median(weak["fused"]) == Approx(median(weak["learned"])).margin(0.3));
  const auto strong = fused_block("1e6", "strong.json");
  CHECK(strong["windows"] == weak["windows"]);
  // The predictions CSV gains the spectral and fused directions, filled on the paired windows.
  r = run_wavedir(base + " --predictions " + dir.file("p.csv") + " --report " + dir.file("p.json"));
  REQUIRE(r.exit_code == 0);
  {
    std::stringstream rows(read_text(dir.file("p.csv")));
    std::string header, line;
    std::getline(rows, header);
    CHECK_THAT(header, Catch::EndsWith(",wave_dir_spectral_deg,wave_dir_fused_deg"));
    int paired = 0;
    while (std::getline(rows, line)) paired += line.substr(line.rfind(',') + 1) != "nan";
    CHECK(paired == weak["windows"].get<int>());
  }
  CHECK(median(strong["fused"]) == Approx(median(strong["spectral"])).margin(0.3));
  CHECK(median(strong["learned"]) == median(weak["learned"]));
}

namespace {

// The cells of a CSV by column name, one map per data row.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) names.push_back(cell);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::size_t start = 0;
    for (const auto& name : names) {
      const auto end = line.find(',', start);
      row[name] = line.substr(start, end == std::string::npos ? std::string::npos : end - start);
      start = end == std::string::npos ? line.size() : end + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

// The fused estimate in a stream (docs/metrics.md "Fused estimate"): predict fuses each steady
// estimate with the trailing spectral window of the stream's steady rows, and eval --causal
// scores the same pairs: its fused directions are predict's, row by row.
TEST_CASE("eval.fuse in a stream: predict and eval --causal fuse the same windows", "[e2e][model][fused][slow]") {
  TempDir dir;
  const std::string log = sea_test_log(dir, 5);
  const std::string fuse = " --model " + source_path(kModel) + " --set eval.fuse.window_s=60";
  auto r = run_wavedir("predict" + fuse + " --input " + log + " --out " + dir.file("p.csv") + " --report " + dir.file("p.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto predict = nlohmann::json::parse(read_text(dir.file("p.json")));
  CHECK(wavedir::test::validate_report(predict).empty());
  const auto& block = predict["results"]["fuse"];
  CHECK(block["window_s"].get<double>() == 60.0);
  CHECK(block["windows"].get<int>() > 10);
  const int fused = block["fused"].get<int>();
  CHECK(fused > 100);  // 587 on this log with this build (batch eval pairs 848)
  const auto streamed = csv_rows(read_text(dir.file("p.csv")));
  std::map<std::string, std::pair<std::string, std::string>> by_time;
  int filled = 0;
  for (const auto& row : streamed) {
    const auto& f = row.at("wave_dir_fused_deg");
    filled += !f.empty();
    if (!f.empty()) CHECK(row.at("steady") == "1");  // only steady estimates fuse
    by_time[row.at("time")] = {row.at("wave_dir_spectral_deg"), f};
  }
  CHECK(filled == fused);

  r = run_wavedir("eval --causal" + fuse + " --data " + log + " --predictions " + dir.file("c.csv") + " --report " + dir.file("c.json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto eval = nlohmann::json::parse(read_text(dir.file("c.json")));
  CHECK(wavedir::test::validate_report(eval).empty());
  const auto& rows = eval["results"]["fused"];
  CHECK(rows["windows"].get<int>() == fused);
  for (const std::string name : {"learned", "spectral", "fused"}) CHECK(rows[name]["median_abs_err_deg"].is_number());
  int compared = 0;
  for (const auto& row : csv_rows(read_text(dir.file("c.csv")))) {
    const auto found = by_time.find(row.at("time"));
    REQUIRE(found != by_time.end());
    const auto& [spectral, fused_dir] = found->second;
    if (row.at("wave_dir_fused_deg") == "nan") {
      CHECK(fused_dir.empty());
      continue;
    }
    REQUIRE_FALSE(fused_dir.empty());
    CHECK(std::stod(row.at("wave_dir_fused_deg")) == Approx(std::stod(fused_dir)).margin(1e-9));
    CHECK(std::stod(row.at("wave_dir_spectral_deg")) == Approx(std::stod(spectral)).margin(1e-9));
    ++compared;
  }
  CHECK(compared == fused);
}
