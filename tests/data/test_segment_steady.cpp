// data::SteadyTest: segment's rule over the last n rows, by hand.
#include <catch2/catch.hpp>

#include "wavedir/data/segment_steady.hpp"

using namespace wavedir::data;

namespace {

SegmentConfig config(double speed_window_s) {
  SegmentConfig c;
  c.speed_mps = 0.3;
  c.speed_window_s = speed_window_s;
  c.heading_tolerance_deg = 15.0;
  return c;
}

}  // namespace

TEST_CASE("steady test: n moving rows within the heading tolerance of their circular mean", "[segment][steady]") {
  SteadyTest test(config(1.0), 3);  // rows 1 s apart: each row's average is its own speed
  test.add(0.0, 0.0, 1.0);
  test.add(1.0, 0.1, 1.0);
  CHECK_FALSE(test.steady());  // fewer than n rows
  test.add(2.0, 0.2, 1.0);
  CHECK(test.steady());  // yaw 0, 0.1, 0.2 rad: at most 0.1 rad (5.7 deg) from their mean 0.1
  // Yaw 0.1, 0.2, 0.6: mean 0.2997 rad; 0.6 is 0.30 rad (17.2 deg) from it.
  test.add(3.0, 0.6, 1.0);
  CHECK_FALSE(test.steady());
  test.add(4.0, 0.6, 1.0);
  test.add(5.0, 0.6, 1.0);
  CHECK(test.steady());
  test.add(6.0, 0.6, 0.2);  // slow: not steady while it is in the window
  CHECK_FALSE(test.steady());
  test.add(7.0, 0.6, 1.0);
  test.add(8.0, 0.6, 1.0);
  CHECK_FALSE(test.steady());
  test.add(9.0, 0.6, 1.0);
  CHECK(test.steady());
  test.restart();
  test.add(10.0, 0.6, 1.0);
  CHECK_FALSE(test.steady());
}

TEST_CASE("steady test: the speed is the trailing average over the speed window", "[segment][steady]") {
  SteadyTest test(config(2.5), 1);
  test.add(0.0, 0.0, 1.0);
  test.add(1.0, 0.0, 0.0);
  CHECK(test.steady());  // (1 + 0) / 2 = 0.5 > 0.3
  test.add(2.0, 0.0, 0.0);
  CHECK(test.steady());  // (1 + 0 + 0) / 3 = 0.33 > 0.3
  test.add(3.0, 0.0, 0.0);
  CHECK_FALSE(test.steady());  // the row at t = 0 left (t <= 3 - 2.5): 0
}
