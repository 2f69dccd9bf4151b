// What goes under which key of a report (docs/design.md §4, §10.3): `metrics` holds only
// scores of the metrics table, `counts` only integer counts of work. clean, segment and window
// score nothing, so the real CLI's reports of them on the pool-small logs have empty metrics,
// and their counts add up as the stages promise.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "wavedir/metrics/metric_table.hpp"

using Json = nlohmann::json;
using wavedir::test::read_text;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

// The keys under `metrics` that are no row of the metrics table (a metric block's own
// bookkeeping, samples, null_reasons, by_sector and smoothed, is not found in a data stage).
std::vector<std::string> non_scores_under_metrics(const Json& report) {
  std::vector<std::string> out;
  for (const auto& [key, value] : report.at("metrics").items()) {
    bool known = false;
    for (const auto& metric : wavedir::metrics::metric_table()) known = known || metric.key == key;
    if (!known) out.push_back(key);
  }
  return out;
}

// The JSON pointers under `counts` that hold anything but a non-negative integer (or an object
// of them).
void non_counts(const Json& value, const std::string& at, std::vector<std::string>& out) {
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) non_counts(item, at + "/" + key, out);
    return;
  }
  if (!value.is_number_integer() || value.get<std::int64_t>() < 0) out.push_back(at);
}

std::vector<std::string> non_counts_under_counts(const Json& report) {
  std::vector<std::string> out;
  if (!report.contains("counts") || !report["counts"].is_object() || report["counts"].empty()) return {"/counts (none)"};
  non_counts(report["counts"], "/counts", out);
  return out;
}

std::int64_t count(const Json& value) { return value.get<std::int64_t>(); }

}  // namespace

TEST_CASE("the block checks find a count under metrics and a duration under counts", "[report]") {
  const Json wrong = {{"metrics", {{"angular_score_deg", 2.0}, {"rows_in", 10}}},
                      {"counts", {{"rows", 10}, {"dropped", {{"spike", 2}, {"duration_s", 1.5}}}}}};
  CHECK(non_scores_under_metrics(wrong) == std::vector<std::string>{"rows_in"});
  CHECK(non_counts_under_counts(wrong) == std::vector<std::string>{"/counts/dropped/duration_s"});
  CHECK(non_counts_under_counts(Json{{"metrics", Json::object()}}) == std::vector<std::string>{"/counts (none)"});
}

TEST_CASE("clean, segment and window reports hold no count under metrics and only counts under counts",
          "[report]") {
  TempDir dir;
  REQUIRE(run_wavedir("simulate --config " + source_path("configs/sim/pool-small.json") + " --out " + dir.file("sim"))
              .exit_code == 0);
  std::string inputs;
  std::int64_t segmented_rows = 0;
  for (const std::string name : {"traj_00", "traj_01", "traj_02"}) {
    auto r = run_wavedir("clean --config " + source_path("configs/clean/pool.json") + " --input " +
                         dir.file("sim/" + name + ".csv") + " --out " + dir.file(name + ".c.csv"));
    REQUIRE(r.exit_code == 0);
    const Json clean = Json::parse(r.out);
    CHECK(clean["metrics"] == Json::object());
    CHECK(non_scores_under_metrics(clean).empty());
    CHECK(non_counts_under_counts(clean).empty());
    std::int64_t dropped = 0;
    for (const auto& [reason, rows] : clean["counts"]["rows_dropped"].items()) dropped += count(rows);
    CHECK(count(clean["counts"]["rows_in"]) - count(clean["counts"]["rows_out"]) == dropped);
    CHECK(clean["results"]["duration_out_s"].get<double>() <= clean["results"]["duration_in_s"].get<double>());

    r = run_wavedir("segment --config " + source_path("configs/segment/pool.json") + " --input " + dir.file(name + ".c.csv") +
                    " --out " + dir.file(name + ".s.csv"));
    REQUIRE(r.exit_code == 0);
    const Json segment = Json::parse(r.out);
    CHECK(segment["metrics"] == Json::object());
    CHECK(non_counts_under_counts(segment).empty());
    CHECK(segment["counts"]["rows_in"] == clean["counts"]["rows_out"]);
    std::int64_t in_transects = 0;
    for (const auto& transect : segment["results"]["transects"]) in_transects += count(transect["rows"]);
    CHECK(count(segment["counts"]["rows_out"]) == in_transects);
    segmented_rows += count(segment["counts"]["rows_out"]);
    inputs += " --input " + dir.file(name + ".s.csv");
  }

  const auto r = run_wavedir("window --config " + source_path("configs/window/paper-n10.json") + inputs + " --out " +
                             dir.file("win"));
  REQUIRE(r.exit_code == 0);
  const Json window = Json::parse(read_text(dir.file("win/report.json")));
  CHECK(window["metrics"] == Json::object());
  CHECK(non_counts_under_counts(window).empty());
  const auto& windows = window["counts"]["windows"];
  CHECK(count(windows["total"]) == count(windows["train"]) + count(windows["test"]) + count(windows["dropped_by_split"]));
  CHECK(count(windows["total"]) > 0);
  CHECK(count(windows["total"]) <= segmented_rows);
  std::int64_t source_rows = 0;
  for (const auto& source : window["results"]["sources"]) source_rows += count(source["rows"]);
  CHECK(source_rows == segmented_rows);
}
