#include "wavedir/review/regression.hpp"

#include <cmath>
#include <map>

#include "wavedir/metrics/metric_table.hpp"

namespace wavedir::review {

using Json = nlohmann::json;

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Ok: return "ok";
    case Verdict::Worse: return "worse";
    case Verdict::Improved: return "improved";
    case Verdict::Changed: return "changed";
    case Verdict::Missing: return "missing";
    case Verdict::Added: return "new";
  }
  return "?";
}

bool is_regression(Verdict v) { return v == Verdict::Worse || v == Verdict::Changed || v == Verdict::Missing; }

Json Finding::change() const {
  if (!baseline.is_number() || !current.is_number()) return nullptr;
  return current.get<double>() - baseline.get<double>();
}

Json Finding::relative_change() const {
  if (!baseline.is_number() || !current.is_number() || baseline.get<double>() == 0.0) return nullptr;
  return (current.get<double>() - baseline.get<double>()) / std::fabs(baseline.get<double>());
}

Json Finding::to_json() const {
  Json out = {{"pointer", pointer},
              {"kind", kind_name(kind)},
              {"baseline", baseline},
              {"new", current},
              {"change", change()},
              {"relative_change", relative_change()},
              {"tolerance", {{"abs", tolerance.abs}, {"rel", tolerance.rel}, {"source", tolerance.source}}},
              {"verdict", verdict_name(verdict)}};
  if (!note.empty()) out["note"] = note;
  return out;
}

std::size_t RegressionResult::count(Verdict v) const {
  std::size_t n = 0;
  for (const auto& f : findings) n += f.verdict == v;
  return n;
}

bool RegressionResult::has_regression() const {
  for (const auto& f : findings)
    if (is_regression(f.verdict)) return true;
  return false;
}

bool RegressionResult::has_improvement() const { return count(Verdict::Improved) > 0; }

int RegressionResult::exit_code(bool strict) const {
  if (has_regression()) return 1;
  return strict && has_improvement() ? 1 : 0;
}

Json RegressionResult::to_json(bool strict) const {
  Json counts = {{"compared", findings.size()}, {"ignored", ignored}};
  for (Verdict v : {Verdict::Ok, Verdict::Worse, Verdict::Improved, Verdict::Changed, Verdict::Missing, Verdict::Added})
    counts[verdict_name(v)] = count(v);
  Json list = Json::array();
  for (const auto& f : findings) list.push_back(f.to_json());
  const char* verdict = has_regression() ? "regression" : has_improvement() ? "improved" : "ok";
  return {{"verdict", verdict}, {"strict", strict}, {"exit_code", exit_code(strict)}, {"counts", counts},
          {"findings", list}};
}

namespace {

std::string escape_token(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string scalar_text(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// "lr=0.001,model.hidden=20" for a sweep row's params (nested keys flattened with dots).
void flatten_params(const Json& params, const std::string& prefix, std::string& out) {
  for (const auto& [k, v] : params.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object()) {
      flatten_params(v, key, out);
    } else {
      if (!out.empty()) out += ",";
      out += key + "=" + scalar_text(v);
    }
  }
}

// What identifies a row of an array of objects, so rows match across reports whatever their order.
std::string row_identity(const Json& row) {
  std::string id;
  auto add = [&id](const std::string& part) { id += (id.empty() ? "" : " ") + part; };
  if (row.contains("key") && row["key"].is_string()) add(row["key"].get<std::string>());
  if (row.contains("model") && row["model"].is_string()) add(row["model"].get<std::string>());
  if (row.contains("params") && row["params"].is_object()) {
    std::string p;
    flatten_params(row["params"], "", p);
    add(p.empty() ? "params={}" : p);
  }
  for (const char* k : {"sector_deg", "id", "epoch", "file", "trial"})
    if (row.contains(k) && (row[k].is_number() || row[k].is_string())) add(std::string(k) + "=" + scalar_text(row[k]));
  if (row.contains("seed") && row["seed"].is_number()) add("seed=" + row["seed"].dump());
  return id;
}

bool holds_numbers(const Json& v) {
  if (v.is_number()) return true;
  if (v.is_structured())
    for (const auto& item : v)
      if (holds_numbers(item)) return true;
  return false;
}

// Keys never compared: work done, not results (docs/regression.md).
bool skipped_key(const std::string& key) { return key == "timings" || key == "history" || key == "trials"; }

// A {mean, std, values} statistic over seeds: its mean is what is compared.
bool is_statistic(const Json& v) { return v.is_object() && v.contains("mean") && (v.contains("std") || v.contains("values")); }

const metrics::MetricInfo* find_metric(const std::string& key) {
  for (const auto& m : metrics::metric_table())
    if (m.key == key) return &m;
  return nullptr;
}

class Walker {
 public:
  Walker(const Tolerances& tolerances, RegressionResult& result) : tol_(tolerances), out_(result) {}

  void walk(const std::string& ptr, const std::string& key, const std::string& parent, const Json& b, const Json& n) {
    if (b.is_object() && n.is_object()) {
      if (is_statistic(b) || is_statistic(n)) {
        walk(ptr + "/mean", "mean", key, b.value("mean", Json()), n.value("mean", Json()));
        return;
      }
      for (const auto& [k, bv] : b.items()) {
        if (skipped_key(k)) continue;
        const std::string p = ptr + "/" + escape_token(k);
        if (n.contains(k)) walk(p, k, key, bv, n[k]);
        else if (holds_numbers(bv)) presence(p, bv, Json(), Verdict::Missing, "not in the new report");
      }
      for (const auto& [k, nv] : n.items())
        if (!skipped_key(k) && !b.contains(k) && holds_numbers(nv))
          presence(ptr + "/" + escape_token(k), Json(), nv, Verdict::Added, "not in the baseline");
      return;
    }
    if (b.is_array() && n.is_array()) {
      walk_array(ptr, key, parent, b, n);
      return;
    }
    if (b.is_structured() != n.is_structured() || (b.is_structured() && b.type() != n.type())) {
      // An object or array on one side only (the other null, a number or the other shape).
      if (holds_numbers(b)) presence(ptr, b, n.is_structured() ? Json() : n, Verdict::Missing, "not in the new report in this shape");
      else if (holds_numbers(n)) presence(ptr, b.is_structured() ? Json() : b, n, Verdict::Added, "not in the baseline in this shape");
      return;
    }
    leaf(ptr, key, parent, b, n);
  }

 private:
  void presence(const std::string& ptr, const Json& b, const Json& n, Verdict v, const std::string& note) {
    Finding f;
    f.pointer = ptr;
    f.kind = QuantityKind::Value;
    f.baseline = b.is_number() || b.is_null() ? b : Json("(" + std::string(b.is_array() ? "array" : "object") + ")");
    f.current = n.is_number() || n.is_null() ? n : Json("(" + std::string(n.is_array() ? "array" : "object") + ")");
    f.verdict = v;
    f.note = note;
    out_.findings.push_back(std::move(f));
  }

  void walk_array(const std::string& ptr, const std::string& key, const std::string& parent, const Json& b,
                  const Json& n) {
    bool objects = !b.empty() || !n.empty();
    for (const auto& v : b) objects = objects && v.is_object();
    for (const auto& v : n) objects = objects && v.is_object();
    if (!objects) {
      // A list of numbers (trajectory indices, per-seed values): by position, and its length.
      if (!holds_numbers(b) && !holds_numbers(n)) return;
      if (b.size() != n.size()) {
        Finding f;
        f.pointer = ptr + "/length";
        f.kind = QuantityKind::Count;
        f.baseline = b.size();
        f.current = n.size();
        f.tolerance = tol_.default_for(QuantityKind::Count);
        f.verdict = Verdict::Changed;
        out_.findings.push_back(std::move(f));
      }
      for (std::size_t i = 0; i < std::min(b.size(), n.size()); ++i)
        walk(ptr + "/" + std::to_string(i), key, parent, b[i], n[i]);
      return;
    }
    auto index = [](const Json& rows) {
      std::vector<std::pair<std::string, const Json*>> out;
      std::map<std::string, int> seen;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        std::string id = row_identity(rows[i]);
        if (id.empty()) id = "#" + std::to_string(i);
        const int k = seen[id]++;
        if (k > 0) id += " #" + std::to_string(k + 1);
        out.emplace_back(id, &rows[i]);
      }
      return out;
    };
    const auto brows = index(b), nrows = index(n);
    for (const auto& [id, row] : brows) {
      const Json* match = nullptr;
      for (const auto& [nid, nrow] : nrows)
        if (nid == id) match = nrow;
      const std::string p = ptr + "/" + escape_token(id);
      if (match) walk(p, key, parent, *row, *match);
      else presence(p, Json("row"), Json(), Verdict::Missing, "row missing from the new report");
    }
    for (const auto& [id, row] : nrows) {
      bool known = false;
      for (const auto& [bid, brow] : brows) known = known || bid == id;
      if (!known) presence(ptr + "/" + escape_token(id), Json(), Json("row"), Verdict::Added, "row not in the baseline");
    }
  }

  void leaf(const std::string& ptr, const std::string& key, const std::string& parent, const Json& b, const Json& n) {
    if (!b.is_number() && !n.is_number()) return;  // strings, booleans, null on both sides
    // Which quantity: a metric of the table (or a statistic's mean of one), a loss, a count.
    const metrics::MetricInfo* metric = find_metric(key);
    if (!metric && key == "mean") metric = find_metric(parent);
    QuantityKind kind = QuantityKind::Value;
    bool lower_is_better = true;
    if (metric) {
      if (!metric->lower_is_better) {  // a description (circular mean, floored fraction): no direction
        ++out_.ignored;
        return;
      }
      kind = QuantityKind::Metric;
      lower_is_better = *metric->lower_is_better;
    } else if (key.size() > 5 && key.compare(key.size() - 5, 5, "_loss") == 0) {
      kind = QuantityKind::Loss;
    } else if (b.is_number_integer() && n.is_number_integer()) {
      kind = QuantityKind::Count;
    }
    const auto tolerance = tol_.lookup(ptr, kind);
    if (!tolerance) {
      ++out_.ignored;
      return;
    }
    Finding f;
    f.pointer = ptr;
    f.kind = kind;
    f.baseline = b.is_number() || b.is_null() ? b : Json(b.dump());
    f.current = n.is_number() || n.is_null() ? n : Json(n.dump());
    f.tolerance = *tolerance;
    for (const auto& r : tol_.rules())
      if (r.pattern == tolerance->source) f.note = r.why;
    if (!b.is_number()) {
      f.verdict = Verdict::Added;
      f.note = "no number in the baseline";
    } else if (!n.is_number()) {
      f.verdict = Verdict::Missing;
      f.note = "no number in the new report";
    } else {
      const double bv = b.get<double>(), nv = n.get<double>();
      const double diff = nv - bv;
      if (std::fabs(diff) <= tolerance->allowed(bv)) {
        f.verdict = Verdict::Ok;
      } else if (kind == QuantityKind::Metric || kind == QuantityKind::Loss) {
        f.verdict = (diff > 0) == lower_is_better ? Verdict::Worse : Verdict::Improved;
      } else {
        f.verdict = Verdict::Changed;
      }
    }
    out_.findings.push_back(std::move(f));
  }

  const Tolerances& tol_;
  RegressionResult& out_;
};

// The config pointers where two configs differ (at most `limit`).
void config_differences(const Json& a, const Json& b, const std::string& ptr, std::vector<std::string>& out,
                        std::size_t limit) {
  if (out.size() >= limit) return;
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) out.push_back(ptr + "/" + escape_token(k) + " (only in the baseline)");
      else config_differences(v, b[k], ptr + "/" + escape_token(k), out, limit);
      if (out.size() >= limit) return;
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k) && out.size() < limit) out.push_back(ptr + "/" + escape_token(k) + " (only in the new report)");
    return;
  }
  if (a != b) out.push_back((ptr.empty() ? "/" : ptr) + " (" + a.dump() + " -> " + b.dump() + ")");
}

}  // namespace

RegressionResult compare_reports(const Json& baseline, const Json& current, const Tolerances& tolerances) {
  RegressionResult result;
  Walker walker(tolerances, result);
  for (const char* part : {"metrics", "counts", "results"}) {
    const Json b = baseline.is_object() ? baseline.value(part, Json()) : Json();
    const Json n = current.is_object() ? current.value(part, Json()) : Json();
    walker.walk(std::string("/") + part, part, "", b, n);
  }
  return result;
}

std::vector<std::string> report_differences(const Json& baseline, const Json& current) {
  std::vector<std::string> out;
  const auto field = [](const Json& r, const char* k) { return r.is_object() ? r.value(k, Json()) : Json(); };
  if (field(baseline, "command") != field(current, "command"))
    out.push_back("command: the baseline is a " + field(baseline, "command").dump() + " report, the new one " +
                  field(current, "command").dump());
  if (field(baseline, "schema_version") != field(current, "schema_version"))
    out.push_back("schema_version: baseline " + field(baseline, "schema_version").dump() + ", new " +
                  field(current, "schema_version").dump());
  if (field(baseline, "config_sha256") != field(current, "config_sha256")) {
    std::vector<std::string> keys;
    config_differences(field(baseline, "config"), field(current, "config"), "/config", keys, 5);
    std::string text = "config_sha256: the configs differ";
    if (!keys.empty()) {
      text += " at ";
      for (std::size_t i = 0; i < keys.size(); ++i) text += (i ? ", " : "") + keys[i];
    }
    out.push_back(text);
  }
  return out;
}

}  // namespace wavedir::review
