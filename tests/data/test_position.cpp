// data::offset_from_fix, the local flat earth of the track figure, by hand: 111195.08 m per
// degree of latitude on the mean earth radius (6371008.8 m x pi / 180), cos(lat0) of that per
// degree of longitude.
#include <catch2/catch.hpp>

#include "wavedir/data/position.hpp"

using wavedir::data::offset_from_fix;

TEST_CASE("offset_from_fix: metres north and east of the first fix", "[position]") {
  auto p = offset_from_fix(60.0, 5.0, 59.999, 5.002);
  CHECK(p.north_m == Approx(-111.1950802335));
  CHECK(p.east_m == Approx(111.1950802335));  // 0.002 deg x cos(60 deg) = 0.001 deg
  p = offset_from_fix(60.0, 5.0, 60.0, 5.0);
  CHECK(p.north_m == 0.0);
  CHECK(p.east_m == 0.0);
  // Across the antimeridian: 0.0002 deg east, not 359.9998 deg west.
  p = offset_from_fix(0.0, 179.9999, 0.0, -179.9999);
  CHECK(p.north_m == 0.0);
  CHECK(p.east_m == Approx(22.2390160467));
}
