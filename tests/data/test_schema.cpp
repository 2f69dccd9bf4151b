#include <catch2/catch.hpp>

#include <algorithm>

#include "wavedir/core/error.hpp"
#include "wavedir/data/schema.hpp"

using namespace wavedir;
using namespace wavedir::data;

TEST_CASE("feature sets: a config names one of the table or lists features, and messages list the sets", "[schema]") {
  std::vector<std::string> names;
  for (const auto& set : named_feature_sets()) names.push_back(set.name);
  CHECK(names == std::vector<std::string>{"paper", "body"});
  CHECK(resolve_features("paper", "/window/features").size() == 26);
  const auto body = resolve_features("body", "/window/features");
  // Table I without the 11 heading features it holds (yaw sine and cosine, the quaternion, the
  // magnetometer, north and east velocity), plus the derived speed.
  CHECK(body.size() == 26 - 11 + 1);
  CHECK(body.back() == "speed");
  CHECK_FALSE(features_carry_heading(body));
  CHECK(check_features("bdy") == "expected \"paper\", \"body\" or a list of feature names, got \"bdy\"");
  CHECK(check_features(nlohmann::json::array({"speed", "heave_motion"})).empty());
  CHECK(check_features(nlohmann::json::array({"speed", "speed"})) == "feature \"speed\" is listed twice");
  REQUIRE_THROWS_WITH(resolve_features(nlohmann::json::array({"sped"}), "/window/features"),
                      "/window/features: unknown feature \"sped\"");
}
