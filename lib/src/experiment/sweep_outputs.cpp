// The table and outputs of `wavedir sweep` from a set of trials, and a shard's report read back:
// shared by a run, `sweep merge` and the merges of halving's rungs.
#include "sweep_outputs.hpp"

#include <filesystem>
#include <set>

#include "wavedir/core/error.hpp"
#include "wavedir/core/json_text.hpp"
#include "wavedir/core/text_file.hpp"
#include "wavedir/experiment/trial_front_end.hpp"
#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

// A sweep row's model: its type, hyperparameters and size.
Json sweep_model(const Json& model_config, const Json& parameters) {
  Json model = row_model(model_config, parameters);
  model["type"] = model_config.value("type", Json());
  return model;
}

namespace {

// One row per configuration with at least one trial in `run` (a shard: only its own); with
// halving, each marked with the epochs it reached.
std::vector<TableRow> sweep_rows(const Json& configurations, const TrialEngineResult& run, const Json& halving) {
  std::set<std::string> present;
  for (const auto& t : run.trials) present.insert(t.spec.group);
  std::vector<TableRow> rows;
  for (const auto& c : configurations) {
    const std::string id = c.at("id").get<std::string>();
    if (!present.count(id)) continue;
    TableRow row = aggregate_row(run, id);
    SweepRowInfo info;
    info.id = id;
    info.index = c.at("index").get<std::size_t>();
    info.params = c.at("params");
    row.model = c.at("model");
    // The trained model's config and size (what a trial recorded), else the probe's.
    if (const auto trial = last_ok_trial(run, id)) {
      if (!trial->model.is_null())
        row.model = sweep_model(trial->model, trial->model.value("parameters", c["model"]["parameters"]));
      if (trial->training) info.train_windows = trial->training->train_windows;
      info.test_windows = trial->test_windows;
    }
    if (halving.is_object()) {
      info.epochs = halving.at("epochs_reached").at(id).get<int>();
      info.partial = *info.epochs < halving.at("epochs").get<int>();
    }
    row.sweep = info;
    rows.push_back(std::move(row));
  }
  return rows;
}

Json best_rows(const std::vector<TableRow>& rows) {
  Json best = Json::object();
  for (const auto& m : metrics::metrics_at(metrics::MetricLevel::Seeds)) {
    if (!m.lower_is_better) continue;
    const TableRow* pick = nullptr;
    double value = 0.0;
    for (const auto& row : rows) {
      if (row.sweep && row.sweep->partial) continue;  // stopped at a rung: a shorter training
      const auto it = row.metrics.find(m.key);
      if (it == row.metrics.end() || !it->second.mean) continue;
      const double v = *it->second.mean;
      if (!pick || (*m.lower_is_better ? v < value : v > value)) {
        pick = &row;
        value = v;
      }
    }
    if (pick) best[m.key] = {{"id", pick->sweep->id}, {"params", pick->sweep->params}, {"mean", value},
                             {"lower_is_better", *m.lower_is_better}};
  }
  return best;
}

}  // namespace

// The table, the best rows and the files, for a run and for a merge alike.
void write_sweep_outputs(SweepRun& out, const TrialEngineResult& run, const Json& results_base, const std::string& out_dir) {
  out.rows = sweep_rows(results_base.at("configurations"), run, results_base.value("halving", Json()));
  out.table = to_json(out.rows);
  out.trained = run.run;
  out.reused = run.reused;
  Json results = results_base;
  results["table"] = out.table;
  results["best"] = best_rows(out.rows);
  results["trials"] = trial_list(run, out_dir);
  results["trained"] = out.trained;
  results["reused"] = out.reused;
  out.report.results() = results;
  const auto varied = results.at("varied").get<std::vector<std::string>>();
  write_outputs(out.report, run, out_dir, "sweep", [&](const Json&) { return sweep_csv(out.rows, varied); },
                [&](const Json& final_results) { return sweep_markdown(out.rows, final_results); });
}


Json read_sweep_report(const std::string& dir) {
  const std::string path = (fs::path(dir) / "sweep.json").string();
  if (!fs::is_regular_file(path)) throw ConfigError(path + ": missing (not the output of `wavedir sweep`)");
  Json j;
  try {
    // Bounded (core/text_file); duplicate keys and 1e400 named with their pointer.
    j = parse_json_data(read_text_file(path, kReportTextMaxBytes, "report", TextFileRole::Data), path);
  } catch (const Error&) {
    throw;  // named already, or Interrupted
  } catch (const std::exception& e) {
    throw DataError(path + ": unreadable (" + std::string(e.what()) + ")");
  }
  if (j.value("command", "") != "sweep" || !j.contains("results") || !j["results"].contains("plan_hash"))
    throw ConfigError(path + ": not the report of `wavedir sweep`");
  return j;
}

void start_merge_report(io::Report& report, const Json& shard_report) {
  Json config = shard_report.value("config", Json::object());
  if (config.contains("sweep")) {
    config["sweep"]["shard"] = "1/1";
    config["sweep"].erase("rung");  // the merged table is the whole sweep's, as one process writes it
  }
  report.set_config(config);
  report.set_threads(shard_report.value("threads", 1));
  for (const auto& in : shard_report.value("inputs", Json::array()))
    report.add_input_hashed(in.value("path", ""), in.value("sha256", ""),
                            in.contains("rows") && in["rows"].is_number_integer()
                                ? std::optional<std::int64_t>(in["rows"].get<std::int64_t>())
                                : std::nullopt);
}

}  // namespace wavedir::experiment
