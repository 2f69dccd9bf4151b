#pragma once
// Cell text of the CSV and Markdown tables of compare and sweep, shared so both render alike.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::experiment {

// The number with `decimals` decimals, "–" for a non-number.
std::string fixed_text(const nlohmann::json& v, int decimals);
// A rounded number with thousands separators: "12,345".
std::string grouped_text(double x);
// A CSV cell: empty for null, strings quoted when they hold a comma, a quote or a newline.
std::string csv_cell(const nlohmann::json& v);
// The cells as one CSV line (csv_cell each), with its newline.
std::string csv_line(const std::vector<nlohmann::json>& cells);

}  // namespace wavedir::experiment
