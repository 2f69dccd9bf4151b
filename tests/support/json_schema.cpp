#include "json_schema.hpp"

#include <cmath>
#include <fstream>
#include <map>

namespace wavedir::test {
namespace {

using Json = nlohmann::json;

Json load(const std::string& path) {
  static std::map<std::string, Json> cache;
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("json_schema: cannot read " + path);
  Json doc = Json::parse(in);
  cache[path] = doc;
  return doc;
}

bool has_type(const Json& v, const std::string& type) {
  if (type == "null") return v.is_null();
  if (type == "boolean") return v.is_boolean();
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "number") return v.is_number();
  if (type == "integer")
    return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
  return false;
}

struct Validator {
  std::string dir;
  std::vector<std::string> errors;

  // `root` is the document `schema` belongs to (for "#/..." references).
  void check(const Json& v, const Json& schema, const Json& root, const std::string& at) {
    if (schema.is_boolean()) {
      if (!schema.get<bool>()) errors.push_back(at + ": not allowed here");
      return;
    }
    if (schema.contains("$ref")) {
      const std::string ref = schema["$ref"];
      const auto hash = ref.find('#');
      const std::string file = ref.substr(0, hash);
      const std::string frag = hash == std::string::npos ? "" : ref.substr(hash + 1);
      const Json doc = file.empty() ? root : load(dir + "/" + file);
      const Json target = frag.empty() ? doc : doc.at(Json::json_pointer(frag));
      check(v, target, doc, at);
    }
    if (schema.contains("type")) {
      const auto& t = schema["type"];
      bool ok = false;
      if (t.is_string()) ok = has_type(v, t);
      else
        for (const auto& one : t) ok = ok || has_type(v, one);
      if (!ok) {
        errors.push_back(at + ": expected type " + t.dump() + ", got " + v.dump().substr(0, 80));
        return;
      }
    }
    if (schema.contains("const") && v != schema["const"])
      errors.push_back(at + ": expected " + schema["const"].dump() + ", got " + v.dump().substr(0, 80));
    if (schema.contains("enum")) {
      bool ok = false;
      for (const auto& e : schema["enum"]) ok = ok || e == v;
      if (!ok) errors.push_back(at + ": " + v.dump().substr(0, 80) + " is not one of " + schema["enum"].dump());
    }
    if (v.is_number()) {
      if (schema.contains("minimum") && v.get<double>() < schema["minimum"].get<double>())
        errors.push_back(at + ": below the minimum " + schema["minimum"].dump());
      if (schema.contains("maximum") && v.get<double>() > schema["maximum"].get<double>())
        errors.push_back(at + ": above the maximum " + schema["maximum"].dump());
    }
    if (v.is_object()) {
      if (schema.contains("required"))
        for (const auto& k : schema["required"])
          if (!v.contains(k.get<std::string>())) errors.push_back(at + ": missing required key " + k.dump());
      const Json props = schema.value("properties", Json::object());
      for (const auto& [k, item] : v.items()) {
        const std::string p = at + "/" + k;
        if (props.contains(k)) check(item, props[k], root, p);
        else if (schema.contains("additionalProperties")) check(item, schema["additionalProperties"], root, p);
      }
    }
    if (v.is_array()) {
      if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>())
        errors.push_back(at + ": fewer than " + schema["minItems"].dump() + " items");
      if (schema.contains("items"))
        for (std::size_t i = 0; i < v.size(); ++i) check(v[i], schema["items"], root, at + "/" + std::to_string(i));
    }
    if (schema.contains("allOf"))
      for (const auto& s : schema["allOf"]) check(v, s, root, at);
    for (const char* kw : {"anyOf", "oneOf"}) {
      if (!schema.contains(kw)) continue;
      std::size_t passed = 0;
      std::vector<std::string> first;
      for (const auto& s : schema[kw]) {
        Validator sub{dir, {}};
        sub.check(v, s, root, at);
        if (sub.errors.empty()) ++passed;
        else if (first.empty()) first = sub.errors;
      }
      const bool ok = std::string(kw) == "anyOf" ? passed >= 1 : passed == 1;
      if (!ok)
        errors.push_back(at + ": matches " + std::to_string(passed) + " of the " + kw + " alternatives" +
                         (first.empty() ? "" : " (first: " + first.front() + ")"));
    }
  }
};

}  // namespace

std::vector<std::string> validate_json(const Json& instance, const Json& schema, const std::string& schema_dir) {
  Validator v{schema_dir, {}};
  v.check(instance, schema, schema, "");
  return v.errors;
}

std::string report_schema_dir() { return std::string(WAVEDIR_SOURCE_DIR) + "/docs/schemas"; }

std::vector<std::string> validate_report(const Json& report) {
  if (!report.is_object() || !report.contains("command") || !report["command"].is_string())
    return {"not a report: no \"command\""};
  const std::string path = report_schema_dir() + "/" + report["command"].get<std::string>() + ".schema.json";
  if (!std::ifstream(path)) return {"no schema for command " + report["command"].dump() + " (" + path + ")"};
  return validate_json(report, load(path), report_schema_dir());
}

}  // namespace wavedir::test
