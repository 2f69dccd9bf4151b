// End to end: `wavedir compare` on windows of simulated pool-small logs, with tiny epochs:
// the outputs, the table, resuming, config errors and Ctrl-C.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pool_small.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using wavedir::test::pool_small_segments;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

// simulate pool-small -> clean -> segment -> window (the paper's n = 10 preset).
std::string pool_small_windows(const TempDir& dir) {
  const std::string inputs = pool_small_segments(dir);
  REQUIRE(run_wavedir("window --config " + source_path("configs/window/paper-n10.json") + inputs + " --out " + dir.file("win"))
              .exit_code == 0);
  return dir.file("win");
}

const std::string kTwoModels =
    " --set 'compare.models=[{\"type\": \"lstm\", \"hidden\": 8, \"layers\": 1}, {\"type\": \"mlp\"}]'";

}  // namespace

TEST_CASE("wavedir compare writes the table and a rerun reuses every trial", "[e2e][compare]") {
  TempDir dir;
  const auto win = pool_small_windows(dir);
  const std::string args = "compare --config " + source_path("configs/compare/paper-table3.json") + kTwoModels +
                           " --set compare.seeds=[0,1] --set train.epochs=2 --data " + win + " --out " + dir.file("cmp");
  auto r = run_wavedir(args + " --jobs 2");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto report = nlohmann::json::parse(r.out);
  CHECK(report["command"] == "compare");
  CHECK(report["threads"] == 2);
  CHECK(report["results"]["trained"] == 4);
  CHECK(report["results"]["features"] == "paper");
  const auto& table = report["results"]["table"];
  REQUIRE(table.size() == 4);
  CHECK(table[0]["key"] == "lstm");
  CHECK(table[1]["key"] == "mlp");
  CHECK(table[2]["key"] == "constant");
  CHECK(table[3]["key"] == "heading_shortcut");
  CHECK(table[0]["trials_ok"] == 2);
  CHECK(table[0]["model"]["hidden"] == 8);
  CHECK(table[0]["model"]["layers"] == 1);
  CHECK(table[0]["model"]["parameters"].get<int>() > 0);
  // In a fixed-direction pool the heading alone gives the target.
  CHECK(table[3]["metrics"]["angular_score_deg"]["mean"].get<double>() < 1e-3);
  for (const char* f : {"compare.json", "compare.csv", "compare.md", "trials/lstm-seed0.json", "trials/mlp-seed1.json"})
    CHECK(fs::exists(dir.file("cmp/" + std::string(f))));
  const auto md = wavedir::test::read_text(dir.file("cmp/compare.md"));
  CHECK(md.find("| LSTM (proposed) |") != std::string::npos);
  CHECK(md.find("*Constant predictor (training mean)*") != std::string::npos);

  r = run_wavedir(args);
  REQUIRE(r.exit_code == 0);
  const auto again = nlohmann::json::parse(r.out);
  CHECK(again["results"]["trained"] == 0);
  CHECK(again["results"]["reused"] == 4);
  CHECK(again["results"]["table"][0]["metrics"] == table[0]["metrics"]);
}

TEST_CASE("wavedir compare reports a bad model before any work", "[e2e][compare]") {
  TempDir dir;
  const auto win = pool_small_windows(dir);
  auto r = run_wavedir("compare --set 'compare.models=[{\"type\": \"lstn\"}]' --data " + win + " --out " + dir.file("cmp"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/compare/models") != std::string::npos);
  CHECK(r.err.find("did you mean \"lstm\"") != std::string::npos);
  r = run_wavedir("compare --set 'compare.models=[{\"type\": \"mlp\", \"units\": [0]}]' --data " + win + " --out " +
                  dir.file("cmp"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/compare/models/0 (mlp)") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.file("cmp")));
}

TEST_CASE("Ctrl-C stops wavedir compare with 130 and keeps the finished trials", "[e2e][compare]") {
  TempDir dir;
  const auto win = pool_small_windows(dir);
  const std::string out = dir.file("cmp");
  const std::string args = "compare" + kTwoModels + " --set compare.seeds=[0,1,2,3,4,5,6,7,8,9] --set train.epochs=20 --data " +
                           win + " --out " + out;
  // Start it, wait for the first finished trial (however long a slower build takes: up to 10
  // minutes, or until the process ends on its own), then send SIGINT.
  const std::string script = std::string(WAVEDIR_BINARY) + " " + args + " >/dev/null 2>&1 & pid=$!; " +
                             "for i in $(seq 1 60000); do [ -e " + out + "/trials/lstm-seed0.json ] && break; " +
                             "kill -0 $pid 2>/dev/null || break; sleep 0.01; done; " +
                             "kill -INT $pid; wait $pid; echo $? > " + dir.file("rc");
  REQUIRE(std::system(("bash -c '" + [&] {
                         std::string quoted;
                         for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
                         return quoted;
                       }() + "'").c_str()) == 0);
  CHECK(std::stoi(wavedir::test::read_text(dir.file("rc"))) == 130);
  CHECK(fs::exists(out + "/trials/lstm-seed0.json"));
  CHECK_FALSE(fs::exists(out + "/compare.json"));
  for (const auto& e : fs::directory_iterator(out + "/trials")) CHECK(e.path().filename().string()[0] != '.');

  // The rerun (one seed) takes the finished trial as it is.
  auto r = run_wavedir("compare" + kTwoModels + " --set compare.seeds=[0] --set train.epochs=20 --data " + win + " --out " + out);
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["results"]["reused"].get<int>() >= 1);
}
