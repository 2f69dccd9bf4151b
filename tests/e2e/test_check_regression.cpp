// End-to-end: `wavedir check --new --baseline` on report files (docs/regression.md), and the
// report schemas of docs/schemas/ with the tests' validator.
#include <catch2/catch.hpp>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "json_schema.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/metrics/metric_table.hpp"

using wavedir::test::run_wavedir;
using wavedir::test::TempDir;
using Json = nlohmann::json;

namespace {

Json envelope(const std::string& command) {
  return {{"schema_version", wavedir::io::kReportSchemaVersion},
          {"wavedir_version", {{"version", "0.1.0"}, {"git_commit", "abc"}, {"build_flags", "Release"}}},
          {"command", command},
          {"config", {{"eval", {{"mape_floor", 0.05}}}}},
          {"config_sha256", "0a"},
          {"inputs", Json::array()},
          {"seed", nullptr},
          {"threads", nullptr},
          {"metrics", Json::object()},
          {"timings", {{"total_s", 0.5}}},
          {"created_at", "2026-12-14T00:00:00Z"}};
}

Json metric_values(double angular) {
  return {{"angular_score_deg", angular}, {"mape_pct", 2 * angular}, {"mae_deg", angular / 2},
          {"median_abs_err_deg", angular / 3}};
}

Json eval_report(double angular) {
  Json r = envelope("eval");
  Json m = metric_values(angular);
  m["samples"] = 50;
  m["null_reasons"] = Json::object();
  m["by_sector"] = Json::array({{{"sector_deg", 0}, {"from_deg", -22.5}, {"to_deg", 22.5}, {"samples", 50},
                                 {"angular_score_deg", angular}}});
  r["metrics"] = m;
  r["results"] = {{"baselines", {{"constant", metric_values(100)}, {"heading_shortcut", metric_values(0)}}},
                  {"windows", 50},
                  {"model", {{"type", "lstm"}}}};
  return r;
}

Json stat(double mean) { return {{"mean", mean}, {"std", nullptr}, {"values", {mean}}}; }

Json compare_row(const std::string& key, double angular) {
  return {{"key", key},
          {"label", key},
          {"type", key},
          {"training_free", false},
          {"metrics", {{"angular_score_deg", stat(angular)}, {"mape_pct", stat(2 * angular)}}},
          {"timings", {{"train_s", stat(1.0)}}},
          {"model", {{"parameters", 100}}}};
}

Json compare_report(const std::vector<std::string>& keys) {
  Json r = envelope("compare");
  Json table = Json::array();
  for (const auto& k : keys) table.push_back(compare_row(k, 10.0));
  r["results"] = {{"table", table}, {"trials", Json::array()}, {"seeds", {0}}};
  return r;
}

}  // namespace

TEST_CASE("check: a worse angular score beyond tolerance exits 1 and names the metric", "[e2e][check]") {
  TempDir dir;
  const auto base = dir.write("base.json", eval_report(10.0).dump());
  // Allowed: 0.05 + 2 % of 10 = 0.25 deg; 10.5 is beyond.
  const auto worse = dir.write("new.json", eval_report(10.5).dump());
  auto r = run_wavedir("check --new " + worse + " --baseline " + base + " --report " + dir.file("diff.json"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("/metrics/angular_score_deg") && Catch::Contains("REGRESSION (worse)"));
  CHECK_THAT(r.err, Catch::Contains("error: ") && Catch::Contains("/metrics/angular_score_deg worse"));
  // The table names the columns; stdout holds the findings, DIFF.json the same report.
  CHECK_THAT(r.err, Catch::Contains("metric") && Catch::Contains("baseline") && Catch::Contains("tolerance"));
  const Json out = Json::parse(r.out);
  CHECK(out["command"] == "check");
  CHECK(out["results"]["verdict"] == "regression");
  CHECK(Json::parse(wavedir::test::read_text(dir.file("diff.json")))["results"]["verdict"] == "regression");
}

TEST_CASE("check: within tolerance exits 0, and an improvement is reported, exit 1 with --strict", "[e2e][check]") {
  TempDir dir;
  const auto base = dir.write("base.json", eval_report(10.0).dump());
  const auto within = dir.write("within.json", eval_report(10.2).dump());
  auto r = run_wavedir("check --new " + within + " --baseline " + base);
  CHECK(r.exit_code == 0);
  CHECK(Json::parse(r.out)["results"]["verdict"] == "ok");

  const auto better = dir.write("better.json", eval_report(8.0).dump());
  r = run_wavedir("check --new " + better + " --baseline " + base);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("improved, update the baseline"));
  CHECK(Json::parse(r.out)["results"]["verdict"] == "improved");
  r = run_wavedir("check --new " + better + " --baseline " + base + " --strict");
  CHECK(r.exit_code == 1);

  // A tolerances file loosens the metrics: 10.5 (MAPE 21 against 20) passes with 1 + 10 % allowed.
  const auto worse = dir.write("worse.json", eval_report(10.5).dump());
  const auto tol = dir.write("t.json", R"({"rules": {"/metrics/**": {"abs": 1.0, "rel": 0.1, "why": "test"}}})");
  r = run_wavedir("check --new " + worse + " --baseline " + base + " --tolerances " + tol);
  CHECK(r.exit_code == 0);
  // A misspelt key in it is a usage error naming the key.
  const auto bad = dir.write("bad.json", R"({"rulez": {}})");
  r = run_wavedir("check --new " + worse + " --baseline " + base + " --tolerances " + bad);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/rulez") && Catch::Contains("did you mean 'rules'"));
  // So is a duplicate rule, which JSON would silently resolve to the last one.
  const auto dup = dir.write("dup.json", R"({"rules": {"/metrics/**": {"abs": 1.0}, "/metrics/**": {"abs": 9.0}}})");
  r = run_wavedir("check --new " + worse + " --baseline " + base + " --tolerances " + dup);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("dup.json: /rules/~1metrics~1**: duplicate key"));
}

TEST_CASE("check: rows missing from a compare report are findings, new rows notes", "[e2e][check]") {
  TempDir dir;
  const auto base = dir.write("base.json", compare_report({"lstm", "mlp", "cnn"}).dump());
  const auto fewer = dir.write("new.json", compare_report({"cnn", "lstm", "resnet18"}).dump());
  auto r = run_wavedir("check --new " + fewer + " --baseline " + base);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("/results/table/mlp") && Catch::Contains("REGRESSION (missing)"));
  CHECK_THAT(r.err, Catch::Contains("/results/table/resnet18") && Catch::Contains("note (new)"));
  const Json out = Json::parse(r.out);
  CHECK(out["results"]["counts"]["missing"] == 1);
  CHECK(out["results"]["counts"]["new"] == 1);
}

TEST_CASE("check: sweep rows are matched by their params, and a grid point missing is a regression", "[e2e][check]") {
  TempDir dir;
  auto sweep = [](const std::vector<std::pair<double, double>>& points) {
    Json r = envelope("sweep");
    Json table = Json::array();
    for (const auto& [lr, score] : points)
      table.push_back({{"params", {{"train.lr", lr}}},
                       {"metrics", {{"angular_score_deg", stat(score)}}},
                       {"timings", {{"train_s", stat(1.0)}}},
                       {"model", {{"parameters", 50}}}});
    r["results"] = {{"table", table}};
    return r;
  };
  const auto base = dir.write("base.json", sweep({{0.001, 5.0}, {0.01, 6.0}}).dump());
  // Reordered and equal: ok.
  auto r = run_wavedir("check --new " + dir.write("same.json", sweep({{0.01, 6.0}, {0.001, 5.0}}).dump()) +
                       " --baseline " + base);
  CHECK(r.exit_code == 0);
  r = run_wavedir("check --new " + dir.write("fewer.json", sweep({{0.001, 5.0}}).dump()) + " --baseline " + base);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("/results/table/train.lr=0.01") && Catch::Contains("missing"));
}

TEST_CASE("check: a report of another command or config is exit 2 naming the difference", "[e2e][check]") {
  TempDir dir;
  const auto base = dir.write("base.json", eval_report(10.0).dump());
  Json other = compare_report({"lstm"});
  const auto cmp = dir.write("cmp.json", other.dump());
  auto r = run_wavedir("check --new " + cmp + " --baseline " + base);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("command") && Catch::Contains("\"eval\"") && Catch::Contains("\"compare\""));
  CHECK(r.out.empty());

  Json changed = eval_report(10.0);
  changed["config"]["eval"]["mape_floor"] = 0.1;
  changed["config_sha256"] = "0b";
  const auto cfg = dir.write("cfg.json", changed.dump());
  r = run_wavedir("check --new " + cfg + " --baseline " + base);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("/config/eval/mape_floor"));
  r = run_wavedir("check --new " + cfg + " --baseline " + base + " --allow-config-change");
  CHECK(r.exit_code == 0);

  Json next_version = eval_report(10.0);
  next_version["schema_version"] = wavedir::io::kReportSchemaVersion + 1;
  r = run_wavedir("check --new " + dir.write("next_version.json", next_version.dump()) + " --baseline " + base);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("schema_version"));
  // --new without --baseline is a usage error.
  CHECK(run_wavedir("check --new " + cfg).exit_code == 2);
}

TEST_CASE("check --update rewrites the baseline atomically and records why", "[e2e][check]") {
  TempDir dir;
  const std::string original = eval_report(10.0).dump();
  const auto base = dir.write("base.json", original);
  const auto fresh = dir.write("new.json", eval_report(20.0).dump());
  // Without a reason: usage error, the baseline untouched.
  auto r = run_wavedir("check --new " + fresh + " --baseline " + base + " --update");
  CHECK(r.exit_code == 2);
  CHECK(wavedir::test::read_text(base) == original);
  // A new report that is not JSON: exit 1, the baseline untouched, no temporary file left.
  const auto broken = dir.write("broken.json", "{\"command\": ");
  r = run_wavedir("check --new " + broken + " --baseline " + base + " --update --reason x");
  CHECK(r.exit_code == 1);
  CHECK(wavedir::test::read_text(base) == original);
  r = run_wavedir("check --new " + fresh + " --baseline " + base + " --update --reason 'new sensors'");
  CHECK(r.exit_code == 0);
  CHECK(dir.entries() == std::vector<std::string>{"base.json", "broken.json", "new.json"});
  const Json written = Json::parse(wavedir::test::read_text(base));
  CHECK(written["metrics"]["angular_score_deg"] == 20.0);
  CHECK(written["baseline_update"]["reason"] == "new sensors");
  CHECK(written["baseline_update"]["git_commit"] == "abc");
  CHECK(written["baseline_update"]["updated_at"].get<std::string>().size() == 20);
  CHECK(wavedir::test::validate_report(written).empty());
  // The updated baseline passes against the report it came from.
  CHECK(run_wavedir("check --new " + fresh + " --baseline " + base).exit_code == 0);
  // A baseline that does not exist yet is created by --update.
  r = run_wavedir("check --new " + fresh + " --baseline " + dir.file("fresh_base.json") + " --update --reason first");
  CHECK(r.exit_code == 0);
  CHECK(wavedir::test::file_exists(dir.file("fresh_base.json")));
}

TEST_CASE("report schemas: the validator, the metrics table, a hand-written sweep report", "[e2e][schemas]") {
  const std::string dir = wavedir::test::report_schema_dir();
  const Json schema = Json::parse(R"({"type": "object", "required": ["a"],
      "properties": {"a": {"type": "integer", "minimum": 1}, "b": {"enum": ["x", "y"]},
                     "c": {"type": "array", "items": {"$ref": "#/$defs/n"}}},
      "additionalProperties": false, "$defs": {"n": {"type": ["number", "null"]}}})");
  CHECK(wavedir::test::validate_json(Json::parse(R"({"a": 2, "b": "x", "c": [1.5, null]})"), schema, dir).empty());
  const auto errors = wavedir::test::validate_json(Json::parse(R"({"a": 0, "b": "z", "c": ["s"], "d": 1})"), schema, dir);
  REQUIRE(errors.size() == 4);
  CHECK_THAT(errors[0], Catch::StartsWith("/a: below the minimum"));
  CHECK_THAT(errors[1], Catch::StartsWith("/b:"));
  CHECK_THAT(errors[2], Catch::StartsWith("/c/0: expected type"));
  CHECK_THAT(errors[3], Catch::StartsWith("/d: not allowed"));
  CHECK(wavedir::test::validate_json(Json::parse(R"({"b": "x"})"), schema, dir).size() == 1);

  // The schemas' metric keys are the metrics table's.
  const Json env_schema = Json::parse(wavedir::test::read_text(dir + "/envelope.schema.json"));
  std::vector<std::string> keys, stat_keys, table;
  for (const auto& [k, v] : env_schema["$defs"]["metric_values"]["properties"].items()) keys.push_back(k);
  for (const auto& [k, v] : env_schema["$defs"]["metric_statistics"]["properties"].items()) stat_keys.push_back(k);
  for (const auto& m : wavedir::metrics::metric_table()) table.push_back(m.key);
  std::sort(table.begin(), table.end());
  CHECK(keys == table);
  CHECK(stat_keys == table);

  // The documented sweep shape, written by hand (wavedir sweep is not built yet).
  Json sweep = envelope("sweep");
  sweep["results"] = {{"table", Json::array({{{"params", {{"train.lr", 0.001}, {"train.model.hidden", 20}}},
                                              {"metrics", {{"angular_score_deg", stat(5.0)}}},
                                              {"timings", {{"train_s", stat(2.0)}}},
                                              {"model", {{"parameters", 3082}}}}})}};
  CHECK(wavedir::test::validate_report(sweep).empty());
  sweep["results"]["table"][0]["metrics"]["angular_scor_deg"] = stat(1.0);
  const auto sweep_errors = wavedir::test::validate_report(sweep);
  REQUIRE(sweep_errors.size() == 1);
  CHECK_THAT(sweep_errors[0], Catch::Contains("/results/table/0/metrics/angular_scor_deg"));
  // And the hand-written eval and compare reports of these tests match theirs.
  CHECK(wavedir::test::validate_report(eval_report(1.0)).empty());
  CHECK(wavedir::test::validate_report(compare_report({"lstm"})).empty());
  Json no_command = eval_report(1.0);
  no_command["command"] = "frobnicate";
  CHECK(wavedir::test::validate_report(no_command).size() == 1);
}

TEST_CASE("the deprecated --out of eval, spectral and check still writes the report and says so once",
          "[e2e][check]") {
  TempDir dir;
  const auto base = dir.write("base.json", eval_report(10.0).dump());
  const auto fresh = dir.write("new.json", eval_report(10.0).dump());
  // The old spelling: the report is written as with --report, and one line on stderr says so.
  auto r = run_wavedir("check --new " + fresh + " --baseline " + base + " --out " + dir.file("old.json"));
  CHECK(r.exit_code == 0);
  CHECK(Json::parse(wavedir::test::read_text(dir.file("old.json")))["command"] == "check");
  const std::string warning = "--out is deprecated for check's report; use --report";
  CHECK_THAT(r.err, Catch::Contains(warning));
  CHECK(r.err.find(warning) == r.err.rfind(warning));
  // The new spelling says nothing of the kind; both at once are a usage error.
  r = run_wavedir("check --new " + fresh + " --baseline " + base + " --report " + dir.file("new_spelling.json"));
  CHECK(r.exit_code == 0);
  CHECK(wavedir::test::file_exists(dir.file("new_spelling.json")));
  CHECK_THAT(r.err, !Catch::Contains("deprecated"));
  r = run_wavedir("check --new " + fresh + " --baseline " + base + " --report " + dir.file("a.json") + " --out " +
                  dir.file("b.json"));
  CHECK(r.exit_code == 2);
  // eval and spectral: the warning comes before any work, so a run that fails on its data shows
  // it too; without either spelling the report is required (exit 2, naming --report).
  const auto not_a_log = dir.write("not_a_log.csv", "a,b\n1,2\n");
  r = run_wavedir("spectral --input " + not_a_log + " --out " + dir.file("s.json"));
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.err, Catch::Contains("--out is deprecated for spectral's report; use --report"));
  r = run_wavedir("eval --model " + base + " --data " + not_a_log + " --out " + dir.file("e.json"));
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.err, Catch::Contains("--out is deprecated for eval's report; use --report"));
  r = run_wavedir("eval --model " + base + " --data " + not_a_log);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--report is required"));
}
