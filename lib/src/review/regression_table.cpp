// The stderr table of `wavedir check`: one row per metric and loss and per finding that is not ok.
#include <algorithm>
#include <array>
#include <cstdio>

#include "wavedir/review/regression.hpp"

namespace wavedir::review {

namespace {

std::string number(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (!v.is_number()) return v.is_string() ? v.get<std::string>() : v.dump();
  if (v.is_number_integer()) return v.dump();
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
  return buf;
}

std::string change_text(const Finding& f) {
  const auto c = f.change();
  if (!c.is_number()) return "";
  char buf[64];
  const auto r = f.relative_change();
  if (r.is_number())
    std::snprintf(buf, sizeof buf, "%+.4g (%+.2f %%)", c.get<double>(), 100.0 * r.get<double>());
  else
    std::snprintf(buf, sizeof buf, "%+.4g", c.get<double>());
  return buf;
}

std::string tolerance_text(const Finding& f) {
  if (f.verdict == Verdict::Added || (f.verdict == Verdict::Missing && !f.baseline.is_number())) return "";
  if (f.tolerance.abs == 0.0 && f.tolerance.rel == 0.0) return "exact";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g + %.3g %%", f.tolerance.abs, 100.0 * f.tolerance.rel);
  return buf;
}

std::string verdict_text(const Finding& f) {
  switch (f.verdict) {
    case Verdict::Ok: return "ok";
    case Verdict::Worse: return "REGRESSION (worse)";
    case Verdict::Improved: return "improved, update the baseline";
    case Verdict::Changed: return "REGRESSION (changed)";
    case Verdict::Missing: return "REGRESSION (missing)";
    case Verdict::Added: return "note (new)";
  }
  return "?";
}

}  // namespace

std::string RegressionResult::table() const {
  std::vector<std::array<std::string, 6>> rows = {{"metric", "baseline", "new", "change", "tolerance", "verdict"}};
  std::size_t quiet = 0;
  for (const auto& f : findings) {
    const bool scored = f.kind == QuantityKind::Metric || f.kind == QuantityKind::Loss;
    if (f.verdict == Verdict::Ok && !scored) {
      ++quiet;
      continue;
    }
    rows.push_back({f.pointer, number(f.baseline), number(f.current), change_text(f), tolerance_text(f), verdict_text(f)});
  }
  std::array<std::size_t, 6> width{};
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      line += r[i];
      if (i + 1 < r.size()) line += std::string(width[i] - r[i].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%zu numbers compared: %zu ok (%zu equal counts and values not listed), %zu worse, %zu improved, %zu "
                "changed, %zu missing, %zu new; %zu without direction or ignored\n",
                findings.size(), count(Verdict::Ok), quiet, count(Verdict::Worse), count(Verdict::Improved),
                count(Verdict::Changed), count(Verdict::Missing), count(Verdict::Added), ignored);
  return out + buf;
}

}  // namespace wavedir::review
