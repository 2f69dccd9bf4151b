// End to end: simulate pool-small, clean it against the injected faults, then window, train
// and evaluate with the real binary.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "wavedir/io/csv.hpp"

using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {
nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
std::vector<double> times_of(const std::string& csv) {
  wavedir::io::CsvReader r(csv);
  const int t = r.require_column("time");
  std::vector<double> out;
  while (r.next()) out.push_back(r.number(t));
  return out;
}
}  // namespace

TEST_CASE("simulate pool-small then clean removes the injected faults", "[e2e][sim]") {
  TempDir dir;
  auto r = run_wavedir("simulate --config " + source_path("configs/sim/pool-small.json") + " --out " + dir.file("sim"));
  REQUIRE(r.exit_code == 0);
  const auto truth = read_json(dir.file("sim/truth.json"));
  for (const auto& traj : truth["trajectories"]) {
    const std::string file = traj["file"];
    const std::string name = file.substr(0, file.size() - 4);
    r = run_wavedir("clean --config " + source_path("configs/clean/pool.json") + " --input " + dir.file("sim/" + file) +
                    " --out " + dir.file(name + ".clean.csv"));
    REQUIRE(r.exit_code == 0);
    const auto report = nlohmann::json::parse(r.out)["counts"];
    std::int64_t dropped = 0;
    for (const auto& kv : report["rows_dropped"].items()) dropped += kv.value().get<std::int64_t>();
    CHECK(report["rows_in"].get<std::int64_t>() - report["rows_out"].get<std::int64_t>() == dropped);

    const auto raw = times_of(dir.file("sim/" + file));
    const auto kept_v = times_of(dir.file(name + ".clean.csv"));
    const std::set<double> kept(kept_v.begin(), kept_v.end());
    std::set<std::int64_t> faulty;
    for (const auto& f : truth["faults"]) {
      if (f["file"] != file) continue;
      const std::string kind = f["kind"];
      const std::int64_t row = f["row"];
      INFO(file << " " << kind << " at row " << row);
      if (kind == "spike" || kind == "nan") {
        CHECK(kept.count(raw[static_cast<std::size_t>(row)]) == 0);
        faulty.insert(row);
      } else if (kind == "stationary") {
        const std::int64_t end = f["row_end"];
        for (std::int64_t k = row; k <= end; ++k) {
          faulty.insert(k);
          CHECK(kept.count(raw[static_cast<std::size_t>(k)]) == 0);
        }
      }
    }
    // Fault-free rows outside the transitions (the first second after the motors start, the
    // braking after the stop command: slow, so `clean` may rightly call them stationary).
    const double start = traj["mission_start_s"], stop = traj["mission_end_s"], rest = traj["rest_start_s"];
    std::int64_t clean_rows = 0, clean_dropped = 0;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const double t = raw[k];
      if (faulty.count(static_cast<std::int64_t>(k)) || (t >= start && t < start + 1.0) || (t >= stop && t < rest)) continue;
      ++clean_rows;
      clean_dropped += kept.count(t) == 0;
    }
    INFO(file << ": " << clean_dropped << " of " << clean_rows << " fault-free rows dropped");
    CHECK(static_cast<double>(clean_dropped) <= 0.01 * static_cast<double>(clean_rows));
  }
}

TEST_CASE("window, train and eval on simulated logs", "[e2e][learn]") {
  TempDir dir;
  REQUIRE(run_wavedir("simulate --config " + source_path("configs/sim/pool-small.json") + " --out " + dir.file("sim")).exit_code == 0);
  std::string inputs;
  for (const std::string name : {"traj_00", "traj_01", "traj_02"}) {
    REQUIRE(run_wavedir("clean --input " + dir.file("sim/" + name + ".csv") + " --out " + dir.file(name + ".c.csv") +
                        " --config " + source_path("configs/clean/pool.json")).exit_code == 0);
    REQUIRE(run_wavedir("segment --input " + dir.file(name + ".c.csv") + " --out " + dir.file(name + ".s.csv") +
                        " --config " + source_path("configs/segment/pool.json")).exit_code == 0);
    inputs += " --input " + dir.file(name + ".s.csv");
  }
  REQUIRE(run_wavedir("window" + inputs + " --out " + dir.file("win") + " --config " +
                      source_path("configs/window/paper-n10.json")).exit_code == 0);
  auto r = run_wavedir("train --config " + source_path("configs/train/paper-lstm.json") + " --set train.epochs=3 --data " +
                       dir.file("win") + " --out " + dir.file("m.safetensors") + " --epochs-log " + dir.file("epochs.jsonl"));
  REQUIRE(r.exit_code == 0);
  const auto train = nlohmann::json::parse(r.out);
  CHECK(train["results"]["history"].size() == 3);
  // The "paper" features carry the heading; train and eval say so.
  CHECK(train["results"]["features_carry_heading"] == true);
  CHECK(train["seed"] == 0);
  CHECK(wavedir::test::read_text(dir.file("epochs.jsonl")).find("\"epoch\":3") != std::string::npos);

  r = run_wavedir("eval --model " + dir.file("m.safetensors") + " --data " + dir.file("win/test.safetensors") + " --report " +
                  dir.file("eval.json") + " --predictions " + dir.file("pred.csv"));
  REQUIRE(r.exit_code == 0);
  const auto eval = read_json(dir.file("eval.json"));
  for (const char* k : {"angular_score_deg", "mape_pct", "mape_floored_fraction", "mae_deg", "by_sector", "smoothed"})
    CHECK(eval["metrics"].contains(k));
  // In a fixed-direction pool the heading alone gives the target.
  CHECK(eval["results"]["baselines"]["heading_shortcut"]["angular_score_deg"].get<double>() < 1e-3);
  CHECK(eval["results"]["features_carry_heading"] == true);
  wavedir::io::CsvReader pred(dir.file("pred.csv"));
  CHECK(pred.column_index("wave_dir_smooth_deg") >= 0);

  // On a raw log: eval runs clean, segment and window itself with the checkpoint's configs.
  r = run_wavedir("eval --model " + dir.file("m.safetensors") + " --data " + dir.file("sim/traj_01.csv") + " --report " +
                  dir.file("eval_raw.json"));
  REQUIRE(r.exit_code == 0);
  CHECK(read_json(dir.file("eval_raw.json"))["results"]["windows"].get<int>() > 100);

  // The paper's sea evaluation: the mean absolute estimate against a reference direction.
  r = run_wavedir("eval --model " + dir.file("m.safetensors") + " --data " + dir.file("win/test.safetensors") +
                  " --reference-dir 290 --smooth 8 --report " + dir.file("eval_ref.json"));
  REQUIRE(r.exit_code == 0);
  const auto ref = read_json(dir.file("eval_ref.json"));
  CHECK(ref["metrics"]["mean_dir_error_deg"].is_number());
  CHECK(ref["config"]["eval"]["smooth_s"] == 8);

  // A log at another rate than the model's is refused, naming both rates.
  REQUIRE(run_wavedir("simulate --config " + source_path("configs/sim/pool-small.json") +
                      " --set simulate.rate_hz=20 --out " + dir.file("sim20")).exit_code == 0);
  r = run_wavedir("eval --model " + dir.file("m.safetensors") + " --data " + dir.file("sim20/traj_00.csv") + " --report " +
                  dir.file("eval20.json"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("differs from the model's 40"));
  CHECK_FALSE(wavedir::test::file_exists(dir.file("eval20.json")));
}
