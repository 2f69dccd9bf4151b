#include <catch2/catch.hpp>

#include "wavedir/core/error.hpp"
#include "wavedir/metrics/eval_params.hpp"

using namespace wavedir;
using namespace wavedir::metrics;
using nlohmann::json;

TEST_CASE("eval section defaults", "[metrics][params]") {
  const EvalConfig c = eval_binder().read_checked(json::object(), "eval config");
  CHECK(c.mape_floor == 0.05);
  CHECK(c.smooth_s == 16.0);
  CHECK_FALSE(c.reference_dir_deg.has_value());
  CHECK_FALSE(c.max_gap_s.has_value());
  CHECK_FALSE(c.fuse.window_s.has_value());  // the fused estimate is off unless asked for
  // Every declared name is one of docs/design.md §5's, declared once.
  std::vector<std::string> names;
  for (const auto& p : eval_section().params) names.push_back(p.name);
  CHECK(names == std::vector<std::string>{"mape_floor", "smooth_s", "reference_dir_deg", "max_gap_s", "fuse.window_s",
                                          "fuse.kappa", "fuse.outlier", "ensemble.kappa_scale", "ensemble.outlier"});
  CHECK_FALSE(c.ensemble.given());  // an ensemble answers with its members' mean unless calibrated
  CHECK(eval_section().name == "eval");
}

TEST_CASE("eval section values and validation", "[metrics][params]") {
  const EvalConfig c =
      eval_binder().read_checked(json{{"mape_floor", 0.1}, {"smooth_s", 0}, {"reference_dir_deg", 335}, {"max_gap_s", 2.5}}, "eval config");
  CHECK(c.mape_floor == 0.1);
  CHECK(c.smooth_s == 0.0);
  CHECK(c.reference_dir_deg == 335.0);
  CHECK(c.max_gap_s == 2.5);
  // null means "none" for the optional parameters.
  CHECK_FALSE(eval_binder().read_checked(json{{"reference_dir_deg", nullptr}}, "eval config").reference_dir_deg.has_value());

  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"mape_floor", 0.0}}, "eval config"), Catch::Contains("/eval/mape_floor"));
  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"smooth_s", -1}}, "eval config"), Catch::Contains("/eval/smooth_s"));
  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"reference_dir_deg", 360}}, "eval config"), Catch::Contains("[0, 360)"));
  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"reference_dir_deg", -1}}, "eval config"), Catch::Contains("/eval/reference_dir_deg"));
  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"smooth", 4}}, "eval config"), Catch::Contains("did you mean /eval/smooth_s"));
  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"ensemble", {{"kappa_scale", 0}}}}, "eval config"),
                    Catch::Contains("/eval/ensemble/kappa_scale"));
  CHECK_THROWS_WITH(eval_binder().read_checked(json{{"ensemble", {{"outlier", 1.0}}}}, "eval config"),
                    Catch::Contains("/eval/ensemble/outlier"));
  CHECK(eval_binder().read_checked(json{{"ensemble", {{"kappa_scale", 1.29}, {"outlier", 0.11}}}}, "eval config").ensemble.kappa_scale == 1.29);
  // Every problem at once.
  try {
    eval_binder().read_checked(json{{"mape_floor", "x"}, {"max_gap_s", 0}}, "eval config");
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("/eval/mape_floor") && Catch::Contains("/eval/max_gap_s"));
  }
}

TEST_CASE("a config built in code is validated too", "[metrics][params]") {
  EvalConfig c;
  CHECK_NOTHROW(validate(c));
  c.mape_floor = 0.0;
  CHECK_THROWS_AS(validate(c), ConfigError);
  c = EvalConfig{};
  c.reference_dir_deg = 360.0;
  CHECK_THROWS_AS(validate(c), ConfigError);
}
