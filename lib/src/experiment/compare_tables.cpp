// compare.csv and compare.md: the table of `wavedir compare` rendered for spreadsheets and for
// reading, every metric column taken from the metric table.
#include <functional>

#include "wavedir/experiment/compare.hpp"
#include "wavedir/experiment/table_text.hpp"
#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::experiment {
namespace {

using Json = nlohmann::json;

const CompareRowInfo& info(const TableRow& row) { return *row.compare; }

std::string hyper_text(const TableRow& row) {
  std::string s;
  if (row.model.is_object())
    for (auto it = row.model.begin(); it != row.model.end(); ++it) {
      if (it.key() == "parameters") continue;  // its own column
      s += (s.empty() ? "" : ", ") + it.key() + " " + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
    }
  for (const char* k : {"lr", "epochs", "batch_size"})
    if (!row.training_free() && info(row).overrides.contains(k))
      s += (s.empty() ? "" : ", ") + std::string(k) + " " + info(row).overrides[k].dump();
  return s.empty() ? "–" : s;
}

std::vector<Column> csv_columns() {
  std::vector<Column> columns = {
      csv_column("key", [](const TableRow& r) { return Json(info(r).key); }),
      csv_column("label", [](const TableRow& r) { return Json(info(r).label); }),
      csv_column("type", [](const TableRow& r) { return Json(info(r).type); }),
      csv_column("training_free", [](const TableRow& r) { return Json(info(r).training_free); }),
      csv_column("features", [](const TableRow& r) { return Json(info(r).features); }),
      csv_column("seeds", [](const TableRow& r) { return Json(r.seeds.size()); }),
      csv_column("trials_ok", [](const TableRow& r) { return Json(r.trials_ok); })};
  for (auto& c : statistics_csv_columns()) columns.push_back(std::move(c));
  return columns;
}

// Table III's columns: the model, the headline metrics, size, cost, seeds, features, hyperparameters.
std::vector<Column> markdown_columns() {
  std::vector<Column> columns = {markdown_column("Model", true, [](const TableRow& r) {
    if (!r.training_free()) return info(r).label;
    return "*" + info(r).label + (info(r).key == "heading_shortcut" ? "* †" : "*");
  })};
  for (const auto& m : metrics::metrics_at(metrics::MetricLevel::Headline)) columns.push_back(metric_markdown_column(m.key));
  for (auto& c : cost_markdown_columns()) columns.push_back(std::move(c));
  columns.push_back(markdown_column("Features", true, [](const TableRow& r) { return info(r).features; }));
  columns.push_back(markdown_column("Hyperparameters", true, [](const TableRow& r) {
    return r.training_free() ? std::string("–") : hyper_text(r);
  }));
  return columns;
}

}  // namespace

std::string compare_csv(const std::vector<TableRow>& rows) { return table_csv(csv_columns(), rows); }

std::string compare_markdown(const std::vector<TableRow>& rows, const Json& context) {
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
  out += table_markdown(markdown_columns(), rows);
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
  out += failed_trials_markdown(rows, [](const TableRow& r) { return info(r).key; });
  return out;
}

}  // namespace wavedir::experiment
