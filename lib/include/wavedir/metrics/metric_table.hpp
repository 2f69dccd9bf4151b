#pragma once
// The one table of the scalar metrics (docs/metrics.md): key, label, unit, decimals and which
// direction is better. Every list of metric keys (the evaluation's null reasons, compare's
// rows, CSV columns and Markdown tables, eval's baseline summaries) is a view of this table,
// so a new metric is added in one place.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::metrics {

// How widely a metric is shown: each level includes the ones before it.
enum class MetricLevel {
  Headline,  // the Markdown tables' columns (the paper's Table III)
  Summary,   // + CSV columns and the training-free baselines' summaries in eval reports
  Seeds,     // + aggregated as mean and std over seeds in comparison rows
  Detail     // + the rest of a metric block (absolute-direction statistics)
};

struct MetricInfo {
  std::string key;    // the JSON key in a metric block: "angular_score_deg"
  std::string label;  // "Angular score"
  std::string unit;   // "°", "%", "" (a fraction)
  int decimals = 2;   // in Markdown tables
  // true: lower is better (an error); false: higher is better; nullopt: neither (a
  // description such as the circular mean direction), so a regression check ignores it.
  std::optional<bool> lower_is_better;
  MetricLevel level = MetricLevel::Detail;
  // true: a block has it only when the predictions carry a concentration (EvalSamples::kappa,
  // a von_mises model); otherwise the key is absent, not null.
  bool needs_concentration = false;
};

// Every scalar metric of a metric block, in the order tables show them.
const std::vector<MetricInfo>& metric_table();
// The metrics shown at `level` (that level and the wider ones before it), in table order.
std::vector<MetricInfo> metrics_at(MetricLevel level);
// The summary-level keys of an evaluation's `metrics` (null where absent): the rows of the
// training-free baselines, an ensemble's members and the fused estimate.
nlohmann::json summary_metrics(const nlohmann::json& metrics);
// The entry of `key`; ConfigError naming the key (with "did you mean") when there is none.
const MetricInfo& metric_info(const std::string& key);

// "Angular score (°)", "MAPE (%)", "Floored fraction".
std::string column_title(const MetricInfo& m);
// The value with the metric's decimals ("11.19"), "–" for a non-number.
std::string format_value(const MetricInfo& m, const nlohmann::json& value);
// A {"mean", "std"} statistic as "mean ± std" (std left off when null), "–" without a mean.
std::string format_mean_std(const MetricInfo& m, const nlohmann::json& stat);

// The table itself: JSON (an array of objects with the fields above), CSV and Markdown.
nlohmann::json metric_table_json();
std::string metric_table_csv();
std::string metric_table_markdown();

}  // namespace wavedir::metrics
