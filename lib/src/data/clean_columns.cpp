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

std::vector<unsigned char> columns_read(const std::vector<std::string>& columns, const CleanColumns& resolved) {
  std::vector<unsigned char> read(columns.size(), 0);
  const auto mark = [&read](int c) {
    if (c >= 0) read[static_cast<std::size_t>(c)] = 1;
  };
  for (const char* name : {"time", "roll", "pitch", "yaw", "north_vel", "east_vel", "disp_up", "disp_north", "disp_east"})
    mark(column_index(columns, name));
  for (int c : resolved.quat) mark(c);
  for (const auto& bound : resolved.bounds) mark(bound.col);
  for (int c : resolved.spike) mark(c);
  return read;
}

}  // namespace wavedir::data
