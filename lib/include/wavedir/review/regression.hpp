#pragma once
// The comparison of a new report with a baseline report of the same kind (docs/regression.md):
// every number under `metrics`, `counts` and `results` is matched by its location and judged
// against its tolerance, with the direction of each metric from metrics/metric_table.hpp. Rows of tables
// (compare's and sweep's `results.table`, eval's sectors, segment's transects, ...) are matched
// by what identifies them (key, params, seed, sector, id), not by their position.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/review/tolerances.hpp"

namespace wavedir::review {

enum class Verdict {
  Ok,        // within tolerance
  Worse,     // a metric or loss moved the bad way beyond its tolerance: a regression
  Improved,  // moved the good way beyond its tolerance: "improved, update the baseline"
  Changed,   // a count or a value without direction differs beyond its tolerance: a regression
  Missing,   // in the baseline, not in the new report (or null there): a regression
  Added      // in the new report only: a note
};
const char* verdict_name(Verdict v);
// Worse, Changed and Missing.
bool is_regression(Verdict v);

struct Finding {
  std::string pointer;  // location, rows by identity: "/results/table/lstm/metrics/mape_pct/mean"
  QuantityKind kind = QuantityKind::Value;
  nlohmann::json baseline, current;  // the values (null, a number, or a row's text for Added/Missing)
  Tolerance tolerance;
  Verdict verdict = Verdict::Ok;
  std::string note;  // the rule's reason, or what is missing
  // current - baseline, and that relative to |baseline|; null when either is not a number
  // (or the baseline is zero, for the relative change).
  nlohmann::json change() const;
  nlohmann::json relative_change() const;
  nlohmann::json to_json() const;
};

struct RegressionResult {
  std::vector<Finding> findings;  // every compared number, in report order
  std::size_t ignored = 0;        // numbers skipped by an "ignore" rule or for having no direction
  std::size_t count(Verdict v) const;
  bool has_regression() const;
  bool has_improvement() const;
  // 1 on a regression; with `strict`, also 1 on an improvement beyond tolerance; else 0.
  int exit_code(bool strict) const;
  // {verdict: "ok"|"regression"|"improved", counts {...}, findings [...]}.
  nlohmann::json to_json(bool strict) const;
  // The table for stderr: metric, baseline, new, change, tolerance, verdict. Every metric and
  // loss and every finding that is not ok get a row; equal counts and values are summed up in
  // the last line.
  std::string table() const;
};

// Compares the `metrics`, `counts` and `results` of two reports (timings, inputs, config,
// versions and per-epoch history are never compared; strings and booleans neither). The envelope (command,
// schema_version, config_sha256) is the caller's concern: report_differences().
RegressionResult compare_reports(const nlohmann::json& baseline, const nlohmann::json& current,
                                 const Tolerances& tolerances);

// What makes two reports incomparable without --allow-config-change: a different command,
// schema_version or config_sha256 (with the config keys that differ, as JSON pointers). Empty
// when they agree.
std::vector<std::string> report_differences(const nlohmann::json& baseline, const nlohmann::json& current);

}  // namespace wavedir::review
