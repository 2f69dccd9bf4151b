#pragma once
// The faults `clean` must remove, injected into a finished log at the config's rates, and
// recorded precisely (row index, time, kind, column) for truth.json.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "wavedir/core/rng.hpp"
#include "wavedir/sim/sim_config.hpp"

namespace wavedir::sim {

// A log in memory: row-major cells under `columns` (column 0 is time).
struct LogTable {
  std::vector<std::string> columns;
  std::vector<double> cells;
  std::size_t rows() const { return columns.empty() ? 0 : cells.size() / columns.size(); }
  double& at(std::size_t row, std::size_t col) { return cells[row * columns.size() + col]; }
  double at(std::size_t row, std::size_t col) const { return cells[row * columns.size() + col]; }
  int column(const std::string& name) const;  // -1 when absent
};

// kind: "stationary" (rows row..row_end inclusive, times time..time_end), "dropout" (the gap
// lies just before `row`: time_end is the time of the last row before it, `missing_rows`
// were never written; no row is bad), "spike" (cell row, column: value += offset),
// "nan" (cell row, column). Row indices are 0-based data rows of the written file.
struct FaultRecord {
  std::string kind;
  std::int64_t row = 0, row_end = 0;
  double time = 0.0, time_end = 0.0;
  std::string column;
  double offset = 0.0;
  std::int64_t missing_rows = 0;
};

// Where the faults go, decided from the rows' times alone (so before the rows exist).
struct FaultPlan {
  std::vector<std::pair<std::size_t, std::size_t>> cuts;  // dropouts: [first, last] rows of the log as made, ascending
  struct Cell {
    std::size_t row;  // row of the written file (after the cuts)
    int column;
    double offset;    // a spike adds it; a NaN cell has offset NaN
  };
  std::vector<Cell> cells;  // ascending rows, one cell per row
  std::vector<FaultRecord> records;
};

// Stationary periods are physical (the simulation stopped the motors): they are given as
// time ranges [t0, t1] and recorded here. Dropouts are cut first (outside the stationary
// periods), then spikes and NaNs go to distinct rows outside the stationary periods.
// `rows` rows of the log as made, `time(r)` the time of row r (ascending); `columns` the log's.
// Memory: a few words per fault, none per row.
FaultPlan plan_faults(std::size_t rows, const std::function<double(std::size_t)>& time,
                      const std::vector<std::string>& columns, const FaultParams& p, double rate_hz,
                      const std::vector<std::pair<double, double>>& stationary, Rng& rng);

// Applies a plan to the rows in the order they are made: apply() returns false for a row that a
// dropout cuts, else applies the row's fault cell, if any.
class FaultApplier {
 public:
  explicit FaultApplier(const FaultPlan& plan) : plan_(plan) {}
  bool apply(double* row);
  std::size_t written() const { return written_; }  // rows let through so far

 private:
  const FaultPlan& plan_;
  std::size_t made_ = 0, written_ = 0, cut_ = 0, cell_ = 0;
};

// plan_faults on the table's times, applied to it.
std::vector<FaultRecord> inject_faults(LogTable& table, const FaultParams& p, double rate_hz,
                                       const std::vector<std::pair<double, double>>& stationary, Rng& rng);

}  // namespace wavedir::sim
