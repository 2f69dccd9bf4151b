#include <catch2/catch.hpp>

#include "wavedir/core/angles.hpp"

using namespace wavedir;

TEST_CASE("wrap_pi maps into -pi (excluded) to pi (included)", "[angles]") {
  CHECK(wrap_pi(0.0) == Approx(0.0));
  CHECK(wrap_pi(kPi) == Approx(kPi));
  CHECK(wrap_pi(-kPi) == Approx(kPi));  // -pi is represented as +pi
  CHECK(wrap_pi(3 * kPi / 2) == Approx(-kPi / 2));
  CHECK(wrap_pi(-3 * kPi / 2) == Approx(kPi / 2));
  CHECK(wrap_pi(10 * kPi + 0.25) == Approx(0.25));
}

TEST_CASE("wrap360 maps into 0 (included) to 360 (excluded)", "[angles]") {
  CHECK(wrap360(360.0) == Approx(0.0));
  CHECK(wrap360(-10.0) == Approx(350.0));
  CHECK(wrap360(725.0) == Approx(5.0));
}

TEST_CASE("relative direction: sign for waves from port and starboard", "[angles][conventions]") {
  // Heading north (yaw 0). Waves from the east (90 deg) hit the starboard side:
  // rel = wrap(0 - 90) = -90 deg.
  CHECK(rad_to_deg(relative_direction(0.0, deg_to_rad(90.0))) == Approx(-90.0));
  // Waves from the west (270 deg) come from port: rel = wrap(0 - 270) = +90 deg.
  CHECK(rad_to_deg(relative_direction(0.0, deg_to_rad(270.0))) == Approx(90.0));
  // Heading 290 into waves from 290: head seas, rel = 0.
  CHECK(relative_direction(deg_to_rad(290.0), deg_to_rad(290.0)) == Approx(0.0).margin(1e-12));
  // Heading 110 with waves from 290: following seas, rel = 180.
  CHECK(std::abs(rad_to_deg(relative_direction(deg_to_rad(110.0), deg_to_rad(290.0)))) == Approx(180.0));
  // The absolute estimate inverts it: yaw 30, rel +90 (from port) -> waves from 300.
  CHECK(absolute_direction_deg(deg_to_rad(30.0), deg_to_rad(90.0)) == Approx(300.0));
}

TEST_CASE("circular mean across the 0/360 wrap", "[angles]") {
  CircularMean m;
  m.add(deg_to_rad(350.0));
  m.add(deg_to_rad(10.0));
  // The unit vectors sum to (2 cos 10deg, 0): mean 0, R = cos(10 deg).
  CHECK(rad_to_deg(m.mean()) == Approx(0.0).margin(1e-9));
  CHECK(m.resultant_length() == Approx(std::cos(deg_to_rad(10.0))));
  CHECK(m.std_dev() == Approx(std::sqrt(-2.0 * std::log(std::cos(deg_to_rad(10.0))))));
  m.remove(deg_to_rad(10.0));
  CHECK(rad_to_deg(m.mean()) == Approx(-10.0));
}
