// sweep.csv and sweep.md: the table of `wavedir sweep`, the paper's Table II columns first.
#include <algorithm>

#include "wavedir/experiment/sweep.hpp"
#include "wavedir/experiment/table_text.hpp"
#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::experiment {
namespace {

using Json = nlohmann::json;

// Table II's column titles for its keys; another varied key is shown as it is.
std::string param_title(const std::string& key) {
  if (key == "window.n") return "Sequence size n";
  if (key == "train.model.hidden") return "Hidden";
  if (key == "train.model.layers") return "Layers";
  if (key == "train.lr") return "LR";
  return "`" + key + "`";
}

std::string value_text(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Table II's metrics first (MAPE, then the angular score), then the other headline metrics.
std::vector<metrics::MetricInfo> markdown_metrics() {
  auto all = metrics::metrics_at(metrics::MetricLevel::Headline);
  std::vector<metrics::MetricInfo> out;
  for (const char* k : {"mape_pct", "angular_score_deg"})
    for (const auto& m : all)
      if (m.key == k) out.push_back(m);
  for (const auto& m : all)
    if (m.key != "mape_pct" && m.key != "angular_score_deg") out.push_back(m);
  return out;
}

}  // namespace

std::string sweep_csv(const Json& table, const std::vector<std::string>& varied) {
  std::string out = "id";
  for (const auto& k : varied) out += "," + csv_cell(Json(k));
  out += ",seeds,trials_ok" + statistics_csv_header() + "\n";
  for (const auto& row : table) {
    std::vector<Json> cells = {row["id"]};
    for (const auto& k : varied) cells.push_back(row["params"].value(k, Json()));
    cells.push_back(Json(row["seeds"].size()));
    cells.push_back(row["trials_ok"]);
    append_statistics_cells(cells, row);
    out += csv_line(cells);
  }
  return out;
}

std::string sweep_markdown(const Json& table, const Json& results) {
  const auto varied = results.value("varied", Json::array()).get<std::vector<std::string>>();
  const auto columns = markdown_metrics();
  std::string seeds;
  for (const auto& s : results.value("seeds", Json::array())) seeds += (seeds.empty() ? "" : ", ") + s.dump();
  std::string out = "# Hyperparameter sweep (`wavedir sweep`)\n\n";
  out += std::to_string(table.size()) + " configurations (shard " + results.value("shard", std::string("1/1")) +
         "), mean ± sample standard deviation over seeds " + seeds + "; training time and windows/s are means.\n\n|";
  for (const auto& k : varied) out += " " + param_title(k) + " |";
  for (const auto& m : columns) out += " " + metrics::column_title(m) + " |";
  out += " Parameters | Training time (s) | Windows/s | Seeds |\n|";
  for (std::size_t i = 0; i < varied.size() + columns.size() + 4; ++i) out += i < varied.size() ? "---|" : "---:|";
  out += "\n";
  for (const auto& row : table) {
    out += "|";
    for (const auto& k : varied) out += " " + value_text(row["params"].value(k, Json())) + " |";
    for (const auto& m : columns)
      out += " " + metrics::format_mean_std(m, row.contains("metrics") ? row["metrics"].value(m.key, Json()) : Json()) + " |";
    const Json params = row["model"].value("parameters", Json());
    const Json wps = stat_field(row, "timings", "windows_per_s", "mean");
    std::string seeds_cell = std::to_string(row.value("trials_ok", 0));
    if (row.contains("failed") && row["failed"].is_array() && !row["failed"].empty())
      seeds_cell += " (" + std::to_string(row["failed"].size()) + " failed)";
    out += " " + (params.is_number() ? grouped_text(params.get<double>()) : std::string("–")) + " | " +
           fixed_text(stat_field(row, "timings", "train_s", "mean"), 1) + " | " +
           (wps.is_number() ? grouped_text(wps.get<double>()) : std::string("–")) + " | " + seeds_cell + " |\n";
  }
  const Json best = results.value("best", Json::object());
  if (!best.empty()) {
    out += "\nBest configuration per metric (by the mean over seeds):\n\n";
    for (const auto& m : columns)
      if (best.contains(m.key)) {
        std::string p;
        for (auto it = best[m.key]["params"].begin(); it != best[m.key]["params"].end(); ++it)
          p += (p.empty() ? "" : ", ") + it.key() + " = " + value_text(it.value());
        out += "- " + metrics::column_title(m) + ": " + metrics::format_value(m, best[m.key]["mean"]) + " (" + p + ")\n";
      }
  }
  bool any_failed = false;
  for (const auto& row : table)
    for (const auto& f : row.value("failed", Json::array())) {
      if (!any_failed) out += "\nFailed trials (not in the means):\n\n";
      any_failed = true;
      out += "- " + row.value("id", std::string("?")) + " seed " + f["seed"].dump() + ": " +
             (f["error"].is_string() ? f["error"].get<std::string>() : std::string("?")) + "\n";
    }
  return out;
}

}  // namespace wavedir::experiment
