#pragma once
// A small JSON Schema (draft 2020-12) validator for the report schemas in docs/schemas/, so
// the tests check every report against its schema without the network or Python. It knows the
// keywords those schemas use: type, enum, const, properties, required, additionalProperties,
// items, minItems, minimum, maximum, allOf, anyOf, oneOf, $ref ("#/$defs/x" and
// "file.schema.json[#/$defs/x]" relative to the schema's folder); others are ignored.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::test {

// Every violation as "<instance pointer>: <what>", empty when `instance` is valid.
// `schema_dir` is where "$ref": "envelope.schema.json" is looked up.
std::vector<std::string> validate_json(const nlohmann::json& instance, const nlohmann::json& schema,
                                       const std::string& schema_dir);

// docs/schemas/<command>.schema.json of the source tree.
std::string report_schema_dir();
// Validates a report against the schema of its `command`; a report of an unknown command (no
// schema file) is one violation.
std::vector<std::string> validate_report(const nlohmann::json& report);

}  // namespace wavedir::test
