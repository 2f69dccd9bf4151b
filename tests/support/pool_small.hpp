#pragma once
// The end-to-end tests' common start: the committed pool-small scenario through the real CLI.
#include <string>

#include "temp_dir.hpp"

namespace wavedir::test {

// simulate configs/sim/pool-small.json -> clean -> segment (the pool presets) into `dir`, each
// step REQUIRE'd to succeed; returns the " --input DIR/traj_NN.s.csv" arguments of the three
// segmented logs.
std::string pool_small_segments(const TempDir& dir);

}  // namespace wavedir::test
