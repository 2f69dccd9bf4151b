#include "wavedir/data/clean_columns.hpp"

#include "wavedir/data/schema.hpp"

namespace wavedir::data {

CleanColumns resolve_clean_columns(const std::vector<std::string>& columns, const CleanConfig& config) {
  CleanColumns out;
  const char* quat[] = {"w_quat", "x_quat", "y_quat", "z_quat"};
  out.has_quat = true;
  for (int j = 0; j < 4; ++j) {
    out.quat[j] = column_index(columns, quat[j]);
    out.has_quat = out.has_quat && out.quat[j] >= 0;
  }
  for (const auto& [name, range] : config.bounds) {
    const int c = column_index(columns, name);
    if (c >= 0) out.bounds.push_back({c, range.first, range.second});
  }
  for (const auto& name : config.spike.channels) {
    const int c = column_index(columns, name);
    if (c >= 0) out.spike.push_back(c);
    else out.spike_missing.push_back(name);
  }
  return out;
}

}  // namespace wavedir::data
