#include "wavedir/sim/faults.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace wavedir::sim {

int LogTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

// An integer count with the given expectation: floor(x + U).
std::size_t draw_count(double expected, Rng& rng) {
  return static_cast<std::size_t>(std::floor(expected + rng.uniform()));
}

bool in_ranges(double t, const std::vector<std::pair<double, double>>& ranges) {
  for (const auto& [a, b] : ranges)
    if (t >= a && t <= b) return true;
  return false;
}

}  // namespace

std::vector<FaultRecord> inject_faults(LogTable& table, const FaultParams& p, double rate_hz,
                                       const std::vector<std::pair<double, double>>& stationary, Rng& rng) {
  std::vector<FaultRecord> out;
  const std::size_t ncol = table.columns.size();
  const std::size_t n0 = table.rows();
  if (n0 < 4) return out;
  const double minutes = (table.at(n0 - 1, 0) - table.at(0, 0)) / 60.0;
  const double margin = 1.0 / rate_hz;

  // Dropouts: whole rows cut, away from the stationary periods and at least 1 s apart.
  std::vector<std::pair<std::size_t, std::size_t>> cuts;  // [first, last] original rows
  const std::size_t n_drop = draw_count(p.dropouts_per_min * minutes, rng);
  for (std::size_t k = 0, attempts = 0; k < n_drop && attempts < 100 * (n_drop + 1); ++attempts) {
    const double len = rng.uniform(p.dropout_min_s, p.dropout_max_s);
    const std::size_t missing = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(len * rate_hz)));
    const std::size_t first = 1 + static_cast<std::size_t>(rng.uniform_int(n0 - 2));
    const std::size_t last = first + missing - 1;
    if (last + 1 >= n0) continue;
    const double t_before = table.at(first - 1, 0), t_after = table.at(last + 1, 0);
    bool ok = !in_ranges(t_before, stationary) && !in_ranges(t_after, stationary);
    for (const auto& [a, b] : stationary) ok = ok && !(t_before <= b + margin && t_after >= a - margin);
    for (const auto& [a, b] : cuts)
      ok = ok && (last + rate_hz < a || first > b + rate_hz);
    if (!ok) continue;
    cuts.push_back({first, last});
    ++k;
  }
  std::sort(cuts.begin(), cuts.end());
  {
    std::vector<double> kept;
    kept.reserve(table.cells.size());
    std::size_t c = 0;
    for (std::size_t r = 0; r < n0; ++r) {
      if (c < cuts.size() && r >= cuts[c].first && r <= cuts[c].second) {
        if (r == cuts[c].second) {
          FaultRecord f;
          f.kind = "dropout";
          f.row = static_cast<std::int64_t>(kept.size() / ncol);  // the first row after the gap
          f.time = table.at(r + 1, 0);
          f.time_end = table.at(cuts[c].first - 1, 0);
          f.missing_rows = static_cast<std::int64_t>(cuts[c].second - cuts[c].first + 1);
          out.push_back(f);
          ++c;
        }
        continue;
      }
      kept.insert(kept.end(), table.cells.begin() + r * ncol, table.cells.begin() + (r + 1) * ncol);
    }
    table.cells.swap(kept);
  }
  const std::size_t n = table.rows();

  // Stationary periods, located in the final rows.
  std::vector<bool> busy(n, false);
  for (const auto& [a, b] : stationary) {
    std::int64_t first = -1, last = -1;
    for (std::size_t r = 0; r < n; ++r) {
      const double t = table.at(r, 0);
      if (t >= a && t <= b) {
        if (first < 0) first = static_cast<std::int64_t>(r);
        last = static_cast<std::int64_t>(r);
        busy[r] = true;
      }
    }
    if (first < 0) continue;
    FaultRecord f;
    f.kind = "stationary";
    f.row = first;
    f.row_end = last;
    f.time = table.at(first, 0);
    f.time_end = table.at(last, 0);
    out.push_back(f);
  }

  auto free_row = [&](std::size_t& row) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      row = static_cast<std::size_t>(rng.uniform_int(n));
      if (!busy[row]) {
        busy[row] = true;
        return true;
      }
    }
    return false;
  };

  // Spikes on one IMU cell each.
  const char* spike_cols[] = {"accel_x", "accel_y", "accel_z", "gyro_x", "gyro_y", "gyro_z", "mag_x", "mag_y", "mag_z"};
  const std::size_t n_spike = draw_count(p.spikes_per_min * minutes, rng);
  for (std::size_t k = 0; k < n_spike; ++k) {
    std::size_t row;
    if (!free_row(row)) break;
    const int which = static_cast<int>(rng.uniform_int(9));
    const int col = table.column(spike_cols[which]);
    if (col < 0) continue;
    const double size = which < 3 ? p.spike_accel : which < 6 ? p.spike_gyro : p.spike_mag;
    const double offset = (rng.uniform() < 0.5 ? -1.0 : 1.0) * size * rng.uniform(1.0, 2.0);
    table.at(row, col) += offset;
    FaultRecord f;
    f.kind = "spike";
    f.row = f.row_end = static_cast<std::int64_t>(row);
    f.time = f.time_end = table.at(row, 0);
    f.column = spike_cols[which];
    f.offset = offset;
    out.push_back(f);
  }

  // NaN cells in any measured column (not time, not the truth column).
  std::vector<int> nan_cols;
  for (std::size_t c = 1; c < ncol; ++c)
    if (table.columns[c] != "wave_dir_deg") nan_cols.push_back(static_cast<int>(c));
  const std::size_t n_nan = draw_count(p.nan_cells_per_min * minutes, rng);
  for (std::size_t k = 0; k < n_nan && !nan_cols.empty(); ++k) {
    std::size_t row;
    if (!free_row(row)) break;
    const int col = nan_cols[rng.uniform_int(nan_cols.size())];
    table.at(row, col) = std::numeric_limits<double>::quiet_NaN();
    FaultRecord f;
    f.kind = "nan";
    f.row = f.row_end = static_cast<std::int64_t>(row);
    f.time = f.time_end = table.at(row, 0);
    f.column = table.columns[col];
    out.push_back(f);
  }

  std::sort(out.begin(), out.end(), [](const FaultRecord& a, const FaultRecord& b) {
    return a.row != b.row ? a.row < b.row : a.kind < b.kind;
  });
  return out;
}

}  // namespace wavedir::sim
