#include <catch2/catch.hpp>

#include <limits>

#include "wavedir/core/duration_text.hpp"

using wavedir::duration_text;

TEST_CASE("a duration keeps enough digits that a fast step is not 0.0 s", "[core]") {
  CHECK(duration_text(0.0421) == "0.042 s");
  CHECK(duration_text(0.0004) == "0.000 s");
  CHECK(duration_text(3.214) == "3.21 s");
  CHECK(duration_text(47.53) == "47.5 s");
  CHECK(duration_text(812.4) == "812 s");
  CHECK(duration_text(7500.0) == "2 h 05 min");  // 125 min
  CHECK(duration_text(-1.0) == "? s");
  CHECK(duration_text(std::numeric_limits<double>::quiet_NaN()) == "? s");
}
