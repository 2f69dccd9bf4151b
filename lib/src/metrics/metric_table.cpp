#include "wavedir/metrics/metric_table.hpp"

#include <cstdio>

#include "wavedir/core/error.hpp"
#include "wavedir/core/suggest.hpp"

namespace wavedir::metrics {

const std::vector<MetricInfo>& metric_table() {
  static const std::vector<MetricInfo> table = {
      {"mape_pct", "MAPE", "%", 2, true, MetricLevel::Headline},
      {"angular_score_deg", "Angular score", "°", 2, true, MetricLevel::Headline},
      {"mae_deg", "MAE", "°", 2, true, MetricLevel::Headline},
      {"median_abs_err_deg", "Median absolute error", "°", 2, true, MetricLevel::Summary},
      // A property of the test targets and the floor, not of the model: no better direction.
      {"mape_floored_fraction", "MAPE floored fraction", "", 4, std::nullopt, MetricLevel::Seeds},
      {"circ_mean_dir_deg", "Circular mean direction", "°", 1, std::nullopt, MetricLevel::Detail},
      {"circ_std_deg", "Circular standard deviation", "°", 2, true, MetricLevel::Detail},
      // Signed: its size, not its sign, is the quality; a check compares the absolute value.
      {"mean_dir_error_deg", "Mean direction error", "°", 2, std::nullopt, MetricLevel::Detail},
      // The share of windows whose true direction lies in the central 68 % / 95 % von Mises
      // interval of the prediction: calibrated at 68 and 95, so neither direction is better.
      {"coverage_68_pct", "68 % interval coverage", "%", 1, std::nullopt, MetricLevel::Detail, true},
      {"coverage_95_pct", "95 % interval coverage", "%", 1, std::nullopt, MetricLevel::Detail, true},
  };
  return table;
}

std::vector<MetricInfo> metrics_at(MetricLevel level) {
  std::vector<MetricInfo> out;
  for (const auto& m : metric_table())
    if (static_cast<int>(m.level) <= static_cast<int>(level)) out.push_back(m);
  return out;
}

const MetricInfo& metric_info(const std::string& key) {
  std::vector<std::string> keys;
  for (const auto& m : metric_table()) {
    if (m.key == key) return m;
    keys.push_back(m.key);
  }
  const std::string near = closest_name(key, keys);
  throw ConfigError("unknown metric '" + key + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::string column_title(const MetricInfo& m) { return m.unit.empty() ? m.label : m.label + " (" + m.unit + ")"; }

std::string format_value(const MetricInfo& m, const nlohmann::json& value) {
  if (!value.is_number()) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", m.decimals, value.get<double>());
  return buf;
}

std::string format_mean_std(const MetricInfo& m, const nlohmann::json& stat) {
  if (!stat.is_object() || !stat.value("mean", nlohmann::json()).is_number()) return "–";
  std::string s = format_value(m, stat["mean"]);
  if (stat.value("std", nlohmann::json()).is_number()) s += " ± " + format_value(m, stat["std"]);
  return s;
}

namespace {

const char* level_name(MetricLevel level) {
  switch (level) {
    case MetricLevel::Headline: return "headline";
    case MetricLevel::Summary: return "summary";
    case MetricLevel::Seeds: return "seeds";
    case MetricLevel::Detail: return "detail";
  }
  return "?";
}

std::string better_text(const MetricInfo& m) {
  if (!m.lower_is_better) return "";
  return *m.lower_is_better ? "true" : "false";
}

}  // namespace

nlohmann::json metric_table_json() {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : metric_table())
    out.push_back({{"key", m.key},
                   {"label", m.label},
                   {"unit", m.unit},
                   {"decimals", m.decimals},
                   {"lower_is_better", m.lower_is_better ? nlohmann::json(*m.lower_is_better) : nlohmann::json()},
                   {"level", level_name(m.level)}});
  return out;
}

std::string metric_table_csv() {
  // No label or unit holds a comma or a quote, so no cell needs quoting.
  std::string out = "key,label,unit,decimals,lower_is_better,level\n";
  for (const auto& m : metric_table())
    out += m.key + "," + m.label + "," + m.unit + "," + std::to_string(m.decimals) + "," + better_text(m) + "," +
           level_name(m.level) + "\n";
  return out;
}

std::string metric_table_markdown() {
  std::string out = "| key | label | unit | decimals | lower is better | shown |\n|---|---|---|---:|---|---|\n";
  for (const auto& m : metric_table())
    out += "| `" + m.key + "` | " + m.label + " | " + (m.unit.empty() ? "–" : m.unit) + " | " + std::to_string(m.decimals) +
           " | " + (m.lower_is_better ? (*m.lower_is_better ? "yes" : "no") : "–") + " | " + level_name(m.level) + " |\n";
  return out;
}

nlohmann::json summary_metrics(const nlohmann::json& metrics) {
  nlohmann::json j;
  for (const auto& m : metrics_at(MetricLevel::Summary)) j[m.key] = metrics.value(m.key, nlohmann::json());
  return j;
}

}  // namespace wavedir::metrics
