#pragma once
// `wavedir check --new NEW --baseline OLD` as a library function (docs/regression.md): the two
// reports compared (regression.hpp) after their envelopes are found comparable, the findings as
// a report, and the deliberate update of a baseline.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/review/regression.hpp"
#include "wavedir/io/report.hpp"

namespace wavedir::review {

struct CheckOptions {
  std::string new_report, baseline, tolerances;  // tolerances: "" = the defaults
  std::string report;                            // also write the findings here ("" = not)
  bool strict = false;               // an improvement beyond tolerance exits 1 too
  bool allow_config_change = false;  // compare reports of another command, schema or config
  bool update = false;               // rewrite the baseline from the new report
  std::string reason;                // why (required with update), recorded in the baseline
};

struct CheckRun {
  io::Report report{"check"};  // results: verdict, counts, findings, envelope differences
  RegressionResult comparison;
  std::vector<std::string> envelope_differences;
  bool compared = false;  // false when an update created a baseline that did not exist
  bool updated = false;
  int exit_code = 0;  // 0 ok (and after an update), 1 regression (or improvement with strict)
  nlohmann::json to_report() const { return report.to_json(); }
  // One line naming what regressed (the first few pointers), for the error message.
  std::string summary() const;
};

// ConfigError (exit 2) before reading anything for --update without a reason; for reports that
// differ in command, schema_version or config_sha256 (naming the difference) unless
// allow_config_change or update. DataError (exit 1) for a file that cannot be read, is not JSON
// or is not a wavedir report (no command or schema_version). With `update`, the baseline is
// written atomically: the new report plus `baseline_update` {reason, updated_at, git_commit
// (the commit that produced the new report), previous_sha256 (null when there was none)}. The
// findings' report goes to options.report too when it is set (atomically).
CheckRun run_check(const CheckOptions& options);

// Reads a report file: DataError naming the path when it is not a JSON object with `command`
// and `schema_version`.
nlohmann::json read_report(const std::string& path);

}  // namespace wavedir::review
