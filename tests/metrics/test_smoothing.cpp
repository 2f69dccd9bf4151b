#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "metrics_helpers.hpp"
#include "wavedir/metrics/metrics.hpp"
#include "wavedir/metrics/smoothing.hpp"

using namespace wavedir;
using namespace wavedir::metrics;
using wavedir::test::add_estimate;
using wavedir::test::circ_diff_deg;

namespace {
// The smoother reads only time, transect and trajectory from the samples; the directions are
// passed explicitly (here: the absolute estimates the samples were built from).
std::vector<double> estimates(const EvalSamples& s) {
  std::vector<double> out;
  for (std::size_t i = 0; i < s.size(); ++i) out.push_back(absolute_estimate_deg(s.yaw[i], s.cos_pred[i], s.sin_pred[i]));
  return out;
}
}  // namespace

TEST_CASE("circular moving average across north", "[metrics][smoothing]") {
  EvalSamples s;
  add_estimate(s, 350.0, 0.0);
  add_estimate(s, 10.0, 1.0);
  const auto sm = smooth_directions(s, estimates(s), 16.0, std::nullopt);
  // t = 0: only itself, 350.  t = 1: mean of unit vectors at 350 and 10 = 0 (not 180).
  CHECK(circ_diff_deg(sm.dir_deg[0], 350.0) == Approx(0.0).margin(1e-9));
  CHECK(circ_diff_deg(sm.dir_deg[1], 0.0) == Approx(0.0).margin(1e-9));
  CHECK(sm.runs == 1);
}

TEST_CASE("trailing window keeps the samples less than window seconds old", "[metrics][smoothing]") {
  EvalSamples s;
  for (int i = 0; i < 4; ++i) add_estimate(s, 10.0 * i, i);  // 0, 10, 20, 30 at t = 0, 1, 2, 3
  const auto sm = smooth_directions(s, estimates(s), 2.0, std::nullopt);
  // Window 2 s: t=0 {0} -> 0; t=1 {0, 10} -> 5; t=2 {10, 20} (the sample at t=0 is 2 s old,
  // outside) -> 15; t=3 {20, 30} -> 25. Each mean of two directions is their bisector.
  CHECK(sm.dir_deg[0] == Approx(0.0).margin(1e-9));
  CHECK(sm.dir_deg[1] == Approx(5.0));
  CHECK(sm.dir_deg[2] == Approx(15.0));
  CHECK(sm.dir_deg[3] == Approx(25.0));
}

TEST_CASE("smoothing restarts at a transect or trajectory change", "[metrics][smoothing]") {
  EvalSamples s;
  add_estimate(s, 0.0, 0.0, /*transect*/ 1);
  add_estimate(s, 10.0, 1.0, 1);
  add_estimate(s, 100.0, 2.0, 2);  // next transect, no time gap
  add_estimate(s, 110.0, 3.0, 2);
  add_estimate(s, 200.0, 4.0, 2, /*trajectory*/ 1);  // another log
  const auto sm = smooth_directions(s, estimates(s), 16.0, std::nullopt);
  // Without the restart t=2 would average {0, 10, 100}; with it: 0, 5 | 100, 105 | 200.
  CHECK(sm.dir_deg[0] == Approx(0.0).margin(1e-9));
  CHECK(sm.dir_deg[1] == Approx(5.0));
  CHECK(sm.dir_deg[2] == Approx(100.0));
  CHECK(sm.dir_deg[3] == Approx(105.0));
  CHECK(sm.dir_deg[4] == Approx(200.0));
  CHECK(sm.runs == 3);
}

TEST_CASE("smoothing restarts at a time gap", "[metrics][smoothing]") {
  EvalSamples s;
  add_estimate(s, 0.0, 0.0);
  add_estimate(s, 10.0, 1.0);
  add_estimate(s, 20.0, 2.0);
  add_estimate(s, 100.0, 10.0);  // an 8 s step inside one transect
  add_estimate(s, 110.0, 11.0);
  // Steps 1, 1, 8, 1: median 1 s, threshold 1.5 s.
  CHECK(inferred_max_gap_s(s) == Approx(1.5));
  auto sm = smooth_directions(s, estimates(s), 16.0, std::nullopt);
  CHECK(sm.max_gap_s == Approx(1.5));
  // 0, 5, 10 | 100, 105
  CHECK(sm.dir_deg[2] == Approx(10.0));
  CHECK(sm.dir_deg[3] == Approx(100.0));
  CHECK(sm.dir_deg[4] == Approx(105.0));
  CHECK(sm.runs == 2);

  // An explicit threshold of 10 s bridges the 8 s step: t=10 averages {0, 10, 20, 100}
  // (all within 16 s), which is not 100.
  sm = smooth_directions(s, estimates(s), 16.0, 10.0);
  CHECK(sm.runs == 1);
  CHECK(std::abs(sm.dir_deg[3] - 100.0) > 30.0);
}

TEST_CASE("smoothing follows time order, not input order", "[metrics][smoothing]") {
  EvalSamples s;
  add_estimate(s, 30.0, 3.0);  // shuffled, as a random split stores its windows
  add_estimate(s, 0.0, 0.0);
  add_estimate(s, 20.0, 2.0);
  add_estimate(s, 10.0, 1.0);
  const auto sm = smooth_directions(s, estimates(s), 2.0, std::nullopt);
  // As in the ordered case, by input index: t=3 -> 25, t=0 -> 0, t=2 -> 15, t=1 -> 5.
  CHECK(sm.dir_deg[0] == Approx(25.0));
  CHECK(sm.dir_deg[1] == Approx(0.0).margin(1e-9));
  CHECK(sm.dir_deg[2] == Approx(15.0));
  CHECK(sm.dir_deg[3] == Approx(5.0));
  // With a single sample per group there is no step to infer a gap from.
  EvalSamples one;
  add_estimate(one, 0.0, 0.0);
  CHECK(inferred_max_gap_s(one) == std::numeric_limits<double>::infinity());
}

TEST_CASE("smoothed metrics in an evaluation", "[metrics][smoothing]") {
  EvalSamples s;
  // Yaw 0, true rel 0 (waves from the bow, from 0). Predictions rel +10 then -10:
  // estimates wrap360(0 - 10) = 350 and 10.
  wavedir::test::add_sample(s, 10.0, 0.0, 0.0, 0.0);
  wavedir::test::add_sample(s, -10.0, 0.0, 0.0, 1.0);
  EvalConfig c;
  c.smooth_s = 16.0;
  const auto ev = evaluate(s, c);
  // Raw: errors +10, -10 -> score 10.
  CHECK(ev.metrics["angular_score_deg"].get<double>() == Approx(10.0));
  // Smoothed: t=0 {350} -> rel_s = wrap(0 - 350) = +10, error 10; t=1 {350, 10} -> 0, error 0.
  // Score sqrt((100 + 0) / 2) = 7.0710678118654755.
  const auto& sm = ev.metrics["smoothed"];
  CHECK(sm["angular_score_deg"].get<double>() == Approx(7.0710678118654755));
  CHECK(sm["mae_deg"].get<double>() == Approx(5.0));
  CHECK(sm["smoothing"]["window_s"] == 16.0);
  CHECK(sm["smoothing"]["max_gap_s"].get<double>() == Approx(1.5));
  CHECK(sm["smoothing"]["runs"] == 1);
  REQUIRE(ev.wave_dir_smooth_deg.size() == 2);
  CHECK(circ_diff_deg(ev.wave_dir_smooth_deg[1], 0.0) == Approx(0.0).margin(1e-9));
  // The smoothed prediction is a unit vector: (1, 0) at t=1 vs truth (1, 0) -> MAPE terms 0;
  // at t=0 (cos 10, sin 10) vs (1, 0): |cos10 - 1| / 1 + |sin 10| / 0.05 (floored).
  const double t0 = (1.0 - std::cos(deg_to_rad(10.0))) + std::sin(deg_to_rad(10.0)) / 0.05;
  CHECK(sm["mape_pct"].get<double>() == Approx(100.0 / 4.0 * t0));
  CHECK(sm["mape_floored_fraction"].get<double>() == Approx(0.5));  // both sin terms (true 0)
}
