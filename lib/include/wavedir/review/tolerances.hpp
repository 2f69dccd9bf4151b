#pragma once
// How far a number of a report may move before `wavedir check` calls it a change
// (docs/regression.md): per kind of quantity a documented default, and rules from a tolerances
// file that match report locations by JSON pointer or glob.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::review {

// What a compared number is; decides its default tolerance and whether it has a direction.
enum class QuantityKind {
  Metric,  // a score of the metrics table with a better direction (angular score, MAPE, MAE, ...)
  Loss,    // a training loss (`*_loss`): lower is better
  Count,   // integers in both reports (rows, drops, windows, samples, parameters): exact by default
  Value    // any other number (durations of data, statistics): no direction, any change beyond
           // the tolerance is a change
};
const char* kind_name(QuantityKind kind);

// |new - baseline| <= abs + rel * |baseline| is within tolerance.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  std::string source;  // "default metric" or the rule's pattern, so a finding says where it came from
  double allowed(double baseline) const;
};

struct ToleranceRule {
  std::string pattern;  // "/metrics/angular_score_deg", "/results/table/*/metrics/*/mean", "mape_pct"
  Tolerance tolerance;
  bool ignore = false;  // the location is not compared at all
  std::string why;      // the reason the rule exists (shown in the findings)
};

// The defaults: metrics 0.05 absolute + 2 % relative (errors in degrees or percent); losses
// 1e-4 + 2 %; counts exact; other values 1e-9 + 1e-9 relative (the same build gives the same
// bits; anything more is a change).
class Tolerances {
 public:
  Tolerances();

  // From a tolerances file's JSON: {"description", "defaults": {"metric"|"loss"|"count"|"value":
  // {"abs", "rel"}}, "rules": {"<pattern>": {"abs", "rel", "ignore", "why"}}}. ConfigError naming
  // `source` and the JSON pointer of the bad key ("did you mean" for a misspelt one).
  static Tolerances parse(const nlohmann::json& doc, const std::string& source);
  // parse() of a file; DataError when it cannot be read or is not JSON.
  static Tolerances load(const std::string& path);

  // The tolerance of the number at `pointer`: the most specific rule that matches (a pattern
  // without wildcards before one with; then the longest pattern), else the kind's default.
  // nullopt: a rule says to ignore the location.
  std::optional<Tolerance> lookup(const std::string& pointer, QuantityKind kind) const;

  const Tolerance& default_for(QuantityKind kind) const;
  const std::vector<ToleranceRule>& rules() const { return rules_; }
  // The resolved tolerances (defaults and rules), as recorded in check's report.
  nlohmann::json to_json() const;

 private:
  Tolerance defaults_[4];
  std::vector<ToleranceRule> rules_;
};

// Does `pattern` match the report location `pointer` ("/results/table/lstm/metrics/mae_deg")?
// `*` matches within one segment, `**` across segments; a pattern that does not start with '/'
// matches the end of the pointer on a segment boundary ("mae_deg" matches ".../mae_deg").
bool pointer_matches(const std::string& pattern, const std::string& pointer);

}  // namespace wavedir::review
