// compare.csv and compare.md: the table of `wavedir compare` rendered for spreadsheets and for
// reading, every metric column taken from the metric table.
#include <cmath>
#include <cstdio>

#include "wavedir/experiment/compare.hpp"
#include "wavedir/experiment/table_text.hpp"
#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::experiment {
namespace {

using Json = nlohmann::json;

Json parameters(const Json& row) {
  return row.contains("model") && row["model"].is_object() ? row["model"].value("parameters", Json()) : Json();
}

std::string hyper_text(const Json& row) {
  std::string s;
  if (row.contains("model") && row["model"].is_object())
    for (auto it = row["model"].begin(); it != row["model"].end(); ++it) {
      if (it.key() == "parameters") continue;  // its own column
      s += (s.empty() ? "" : ", ") + it.key() + " " + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
    }
  for (const char* k : {"lr", "epochs", "batch_size"})
    if (row.contains("overrides") && row["overrides"].contains(k))
      s += (s.empty() ? "" : ", ") + std::string(k) + " " + row["overrides"][k].dump();
  return s.empty() ? "–" : s;
}

}  // namespace

std::string compare_csv(const Json& table) {
  std::string out = "key,label,type,training_free,features,seeds,trials_ok" + statistics_csv_header() + "\n";
  for (const auto& row : table) {
    std::vector<Json> cells = {row["key"], row["label"], row["type"], row["training_free"], row["features"],
                               Json(row["seeds"].size()), row["trials_ok"]};
    append_statistics_cells(cells, row);
    out += csv_line(cells);
  }
  return out;
}

std::string compare_markdown(const Json& table, const Json& context) {
  const auto columns = metrics::metrics_at(metrics::MetricLevel::Headline);
  auto num = [](const Json& v) { return v.is_number() ? v.dump() : std::string("?"); };
  std::string seeds;
  for (const auto& s : context.value("seeds", Json::array())) seeds += (seeds.empty() ? "" : ", ") + s.dump();
  const Json split = context.value("split", Json());
  const Json shared = context.value("shared", Json::object());
  const Json windows = context.value("windows", Json::object());
  std::string out = "# Model comparison (`wavedir compare`)\n\n";
  out += "Windows `" + context.value("data", std::string("?")) + "`: features \"" + context.value("features", std::string("?")) +
         "\", split " + (split.is_object() ? split.value("method", std::string("?")) : std::string("?")) + ", n = " +
         num(context.value("n", Json())) + ", " + grouped_text(windows.value("train", 0.0)) + " training / " +
         grouped_text(windows.value("test", 0.0)) + " test windows. Shared: lr " + num(shared.value("lr", Json())) + ", " +
         num(shared.value("epochs", Json())) + " epochs, batch " + num(shared.value("batch_size", Json())) +
         " (a row's own values are listed with its hyperparameters). MAPE floor " + num(context.value("mape_floor", Json())) +
         ". Mean ± sample standard deviation over seeds " + seeds + "; training time and windows/s are means.\n\n";
  out += "| Model |";
  for (const auto& m : columns) out += " " + metrics::column_title(m) + " |";
  out += " Parameters | Training time (s) | Windows/s | Seeds | Features | Hyperparameters |\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---:|";
  out += "---:|---:|---:|---:|---|---|\n";
  for (const auto& row : table) {
    const bool free = row.value("training_free", false);
    std::string label = row.value("label", std::string("?"));
    if (free) label = "*" + label + (row["key"] == "heading_shortcut" ? "* †" : "*");
    std::string seeds_cell = free ? "–" : std::to_string(row.value("trials_ok", 0));
    if (!free && row.contains("failed") && row["failed"].is_array() && !row["failed"].empty())
      seeds_cell += " (" + std::to_string(row["failed"].size()) + " failed)";
    const Json wps = stat_field(row, "timings", "windows_per_s", "mean");
    const Json params = parameters(row);
    out += "| " + label + " |";
    for (const auto& m : columns)
      out += " " + metrics::format_mean_std(m, row.contains("metrics") ? row["metrics"].value(m.key, Json()) : Json()) + " |";
    out += " " + (free ? "–" : grouped_text(params.is_number() ? params.get<double>() : 0.0)) + " | " +
           (free ? "–" : fixed_text(stat_field(row, "timings", "train_s", "mean"), 1)) + " | " +
           (free || !wps.is_number() ? std::string("–") : grouped_text(wps.get<double>())) + " | " + seeds_cell + " | " +
           row.value("features", std::string("?")) + " | " + (free ? "–" : hyper_text(row)) + " |\n";
  }
  out +=
      "\nThe constant predictor gives every window the circular mean of the training relative direction: a model that does "
      "not beat it has learned nothing about the direction.\n\n"
      "† wrap(yaw - training mean wave direction). With a fixed wave direction, as in a pool, the heading alone gives the "
      "target. " +
      std::string(context.value("features_carry_heading", true)
                      ? "These features carry the heading (yaw, quaternion, magnetometer, north/east velocity, lat or lon): "
                        "this row is a ceiling a model can reach without learning anything about waves, not a bar to beat.\n"
                      : "These features do not carry the heading: a model cannot take this shortcut, so the row is out of "
                        "its reach, not a bar.\n");
  bool any_failed = false;
  for (const auto& row : table)
    if (row.contains("failed") && row["failed"].is_array())
      for (const auto& f : row["failed"]) {
        if (!any_failed) out += "\nFailed trials (not in the means):\n\n";
        any_failed = true;
        out += "- " + row.value("key", std::string("?")) + " seed " + f["seed"].dump() + ": " +
               (f["error"].is_string() ? f["error"].get<std::string>() : std::string("?")) + "\n";
      }
  return out;
}

}  // namespace wavedir::experiment
