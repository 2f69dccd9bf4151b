#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/core/angles.hpp"
#include "wavedir/sim/autopilot.hpp"
#include "wavedir/sim/route.hpp"

using namespace wavedir;
using namespace wavedir::sim;

TEST_CASE("PID: proportional, integral, derivative on the measurement, anti-windup", "[sim][autopilot]") {
  Pid p({2.0, 0.5, 0.1}, -10.0, 10.0);
  // 2 * 1 + 0.5 * (1 * 0.1) - 0.1 * 3 = 1.75
  CHECK(p.update(1.0, 3.0, 0.1) == Approx(1.75));
  CHECK(p.update(1.0, 0.0, 0.1) == Approx(2.0 + 0.5 * 0.2));
  Pid sat({1.0, 1.0, 0.0}, -1.0, 1.0);
  for (int i = 0; i < 100; ++i) CHECK(sat.update(5.0, 0.0, 0.1) == 1.0);
  // The integrator did not wind up: as soon as the error changes sign the output follows.
  CHECK(sat.update(-1.0, 0.0, 0.1) < 0.0);
}

TEST_CASE("LOS guidance: on the path, off to starboard, leg switching, looping", "[sim][autopilot]") {
  LosGuidance g({{0, 0}, {100, 0}, {100, 100}}, 5.0, 2.0);
  CHECK(g.desired_heading(10.0, 0.0) == Approx(0.0).margin(1e-12));
  // 5 m to starboard (east) of a northbound leg with a 5 m lookahead: steer 45 deg to port.
  CHECK(rad_to_deg(g.desired_heading(10.0, 5.0)) == Approx(-45.0));
  CHECK(g.leg() == 0);
  g.desired_heading(99.0, 0.0);  // within the acceptance radius
  CHECK(g.leg() == 1);
  CHECK(rad_to_deg(g.leg_heading(1)) == Approx(90.0));
  g.desired_heading(100.0, 99.5);
  CHECK(g.leg() == 2);  // the closing leg back to the start
  CHECK(rad_to_deg(g.leg_heading(2)) == Approx(-135.0));
}

TEST_CASE("routes: transects follow their headings, and every flower petal passes the centre", "[sim][autopilot]") {
  TransectRoute t;
  t.headings_deg = {0, 90, 225};
  t.leg_length_m = 10;
  const auto wp = transect_waypoints(t);
  REQUIRE(wp.size() == 4);
  CHECK(wp[1].north == Approx(10));
  CHECK(wp[2].east == Approx(10));
  CHECK(wp[3].north == Approx(10 - 10 * std::sqrt(0.5)));
  FlowerRoute f;
  f.petals = 3;
  f.centre = {5, 7};
  const auto fw = flower_waypoints(f);
  REQUIRE(fw.size() == 9);
  for (int i = 0; i < 3; ++i) {
    CHECK(fw[3 * i].north == 5);
    CHECK(std::hypot(fw[3 * i + 1].north - 5, fw[3 * i + 1].east - 7) == Approx(f.radius_m));
  }
  // Petal 0 leaves along first - width/2 = -15 deg.
  CHECK(rad_to_deg(std::atan2(fw[1].east - 7, fw[1].north - 5)) == Approx(-15.0));
}
