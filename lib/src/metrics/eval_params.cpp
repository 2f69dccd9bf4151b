#include "wavedir/metrics/eval_params.hpp"

#include <cmath>
#include <string>

#include "wavedir/core/error.hpp"

namespace wavedir::metrics {
namespace {

std::optional<std::string> strictly_positive(const params::Json& v) {
  if (v.is_number() && v.get<double>() <= 0.0) return "must be greater than 0, got " + v.dump();
  return std::nullopt;
}

params::Section make_section() {
  params::Section s;
  s.name = "eval";
  s.help = "Scoring of predictions against the true relative direction (docs/metrics.md)";

  params::Param floor;
  floor.name = "mape_floor";
  floor.type = params::Type::Number;
  floor.default_value = 0.05;
  floor.check = strictly_positive;
  floor.help = "MAPE denominator floor: each term is |pred - true| / max(|true|, mape_floor); > 0";
  s.params.push_back(floor);

  params::Param smooth;
  smooth.name = "smooth_s";
  smooth.type = params::Type::Number;
  smooth.default_value = 16.0;
  smooth.min = 0.0;
  smooth.max = 3600.0;  // an hour: longer than any transect, so a larger value is a typo
  smooth.help = "Trailing circular moving average of the absolute estimate, seconds (the paper's ~16 s); 0 = off";
  s.params.push_back(smooth);

  params::Param ref;
  ref.name = "reference_dir_deg";
  ref.type = params::Type::Number;
  ref.default_value = nullptr;  // optional
  ref.min = 0.0;
  ref.max = 360.0;
  ref.max_exclusive = true;
  ref.help = "Reference wave direction (from, clockwise from north) for mean_dir_error_deg; [0, 360); none = no error";
  s.params.push_back(ref);

  params::Param gap;
  gap.name = "max_gap_s";
  gap.type = params::Type::Number;
  gap.default_value = nullptr;  // optional
  gap.check = strictly_positive;
  gap.help = "A time step above this restarts the moving average; none = 1.5 x the median time step";
  s.params.push_back(gap);
  return s;
}

std::optional<double> optional_number(const nlohmann::json& section, const char* key) {
  const auto& v = params::at(section, key);
  if (v.is_null()) return std::nullopt;
  return v.get<double>();
}

}  // namespace

const params::Section& eval_section() {
  static const params::Section section = make_section();
  return section;
}

EvalConfig eval_config_from_json(const nlohmann::json& section) {
  const auto problems = params::validate({&eval_section()}, nlohmann::json{{"eval", section}}, "eval config");
  if (!problems.empty()) {
    std::string message;
    for (const auto& p : problems) message += (message.empty() ? "" : "\n") + p.source + ": " + p.pointer + ": " + p.message;
    throw ConfigError(message);
  }
  const auto full = params::with_defaults(eval_section(), section);
  EvalConfig c;
  c.mape_floor = params::at(full, "mape_floor").get<double>();
  c.smooth_s = params::at(full, "smooth_s").get<double>();
  c.reference_dir_deg = optional_number(full, "reference_dir_deg");
  c.max_gap_s = optional_number(full, "max_gap_s");
  return c;
}

void validate(const EvalConfig& c) {
  auto fail = [](const std::string& what) { throw ConfigError("eval config: " + what); };
  if (!(c.mape_floor > 0.0) || !std::isfinite(c.mape_floor)) fail("mape_floor must be a finite number > 0");
  if (!(c.smooth_s >= 0.0) || !std::isfinite(c.smooth_s)) fail("smooth_s must be a finite number >= 0");
  if (c.reference_dir_deg && !(*c.reference_dir_deg >= 0.0 && *c.reference_dir_deg < 360.0)) {
    fail("reference_dir_deg must be in [0, 360)");
  }
  if (c.max_gap_s && !(*c.max_gap_s > 0.0 && std::isfinite(*c.max_gap_s))) fail("max_gap_s must be a finite number > 0");
}

}  // namespace wavedir::metrics
