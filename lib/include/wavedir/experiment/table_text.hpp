#pragma once
// Cell text of the CSV and Markdown tables of compare and sweep, shared so both render alike.
#include <string>

#include <nlohmann/json.hpp>

namespace wavedir::experiment {

// The number with `decimals` decimals, "–" for a non-number.
std::string fixed_text(const nlohmann::json& v, int decimals);
// A rounded number with thousands separators: "12,345".
std::string grouped_text(double x);
// A CSV cell: empty for null, strings quoted when they hold a comma, a quote or a newline.
std::string csv_cell(const nlohmann::json& v);
// row[block][name][field], null when any level is missing.
nlohmann::json stat_field(const nlohmann::json& row, const char* block, const std::string& name, const char* field);

}  // namespace wavedir::experiment
