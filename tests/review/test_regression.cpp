// wavedir check's comparison (review/regression.hpp, tolerances.hpp, check_run.hpp) on
// hand-written reports whose verdicts are worked out by hand.
#include <catch2/catch.hpp>

#include <fstream>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/review/check_run.hpp"
#include "wavedir/review/regression.hpp"
#include "wavedir/review/tolerances.hpp"

using namespace wavedir;
using namespace wavedir::review;
using Json = nlohmann::json;

namespace {

Json eval_report(double angular, double mape, int samples) {
  return {{"schema_version", 2},
          {"command", "eval"},
          {"config_sha256", "abc"},
          {"config", {{"eval", {{"mape_floor", 0.05}}}}},
          {"metrics",
           {{"angular_score_deg", angular},
            {"mape_pct", mape},
            {"circ_mean_dir_deg", 12.0},
            {"samples", samples},
            {"by_sector",
             Json::array({{{"sector_deg", 0}, {"angular_score_deg", angular + 1.0}, {"samples", 3}},
                          {{"sector_deg", 45}, {"angular_score_deg", angular - 1.0}, {"samples", 4}}})}}},
          {"timings", {{"total_s", 1.0}}}};
}

const Finding& find(const RegressionResult& r, const std::string& pointer) {
  for (const auto& f : r.findings)
    if (f.pointer == pointer) return f;
  FAIL("no finding at " << pointer);
  throw;
}

}  // namespace

TEST_CASE("tolerance patterns: pointers, globs and suffixes", "[check]") {
  CHECK(pointer_matches("/metrics/mae_deg", "/metrics/mae_deg"));
  CHECK_FALSE(pointer_matches("/metrics/mae_deg", "/metrics/smoothed/mae_deg"));
  CHECK(pointer_matches("/metrics/*/mae_deg", "/metrics/smoothed/mae_deg"));
  CHECK_FALSE(pointer_matches("/metrics/*/mae_deg", "/metrics/by_sector/sector_deg=45/mae_deg"));
  CHECK(pointer_matches("/metrics/**/mae_deg", "/metrics/by_sector/sector_deg=45/mae_deg"));
  CHECK(pointer_matches("mae_deg", "/metrics/smoothed/mae_deg"));
  CHECK_FALSE(pointer_matches("mae_deg", "/metrics/smoothed/xmae_deg"));
  CHECK(pointer_matches("metrics/*/mean", "/results/table/lstm/metrics/mape_pct/mean"));
}

TEST_CASE("tolerances: defaults, the most specific rule, and errors that name the key", "[check]") {
  const Tolerances defaults;
  CHECK(defaults.default_for(QuantityKind::Metric).abs == 0.05);
  CHECK(defaults.default_for(QuantityKind::Metric).rel == 0.02);
  CHECK(defaults.default_for(QuantityKind::Count).allowed(1000.0) == 0.0);
  // 0.05 + 0.02 * 10 = 0.25 degrees allowed around a baseline of 10 degrees.
  CHECK(defaults.default_for(QuantityKind::Metric).allowed(-10.0) == Approx(0.25));

  const auto t = Tolerances::parse(
      Json::parse(R"({"defaults": {"count": {"abs": 2}},
                      "rules": {"angular_score_deg": {"abs": 1.0, "why": "coarse"},
                                "/metrics/angular_score_deg": {"abs": 3.0},
                                "/metrics/*": {"abs": 9.0},
                                "samples": {"ignore": true}}})"),
      "T.json");
  CHECK(t.default_for(QuantityKind::Count).abs == 2.0);
  CHECK(t.lookup("/metrics/angular_score_deg", QuantityKind::Metric)->abs == 3.0);   // exact wins
  CHECK(t.lookup("/metrics/smoothed/angular_score_deg", QuantityKind::Metric)->abs == 1.0);  // longest pattern
  CHECK(t.lookup("/metrics/mape_pct", QuantityKind::Metric)->abs == 9.0);
  CHECK(t.lookup("/results/mape_pct", QuantityKind::Metric)->abs == 0.05);  // no rule: the default
  CHECK_FALSE(t.lookup("/metrics/samples", QuantityKind::Count).has_value());

  CHECK_THROWS_WITH(Tolerances::parse(Json::parse(R"({"rules": {"mae_deg": {"abs": -1}}})"), "T.json"),
                    Catch::Contains("T.json: /rules/mae_deg/abs"));
  CHECK_THROWS_WITH(Tolerances::parse(Json::parse(R"({"defaults": {"metrc": {"abs": 1}}})"), "T.json"),
                    Catch::Contains("/defaults/metrc") && Catch::Contains("did you mean 'metric'"));
  CHECK_THROWS_AS(Tolerances::parse(Json::parse(R"({"rules": {"mae_deg": {}}})"), "T.json"), ConfigError);
  // Every problem at once, each at a place a person reads: a pattern holding '/' is quoted,
  // not escaped as a JSON pointer token (~1).
  try {
    Tolerances::parse(Json::parse(R"({"defaults": {"metric": {"abs": -1}},
                                      "rules": {"/metrics/**": {"rel": "x"}, "mae_deg": {"abz": 1}}})"),
                      "T.json");
    FAIL("no error");
  } catch (const ConfigError& e) {
    const std::string text = e.what();
    CHECK_THAT(text, Catch::Contains("T.json: /defaults/metric/abs: expected a non-negative number, got -1"));
    CHECK_THAT(text, Catch::Contains("T.json: /rules/\"/metrics/**\"/rel: expected a non-negative number, got \"x\""));
    CHECK_THAT(text, Catch::Contains("T.json: /rules/mae_deg/abz: unknown key (did you mean 'abs'?)"));
    CHECK(text.find("~1") == std::string::npos);
  }
}

TEST_CASE("an eval report: worse beyond tolerance, within tolerance, improved, counts exact", "[check]") {
  const Tolerances t;
  const Json base = eval_report(10.0, 40.0, 7);
  // Allowed: 0.05 + 0.02 * 10 = 0.25 deg (angular), 0.05 + 0.02 * 40 = 0.85 % (MAPE).
  SECTION("within tolerance") {
    const auto r = compare_reports(base, eval_report(10.2, 40.8, 7), t);
    CHECK_FALSE(r.has_regression());
    CHECK(r.exit_code(true) == 0);
    CHECK(find(r, "/metrics/angular_score_deg").verdict == Verdict::Ok);
    CHECK(find(r, "/metrics/angular_score_deg").change().get<double>() == Approx(0.2));
    // Sectors are matched by sector, and counted exactly.
    CHECK(find(r, "/metrics/by_sector/sector_deg=45/angular_score_deg").verdict == Verdict::Ok);
    CHECK(find(r, "/metrics/by_sector/sector_deg=45/samples").kind == QuantityKind::Count);
    // The circular mean direction has no better direction: not compared.
    for (const auto& f : r.findings) CHECK(f.pointer != "/metrics/circ_mean_dir_deg");
    CHECK(r.ignored == 1);
  }
  SECTION("worse angular score beyond tolerance") {
    const auto r = compare_reports(base, eval_report(10.26, 40.0, 7), t);
    CHECK(r.has_regression());
    CHECK(r.exit_code(false) == 1);
    CHECK(find(r, "/metrics/angular_score_deg").verdict == Verdict::Worse);
    // The sector rows moved with it: 11 -> 11.26 is within 0.05 + 0.22 = 0.27.
    CHECK(find(r, "/metrics/by_sector/sector_deg=0/angular_score_deg").verdict == Verdict::Ok);
    // 9 -> 9.26 exceeds 0.05 + 0.18 = 0.23.
    CHECK(find(r, "/metrics/by_sector/sector_deg=45/angular_score_deg").verdict == Verdict::Worse);
    CHECK_THAT(r.table(), Catch::Contains("/metrics/angular_score_deg") && Catch::Contains("REGRESSION (worse)"));
  }
  SECTION("an improvement beyond tolerance is reported, exit 1 only when strict") {
    const auto r = compare_reports(base, eval_report(9.0, 40.0, 7), t);
    CHECK_FALSE(r.has_regression());
    CHECK(find(r, "/metrics/angular_score_deg").verdict == Verdict::Improved);
    CHECK(r.exit_code(false) == 0);
    CHECK(r.exit_code(true) == 1);
    CHECK(r.to_json(false)["verdict"] == "improved");
    CHECK_THAT(r.table(), Catch::Contains("improved, update the baseline"));
  }
  SECTION("a count that changes by one is a regression") {
    const auto r = compare_reports(base, eval_report(10.0, 40.0, 8), t);
    CHECK(find(r, "/metrics/samples").verdict == Verdict::Changed);
    CHECK(r.exit_code(false) == 1);
  }
  SECTION("a metric that became null is missing") {
    Json n = base;
    n["metrics"]["mape_pct"] = nullptr;
    const auto r = compare_reports(base, n, t);
    CHECK(find(r, "/metrics/mape_pct").verdict == Verdict::Missing);
  }
}

TEST_CASE("compare rows: matched by key, a missing row is a regression, a new row a note", "[check]") {
  auto row = [](const std::string& key, double mape) {
    return Json{{"key", key},
                {"metrics", {{"mape_pct", {{"mean", mape}, {"std", 1.0}, {"values", {mape - 1, mape + 1}}}}}},
                {"timings", {{"train_s", {{"mean", 3.0}, {"std", 0.1}}}}},
                {"model", {{"parameters", 100}}}};
  };
  const Json base = {{"command", "compare"},
                     {"metrics", Json::object()},
                     {"results", {{"table", Json::array({row("lstm", 10.0), row("mlp", 20.0)})}}}};
  Json n = base;
  n["results"]["table"] = Json::array({row("cnn", 30.0), row("lstm", 10.1)});  // reordered, mlp gone, cnn new
  n["results"]["table"][1]["timings"]["train_s"]["mean"] = 99.0;                // timings are never compared
  const auto r = compare_reports(base, n, Tolerances());
  CHECK(find(r, "/results/table/lstm/metrics/mape_pct/mean").verdict == Verdict::Ok);
  CHECK(find(r, "/results/table/mlp").verdict == Verdict::Missing);
  CHECK(find(r, "/results/table/cnn").verdict == Verdict::Added);
  for (const auto& f : r.findings) CHECK(f.pointer.find("timings") == std::string::npos);
  CHECK(r.has_regression());
  CHECK(r.count(Verdict::Added) == 1);
}

TEST_CASE("sweep rows are matched by their params and seed", "[check]") {
  auto row = [](double lr, int hidden, double score) {
    return Json{{"params", {{"train.lr", lr}, {"train.model.hidden", hidden}}},
                {"metrics", {{"angular_score_deg", {{"mean", score}, {"std", nullptr}, {"values", {score}}}}}},
                {"timings", {{"train_s", {{"mean", 1.0}}}}},
                {"model", {{"parameters", 10 * hidden}}}};
  };
  const Json base = {{"command", "sweep"},
                     {"results", {{"table", Json::array({row(0.001, 20, 5.0), row(0.01, 20, 6.0)})}}}};
  Json n = base;
  n["results"]["table"] = Json::array({row(0.01, 20, 7.0), row(0.001, 20, 5.0)});
  const auto r = compare_reports(base, n, Tolerances());
  // 6 -> 7 exceeds 0.05 + 0.12: worse; the other row is equal.
  CHECK(find(r, "/results/table/train.lr=0.01,train.model.hidden=20/metrics/angular_score_deg/mean").verdict ==
        Verdict::Worse);
  CHECK(find(r, "/results/table/train.lr=0.001,train.model.hidden=20/metrics/angular_score_deg/mean").verdict ==
        Verdict::Ok);
  CHECK(find(r, "/results/table/train.lr=0.01,train.model.hidden=20/model/parameters").kind == QuantityKind::Count);
}

TEST_CASE("train reports: the final loss is lower-is-better, the per-epoch history is not compared", "[check]") {
  const Json base = {{"command", "train"},
                     {"results",
                      {{"final_train_loss", 0.010},
                       {"train_windows", 100},
                       {"history", Json::array({{{"epoch", 1}, {"train_loss", 0.5}, {"seconds", 0.1}}})}}}};
  Json n = base;
  n["results"]["final_train_loss"] = 0.0104;  // allowed 1e-4 + 0.02 * 0.01 = 3e-4: beyond
  n["results"]["history"][0]["seconds"] = 5.0;
  const auto r = compare_reports(base, n, Tolerances());
  CHECK(find(r, "/results/final_train_loss").kind == QuantityKind::Loss);
  CHECK(find(r, "/results/final_train_loss").verdict == Verdict::Worse);
  CHECK(r.findings.size() == 2);
}

TEST_CASE("report differences name the command, the schema version and the config keys", "[check]") {
  Json a = eval_report(1.0, 1.0, 1), b = a;
  CHECK(report_differences(a, b).empty());
  b["command"] = "train";
  b["schema_version"] = 3;
  b["config_sha256"] = "def";
  b["config"]["eval"]["mape_floor"] = 0.1;
  const auto d = report_differences(a, b);
  REQUIRE(d.size() == 3);
  CHECK_THAT(d[0], Catch::Contains("\"eval\"") && Catch::Contains("\"train\""));
  CHECK_THAT(d[1], Catch::Contains("schema_version"));
  CHECK_THAT(d[2], Catch::Contains("/config/eval/mape_floor (0.05 -> 0.1)"));
}

TEST_CASE("run_check: refuses other commands, updates atomically with the reason", "[check]") {
  test::TempDir dir;
  const auto base = dir.write("base.json", eval_report(10.0, 40.0, 7).dump());
  Json other = eval_report(10.0, 40.0, 7);
  other["command"] = "train";
  const auto fresh = dir.write("new.json", eval_report(12.0, 40.0, 7).dump());
  const auto wrong = dir.write("train.json", other.dump());

  CheckOptions o;
  o.new_report = wrong;
  o.baseline = base;
  CHECK_THROWS_AS(run_check(o), ConfigError);
  o.allow_config_change = true;
  CHECK(run_check(o).envelope_differences.size() == 1);

  o = {};
  o.new_report = fresh;
  o.baseline = base;
  const auto run = run_check(o);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.summary(), Catch::Contains("/metrics/angular_score_deg worse"));
  CHECK(run.to_report()["results"]["verdict"] == "regression");

  o.update = true;
  CHECK_THROWS_AS(run_check(o), ConfigError);  // no reason
  CHECK(test::read_text(base) == eval_report(10.0, 40.0, 7).dump());
  o.reason = "deliberate: new sensors";
  const auto updated = run_check(o);
  CHECK(updated.exit_code == 0);
  CHECK(updated.updated);
  const Json written = Json::parse(test::read_text(base));
  CHECK(written["metrics"]["angular_score_deg"] == 12.0);
  CHECK(written["baseline_update"]["reason"] == "deliberate: new sensors");
  CHECK(written["baseline_update"]["previous_sha256"].get<std::string>().size() == 64);
  // Nothing but the three files: the update went through a temporary file renamed into place.
  CHECK(dir.entries() == std::vector<std::string>{"base.json", "new.json", "train.json"});
  // The updated baseline compares equal to the report it came from.
  o.update = false;
  o.reason.clear();
  CHECK(run_check(o).exit_code == 0);
}

TEST_CASE("shapes: a block gone or new, numbers only one side has, signed errors not compared", "[check]") {
  const Json base = {{"metrics", {{"mae_deg", 1.0}, {"mean_dir_error_deg", -3.0}, {"smoothed", {{"mae_deg", 2.0}}}}}};
  Json n = base;
  n["metrics"]["smoothed"] = nullptr;       // the smoothed block is gone
  n["metrics"]["mean_dir_error_deg"] = 9.0;  // signed: its size is not a direction, so not compared
  n["metrics"]["median_abs_err_deg"] = 1.0;  // only in the new report
  const auto r = compare_reports(base, n, Tolerances());
  CHECK(find(r, "/metrics/smoothed").verdict == Verdict::Missing);
  CHECK(find(r, "/metrics/median_abs_err_deg").verdict == Verdict::Added);
  CHECK(find(r, "/metrics/mae_deg").verdict == Verdict::Ok);
  for (const auto& f : r.findings) CHECK(f.pointer != "/metrics/mean_dir_error_deg");
  CHECK(r.findings.size() == 3);
  CHECK(r.ignored == 1);
}
