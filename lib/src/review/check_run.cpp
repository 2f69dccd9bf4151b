#include "wavedir/review/check_run.hpp"

#include <algorithm>
#include <filesystem>

#include "wavedir/core/error.hpp"
#include "wavedir/core/json_text.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/core/text_file.hpp"
#include "wavedir/io/atomic_file.hpp"

namespace wavedir::review {

using Json = nlohmann::json;

Json read_report(const std::string& path) {
  Json doc;
  try {
    doc = parse_json_text(read_text_file(path, kReportTextMaxBytes, "report", TextFileRole::Data), path);
  } catch (const JsonTextError& e) {
    throw DataError(e.what());  // a damaged report is bad data (exit 1), not a usage error
  }
  if (!doc.is_object() || !doc.contains("command") || !doc.contains("schema_version"))
    throw DataError(path + ": not a wavedir report (no \"command\" and \"schema_version\")");
  return doc;
}

std::string CheckRun::summary() const {
  // The shallowest locations first: /metrics/angular_score_deg before a sector's.
  std::vector<const Finding*> bad;
  std::size_t improvements = 0;
  for (const auto& f : comparison.findings) {
    if (is_regression(f.verdict)) bad.push_back(&f);
    else if (f.verdict == Verdict::Improved) ++improvements;
  }
  const auto depth = [](const Finding* f) { return std::count(f->pointer.begin(), f->pointer.end(), '/'); };
  std::stable_sort(bad.begin(), bad.end(), [&](const Finding* a, const Finding* b) { return depth(a) < depth(b); });
  const std::size_t regressions = bad.size();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < bad.size() && i < 5; ++i) names.push_back(bad[i]->pointer + " " + verdict_name(bad[i]->verdict));
  std::string text;
  if (regressions) {
    text = std::to_string(regressions) + " regression(s): ";
    for (std::size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
    if (regressions > names.size()) text += ", ...";
  } else if (improvements) {
    text = std::to_string(improvements) + " improvement(s) beyond tolerance (--strict): update the baseline";
    for (const auto& f : comparison.findings)
      if (f.verdict == Verdict::Improved) {
        text += " (first: " + f.pointer + ")";
        break;
      }
  }
  return text;
}

CheckRun run_check(const CheckOptions& o) {
  if (o.update && o.reason.empty()) throw ConfigError("--update needs --reason TEXT: why the baseline changes");
  if (!o.update && !o.reason.empty()) throw ConfigError("--reason is only for --update");
  const Tolerances tolerances = o.tolerances.empty() ? Tolerances() : Tolerances::load(o.tolerances);
  const Json current = read_report(o.new_report);
  const bool have_baseline = std::filesystem::exists(o.baseline);
  if (!have_baseline && !o.update) throw DataError(o.baseline + ": no such baseline (create it with --update --reason TEXT)");

  CheckRun run;
  run.report.set_config({{"check",
                          {{"tolerances", tolerances.to_json()},
                           {"strict", o.strict},
                           {"allow_config_change", o.allow_config_change},
                           {"update", o.update}}}});
  run.report.add_input(o.new_report);
  Json baseline;
  if (have_baseline) {
    baseline = read_report(o.baseline);
    run.report.add_input(o.baseline);
    run.envelope_differences = report_differences(baseline, current);
    if (!run.envelope_differences.empty() && !o.allow_config_change && !o.update) {
      std::string text = o.new_report + " and the baseline " + o.baseline + " are not comparable: ";
      for (std::size_t i = 0; i < run.envelope_differences.size(); ++i)
        text += (i ? "; " : "") + run.envelope_differences[i];
      throw ConfigError(text + " (pass --allow-config-change to compare them anyway)");
    }
    run.comparison = compare_reports(baseline, current, tolerances);
    run.compared = true;
  }
  if (!o.tolerances.empty()) run.report.add_input(o.tolerances);

  if (o.update) {
    Json updated = current;
    updated["baseline_update"] = {
        {"reason", o.reason},
        {"updated_at", io::utc_now_iso8601()},
        {"git_commit", current.value("wavedir_version", Json::object()).value("git_commit", Json())},
        {"previous_sha256", have_baseline ? Json(sha256_file_hex(o.baseline)) : Json()}};
    io::write_file_atomic(o.baseline, updated.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
    run.updated = true;
  }
  run.exit_code = run.compared && !o.update ? run.comparison.exit_code(o.strict) : 0;

  Json results = run.compared ? run.comparison.to_json(o.strict) : Json{{"verdict", "created"}, {"findings", Json::array()}};
  results["exit_code"] = run.exit_code;
  results["new"] = o.new_report;
  results["baseline"] = o.baseline;
  results["command"] = current["command"];
  results["envelope_differences"] = run.envelope_differences;
  results["updated"] = run.updated;
  if (o.update) results["reason"] = o.reason;
  run.report.results() = std::move(results);
  run.report.finish();
  if (!o.report.empty()) run.report.write(o.report);
  return run;
}

}  // namespace wavedir::review
