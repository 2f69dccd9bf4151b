// The pool learning claim (README), measured with the real binary on the full simulated pool:
// with heading-free features and whole trajectories held out, the paper's LSTM reaches at most
// half the angular score of the constant predictor. (scripts/pool_learning.sh prints all four
// feature/split combinations.)
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"

using wavedir::test::run_wavedir;
using wavedir::test::source_path;

TEST_CASE("the paper's LSTM learns waves from body features on held-out pool trajectories", "[e2e][slow]") {
  wavedir::test::TempDir dir;
  REQUIRE(run_wavedir("simulate --config " + source_path("configs/sim/pool.json") + " --out " + dir.file("sim")).exit_code == 0);
  std::string inputs;
  for (int k = 0; k < 10; ++k) {
    const std::string name = "traj_0" + std::to_string(k);
    REQUIRE(run_wavedir("clean --config " + source_path("configs/clean/pool.json") + " --input " +
                        dir.file("sim/" + name + ".csv") + " --out " + dir.file(name + ".c.csv")).exit_code == 0);
    REQUIRE(run_wavedir("segment --config " + source_path("configs/segment/pool.json") + " --input " +
                        dir.file(name + ".c.csv") + " --out " + dir.file(name + ".s.csv")).exit_code == 0);
    inputs += " --input " + dir.file(name + ".s.csv");
  }
  REQUIRE(run_wavedir("window --config " + source_path("configs/window/body-trajectory.json") + inputs + " --out " +
                      dir.file("win")).exit_code == 0);
  REQUIRE(run_wavedir("train --config " + source_path("configs/train/paper-lstm.json") + " --data " + dir.file("win") +
                      " --out " + dir.file("m.safetensors")).exit_code == 0);
  const auto r = run_wavedir("eval --model " + dir.file("m.safetensors") + " --data " + dir.file("win/test.safetensors") +
                             " --report " + dir.file("eval.json"));
  REQUIRE(r.exit_code == 0);
  const auto eval = nlohmann::json::parse(r.out);
  const double lstm = eval["metrics"]["angular_score_deg"];
  const double constant = eval["results"]["baselines"]["constant"]["angular_score_deg"];
  INFO("LSTM " << lstm << " deg, constant predictor " << constant << " deg");
  CHECK(lstm <= 0.5 * constant);
}
