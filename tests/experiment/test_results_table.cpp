// The results table of compare and sweep: typed rows and their JSON (written once, read back),
// the printers over a column list, and a scored trial's trial-file fields.
#include <catch2/catch.hpp>

#include <cmath>

#include "wavedir/core/error.hpp"
#include "wavedir/experiment/results_table.hpp"
#include "wavedir/experiment/scored_trial.hpp"

using Json = nlohmann::json;
using namespace wavedir::experiment;

namespace {

TableRow sweep_row(const std::string& id, std::vector<double> mape) {
  TableRow row;
  SweepRowInfo info;
  info.id = id;
  info.index = 3;
  info.params = {{"train.lr", 0.01}};
  info.train_windows = 40;
  row.sweep = info;
  row.seeds = {0, 1};
  row.trials_ok = 2;
  row.metrics["mape_pct"] = stat_of(mape);
  row.train_s = stat_of({1.0, 3.0});
  row.windows_per_s = stat_of({100.0, 300.0});
  row.model = {{"hidden", 4}, {"parameters", 12345}, {"type", "lstm"}};
  return row;
}

}  // namespace

TEST_CASE("a statistic: the mean, the sample std and why one is null", "[results_table]") {
  // {1, 2, 4}: mean 7/3; squared deviations 16/9 + 1/9 + 25/9 = 42/9, over n - 1 = 2: 7/3.
  const Stat s = stat_of({1.0, 2.0, 4.0});
  CHECK(*s.mean == Approx(7.0 / 3.0));
  CHECK(*s.std == Approx(std::sqrt(7.0 / 3.0)));
  CHECK(to_json(s).size() == 3);  // no reason when both are numbers
  CHECK(to_json(stat_of({5.0})) == Json{{"mean", 5.0}, {"std", nullptr}, {"values", {5.0}}, {"std_null_reason", "fewer than two values"}});
  CHECK(to_json(stat_of({})) ==
        Json{{"mean", nullptr}, {"std", nullptr}, {"values", Json::array()}, {"null_reason", "no trial produced this value"}});
}

TEST_CASE("a table row's JSON: compare, training-free and sweep rows, read back unchanged", "[results_table]") {
  TableRow model;
  model.compare = CompareRowInfo{"lstm", "LSTM (proposed)", "lstm", "paper", false, {{"lr", 0.01}}, ""};
  model.seeds = {0, 1};
  model.trials_ok = 1;
  model.failed = {{1, "non-finite loss"}};
  model.metrics["angular_score_deg"] = stat_of({2.5});
  model.train_s = stat_of({4.0});
  model.windows_per_s = stat_of({50.0});
  model.model = {{"hidden", 8}, {"parameters", 1170}};
  const Json m = to_json(model);
  CHECK(m["key"] == "lstm");
  CHECK(m["training_free"] == false);
  CHECK(m["overrides"] == Json{{"lr", 0.01}});
  CHECK_FALSE(m.contains("note"));
  CHECK(m["failed"] == Json::array({{{"seed", 1}, {"error", "non-finite loss"}}}));
  CHECK(m["metrics"]["angular_score_deg"]["mean"] == 2.5);
  CHECK(m["timings"]["train_s"]["mean"] == 4.0);
  CHECK(to_json(table_row_from_json(m)) == m);

  TableRow free;
  free.compare = CompareRowInfo{"constant", "Constant predictor", "constant", "none", true, Json::object(), "the bar"};
  free.model = {{"parameters", 0}};
  const Json f = to_json(free);
  CHECK(f["note"] == "the bar");
  CHECK_FALSE(f.contains("failed"));  // no trials, nothing failed
  CHECK_FALSE(f.contains("overrides"));
  CHECK(f["timings"] == Json{{"train_s", nullptr}, {"windows_per_s", nullptr}});
  CHECK(to_json(table_row_from_json(f)) == f);

  const Json s = to_json(sweep_row("003-lr=0.01", {10.0, 20.0}));
  CHECK(s["id"] == "003-lr=0.01");
  CHECK(s["index"] == 3);
  CHECK(s["windows"] == Json{{"train", 40}, {"test", nullptr}});
  CHECK_FALSE(s.contains("key"));
  CHECK(to_json(table_row_from_json(s)) == s);

  Json broken = s;
  broken.erase("seeds");
  CHECK_THROWS_AS(table_row_from_json(broken), wavedir::DataError);
}

TEST_CASE("the printers: one CSV and one Markdown grid from a column list", "[results_table]") {
  const std::vector<TableRow> rows = {sweep_row("a", {10.0, 20.0}), sweep_row("b,c", {1.0})};
  const std::vector<Column> csv = {
      csv_column("id", [](const TableRow& r) { return Json(r.sweep->id); }),
      csv_column("mape_mean", [](const TableRow& r) { return r.metric_json("mape_pct")["mean"]; }),
      csv_column("mape_std", [](const TableRow& r) { return r.metric_json("mape_pct")["std"]; })};
  // A cell with a comma is quoted; a null std is an empty cell.
  CHECK(table_csv(csv, rows) == "id,mape_mean,mape_std\na,15.0,7.0710678118654755\n\"b,c\",1.0,\n");

  std::vector<Column> md = {markdown_column("Id", true, [](const TableRow& r) { return r.sweep->id; }),
                            metric_markdown_column("mape_pct")};
  for (auto& c : cost_markdown_columns()) md.push_back(c);
  // Mean ± std with the metric's decimals; 12345 parameters grouped; times' means.
  CHECK(table_markdown(md, rows) ==
        "| Id | MAPE (%) | Parameters | Training time (s) | Windows/s | Seeds |\n"
        "|---|---:|---:|---:|---:|---:|\n"
        "| a | 15.00 ± 7.07 | 12,345 | 2.0 | 200 | 2 |\n"
        "| b,c | 1.00 | 12,345 | 2.0 | 200 | 2 |\n");

  TableRow failed = rows[0];
  failed.trials_ok = 1;
  failed.failed = {{1, "non-finite loss"}};
  CHECK(cost_markdown_columns()[3].text(failed) == "1 (1 failed)");
  CHECK(failed_trials_markdown({failed}, [](const TableRow& r) { return r.sweep->id; }) ==
        "\nFailed trials (not in the means):\n\n- a seed 1: non-finite loss\n");
  CHECK(failed_trials_markdown(rows, [](const TableRow& r) { return r.sweep->id; }).empty());
}

TEST_CASE("a scored trial's trial-file fields, written and read back in one place", "[results_table]") {
  ScoredTrial t;
  t.metrics = {{"angular_score_deg", 3.5}, {"mape_pct", 12.0}};
  t.timings.train_s = 0.25;
  t.timings.windows_per_s = 4000.0;
  t.test_windows = 375;
  t.model = {{"type", "lstm"}, {"hidden", 8}, {"parameters", 1170}};
  t.training = TrainingSummary{0.23, 1501, 0, 2};
  t.labels = TrialLabels{"lstm", "LSTM (proposed)", "lstm"};
  const TrialOutcome out = to_outcome(t);
  CHECK(out.timings == Json{{"train_s", 0.25}, {"windows_per_s", 4000.0}});
  CHECK(out.extra["training"] == Json{{"final_train_loss", 0.23}, {"train_windows", 1501}, {"val_windows", 0}, {"epochs_run", 2}});
  CHECK(out.extra["key"] == "lstm");
  // The record the engine writes: the outcome's fields beside its own.
  Json record = out.extra;
  record["status"] = "ok";
  record["error"] = nullptr;
  record["metrics"] = out.metrics;
  record["timings"] = out.timings;
  const ScoredTrial back = scored_trial_from_record(record);
  CHECK(back.ok);
  CHECK(back.metrics == t.metrics);
  CHECK(*back.timings.train_s == 0.25);
  CHECK(*back.test_windows == 375);
  CHECK(back.model == t.model);
  CHECK(back.training->train_windows == 1501);
  CHECK(back.labels->label == "LSTM (proposed)");
  CHECK(to_outcome(back).extra == out.extra);

  // A failed trial: its reason and test windows, no model, no timings.
  const Json failed = {{"status", "failed"}, {"error", "non-finite loss"}, {"metrics", Json::object()},
                       {"timings", Json::object()}, {"test_windows", 194}};
  const ScoredTrial f = scored_trial_from_record(failed);
  CHECK_FALSE(f.ok);
  CHECK(f.error == "non-finite loss");
  CHECK_FALSE(f.timings.train_s);
  CHECK(f.model.is_null());
  CHECK(to_outcome(f).extra == Json{{"test_windows", 194}});
  Json bad = failed;
  bad["timings"] = {{"train_s", "slow"}};
  CHECK_THROWS_AS(scored_trial_from_record(bad), wavedir::DataError);
}
