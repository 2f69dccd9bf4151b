#pragma once
// Where clean's rules find their channels in a log's columns: resolved once, the same way, by
// batch clean (data/clean.cpp) and the stream's CausalCleaner (data/clean_causal.hpp).
#include <string>
#include <vector>

#include "wavedir/data/clean.hpp"

namespace wavedir::data {

struct ColumnBound {
  int col;
  double lo, hi;
};

struct CleanColumns {
  int quat[4] = {-1, -1, -1, -1};  // w, x, y, z
  bool has_quat = false;           // all four are columns of the log
  std::vector<ColumnBound> bounds;  // clean.bounds of the columns the log has
  std::vector<int> spike;           // clean.spike.channels the log has, in the configured order
  std::vector<std::string> spike_missing;  // clean.spike.channels the log lacks

  // A value of `row` (one value per column) outside its bound.
  bool outside_bounds(const double* row) const {
    for (const auto& b : bounds)
      if (row[b.col] < b.lo || row[b.col] > b.hi) return true;
    return false;
  }
};

CleanColumns resolve_clean_columns(const std::vector<std::string>& columns, const CleanConfig& config);

// Per column of the log, 1 when batch clean reads its values (time, the Euler angles, the
// horizontal velocity, the displacements, the quaternion, the bounded and spike-tested
// channels), 0 when it only passes them through.
std::vector<unsigned char> columns_read(const std::vector<std::string>& columns, const CleanColumns& resolved);

}  // namespace wavedir::data
