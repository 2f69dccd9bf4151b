#include "pool_small.hpp"

#include <catch2/catch.hpp>

#include "run_command.hpp"

namespace wavedir::test {

std::string pool_small_segments(const TempDir& dir) {
  REQUIRE(run_wavedir("simulate --config " + source_path("configs/sim/pool-small.json") + " --out " + dir.file("sim")).exit_code == 0);
  std::string inputs;
  for (const std::string name : {"traj_00", "traj_01", "traj_02"}) {
    REQUIRE(run_wavedir("clean --config " + source_path("configs/clean/pool.json") + " --input " +
                        dir.file("sim/" + name + ".csv") + " --out " + dir.file(name + ".c.csv"))
                .exit_code == 0);
    REQUIRE(run_wavedir("segment --config " + source_path("configs/segment/pool.json") + " --input " + dir.file(name + ".c.csv") +
                        " --out " + dir.file(name + ".s.csv"))
                .exit_code == 0);
    inputs += " --input " + dir.file(name + ".s.csv");
  }
  return inputs;
}

}  // namespace wavedir::test
