// The fused estimate of a stream (experiment/fused_stream.hpp): which rows the trailing spectral
// estimate sees, which estimates are paired, and that the fused direction is fuse_window's.
// The rows are a hull held at 30 deg in three trains from about 300 deg (the spectral tests'
// synthetic vessel), 10 Hz; the learned estimates are made up, so every pairing is known.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "../spectral/synthetic.hpp"
#include "wavedir/core/angles.hpp"
#include "wavedir/experiment/fused_stream.hpp"

using namespace wavedir;
using namespace wavedir::experiment;

namespace {

constexpr double kRate = 10.0;
constexpr double kSpan = 0.9;  // a learned window of 10 rows

std::vector<std::vector<double>> held_hull(double duration_s) {
  const std::vector<spectral::test::Component> sea = {{0.20, 290.0, 0.20, 0.3}, {0.25, 300.0, 0.25, 1.1}, {0.31, 310.0, 0.12, 2.0}};
  return spectral::test::vessel_rows(sea, 30.0, kRate, duration_s, 1.0);
}

metrics::FuseConfig fuse60() {
  metrics::FuseConfig c;
  c.window_s = 60.0;
  c.kappa = 50.0;
  c.outlier = 0.1;
  return c;
}

// A learned estimate at time t: 280 deg from (rel = yaw - dir), kappa 8, 5 % outliers.
train::Estimate learned(double t, bool steady, double kappa = 8.0) {
  train::Estimate e;
  e.time = t;
  e.yaw = deg_to_rad(30.0);
  const double rel = wrap_pi(e.yaw - deg_to_rad(280.0));
  e.cos_pred = std::cos(rel);
  e.sin_pred = std::sin(rel);
  e.kappa = kappa;
  e.outlier = 0.05;
  e.steady = steady;
  return e;
}

}  // namespace

TEST_CASE("a stream fuses its steady estimates with the latest spectral window by fuse_window", "[experiment][fused]") {
  const auto rows = held_hull(150.0);
  FusedStream stream(spectral::test::kVesselColumns, fuse60(), kRate, kSpan, "stream");
  int fused = 0, unpaired = 0;
  for (const auto& r : rows) {
    const std::vector<train::Estimate> one = {learned(r[0], true)};
    stream.push(r.data(), false, one);
    const auto& d = stream.fused(0);
    if (std::isnan(d.fused_deg)) {
      ++unpaired;
      continue;
    }
    ++fused;
    const double expected = fuse_window(one[0].yaw, one[0].cos_pred, one[0].sin_pred, 8.0, 0.05, deg_to_rad(d.spectral_deg), fuse60());
    CHECK(std::abs(wrap180(d.fused_deg - rad_to_deg(expected))) < 1e-9);
    // Between the spectral direction (about 300) and the learned 280, nearer the sharper one.
    CHECK(std::abs(wrap180(d.spectral_deg - 300.0)) < 10.0);
    CHECK(std::abs(wrap180(d.fused_deg - d.spectral_deg)) < std::abs(wrap180(d.fused_deg - 280.0)));
  }
  // The first window [0, 60) is due at the first row at or past 60 s less half a step (the row
  // at 60.0 s, the 601st); from there a window ends every 5 s, each younger than 5 s + a row.
  CHECK(unpaired == 600);
  CHECK(fused == static_cast<int>(rows.size()) - 600);
  CHECK(stream.paired() == fused);
  CHECK(stream.windows() == 18);  // starts 0, 5, ..., 85: the last ends at 145 s, before 149.9
  CHECK(stream.directions().empty());  // kept only when asked (eval --causal)
}

TEST_CASE("a stream pairs an estimate with the window ending at or before it and fuses only steady von Mises ones", "[experiment][fused]") {
  const auto rows = held_hull(100.0);
  FusedStream stream(spectral::test::kVesselColumns, fuse60(), kRate, kSpan, "stream", true);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = rows[i][0];
    if (t < 64.95) {
      stream.push(rows[i].data(), false, {learned(t, true)});
      continue;
    }
    // The row at 65 s completes the window [5, 65); with it come an estimate of 64.9 s (a
    // resampled model's, before its completing row), an unsteady one and one without a
    // concentration (an mse model's), then the row's own.
    stream.push(rows[i].data(), false,
                {learned(64.9, true), learned(65.0, false), learned(65.0, true, std::numeric_limits<double>::quiet_NaN()),
                 learned(65.0, true)});
    REQUIRE(stream.directions().size() == 2);
    const auto& windows = stream.directions();
    CHECK(windows[0].end_s == Approx(60.0));
    CHECK(windows[1].end_s == Approx(65.0));
    CHECK(stream.fused(0).spectral_deg == Approx(wrap360(rad_to_deg(windows[0].dir_from_rad))).margin(1e-12));
    CHECK(std::isnan(stream.fused(1).fused_deg));
    CHECK(std::isnan(stream.fused(2).fused_deg));
    CHECK(stream.fused(3).spectral_deg == Approx(wrap360(rad_to_deg(windows[1].dir_from_rad))).margin(1e-12));
    break;
  }
}

TEST_CASE("an unsteady stretch is left out of the spectral windows, and a steady estimate vouches for its window", "[experiment][fused]") {
  const auto rows = held_hull(150.0);
  // Unsteady estimates from 20 s to 30 s: the first steady one after them (30 s) vouches for
  // the rows of its window (from 29.1 s), so the windows over the stretch lose 20 to 29.1 s,
  // exactly as when those rows are dropped instead (no estimate, dropped = true).
  FusedStream unsteady(spectral::test::kVesselColumns, fuse60(), kRate, kSpan, "a", true);
  FusedStream dropped(spectral::test::kVesselColumns, fuse60(), kRate, kSpan, "b", true);
  FusedStream all(spectral::test::kVesselColumns, fuse60(), kRate, kSpan, "c", true);
  for (const auto& r : rows) {
    const double t = r[0];
    unsteady.push(r.data(), false, {learned(t, !(t >= 20.0 - 1e-9 && t < 30.0 - 1e-9))});
    if (t >= 20.0 - 1e-9 && t < 29.1 - 1e-9) {
      dropped.push(r.data(), true, {});
    } else {
      dropped.push(r.data(), false, {learned(t, true)});
    }
    all.push(r.data(), false, {learned(t, true)});
  }
  REQUIRE(unsteady.windows() > 0);
  CHECK(unsteady.windows() == dropped.windows());
  REQUIRE(unsteady.directions().size() == dropped.directions().size());
  REQUIRE(unsteady.directions().size() == all.directions().size());
  bool some_differ = false;
  for (std::size_t k = 0; k < all.directions().size(); ++k) {
    CHECK(unsteady.directions()[k].end_s == dropped.directions()[k].end_s);
    // Both cut the record at the stretch (9 s is longer than the record's gap limit).
    CHECK(unsteady.directions()[k].dir_from_rad == Approx(dropped.directions()[k].dir_from_rad).margin(1e-12));
    some_differ = some_differ || std::abs(unsteady.directions()[k].dir_from_rad - all.directions()[k].dir_from_rad) > 1e-9;
  }
  CHECK(some_differ);  // the windows over 20-29.1 s lost those rows
}

TEST_CASE("the first steady estimate of a stream vouches for the rows of its window", "[experiment][fused]") {
  // A model of 600-row windows (59.9 s): its first steady estimate comes at 60 s; the rows of its
  // window (0.1 to 60 s) join its stretch, so the first spectral window, [0.1, 60.1), is
  // estimated with the next row, not 60 s later.
  const auto rows = held_hull(100.0);
  FusedStream stream(spectral::test::kVesselColumns, fuse60(), kRate, 59.9, "stream", true);
  for (const auto& r : rows) {
    const double t = r[0];
    stream.push(r.data(), false, t < 59.95 ? std::vector<train::Estimate>{} : std::vector<train::Estimate>{learned(t, true)});
  }
  REQUIRE(!stream.directions().empty());
  CHECK(stream.directions().front().end_s == Approx(60.1));
}
