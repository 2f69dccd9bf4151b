// The logger's timing, known before the motion: lost rows and jittered times, by random access
// as by reading in order, and exactly what run_mission logs.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "sim_test_util.hpp"
#include "wavedir/sim/log_timing.hpp"
#include "wavedir/sim/mission.hpp"

using namespace wavedir;
using namespace wavedir::sim;

TEST_CASE("log timing: no loss and no jitter is the nominal grid, and losing every row keeps the ends", "[sim]") {
  const LogTiming exact(Rng(1), 10000, 40.0, 0.0, 0.0);
  CHECK(exact.kept() == 10000);
  CHECK(exact.dropped().empty());
  CHECK(exact.kept_time(0) == 0.0);
  CHECK(exact.kept_time(9999) == 9999 * (1.0 / 40.0));
  CHECK(exact.k_of_kept(5000) == 5000);

  const LogTiming all_lost(Rng(1), 10, 10.0, 1.0, 0.0);
  CHECK(all_lost.kept() == 2);  // the first and the last row are never lost
  CHECK(all_lost.dropped() == std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(all_lost.k_of_kept(0) == 0);
  CHECK(all_lost.k_of_kept(1) == 9);
  CHECK(all_lost.kept_time(1) == 9 * 0.1);
  CHECK(all_lost.row(3).dropped);
  CHECK(all_lost.row(3).time == 3 * 0.1);  // a lost row keeps its nominal time
}

TEST_CASE("log timing: random access gives what reading in order gives, across stored states", "[sim]") {
  const std::size_t rows = 20000;
  const LogTiming timing(Rng(5), rows, 40.0, 0.05, 0.004);
  std::vector<LogTiming::Row> in_order;
  for (std::size_t k = 0; k < rows; ++k) in_order.push_back(timing.row(k));
  std::size_t lost = 0;
  for (const auto& r : in_order) lost += r.dropped;
  CHECK(lost == timing.dropped().size());
  CHECK(lost > 800);  // about 5% of 20,000
  for (std::size_t k : {19999u, 0u, 4095u, 4096u, 4097u, 12345u, 8191u, 100u, 101u, 8000u})
    CHECK(timing.row(k).time == in_order[k].time);
  // Kept rows in order: strictly increasing times (the jitter stays within 0.2 of a step).
  std::size_t r = 0;
  for (std::size_t k = 0; k < rows; ++k) {
    if (in_order[k].dropped) continue;
    REQUIRE(timing.k_of_kept(r) == k);
    if (r > 0) CHECK(timing.kept_time(r) > timing.kept_time(r - 1));
    ++r;
  }
  CHECK(r == timing.kept());
}

TEST_CASE("log timing: the rows run_mission logs and loses are the ones log_timing says", "[sim]") {
  SimConfig c = test::quiet_config();
  c.rate_hz = 40.0;
  c.sensors.drop_probability = 0.02;
  c.sensors.time_jitter_s = 0.003;
  const TrajectorySpec spec = test::straight(30.0, 1.0, 60.0);
  const MissionOutput m = run_mission(c, spec, WaveField{}, 0.0, Rng(3));
  const LogTiming timing = log_timing(c, spec, Rng(3));
  REQUIRE(m.log.rows() == timing.kept());
  REQUIRE(m.dropped_times.size() == timing.dropped().size());
  CHECK(m.dropped_times.size() > 20);
  for (std::size_t r = 0; r < m.log.rows(); ++r) REQUIRE(m.log.at(r, 0) == timing.kept_time(r));
  for (std::size_t i = 0; i < m.dropped_times.size(); ++i)
    CHECK(m.dropped_times[i] == static_cast<double>(timing.dropped()[i]) * (1.0 / c.rate_hz));
}
