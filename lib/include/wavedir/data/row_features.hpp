#pragma once
// Every feature's derivation from one row of a log (docs/design.md §4): the one place a feature
// is computed. The window stage (data/window.hpp) derives its windows' features with it from
// segmented logs, the streaming Predictor (train/predictor.hpp) from raw rows; a new feature
// set is its names in data/schema.cpp plus, for a feature that is not a column, its rule in
// row_features.cpp.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace wavedir::data {

// Version of the feature definitions a window file was built with, recorded in its metadata
// (info.feature_definition_version) so that windows and checkpoints of another definition can
// be refused. 1 (unrecorded): `alt` was the deviation from its whole transect's mean (future
// rows). 2: every feature is computable from rows already seen; `alt` is the deviation from the
// mean of the window's own input rows.
constexpr int kFeatureDefinitionVersion = 2;

class RowFeatures {
 public:
  // Where the columns that clean derives come from (the sin/cos of the Euler angles, the
  // quaternion made continuous).
  enum class Input {
    Cleaned,  // read as a cleaned or segmented log holds them (the window stage)
    Raw,      // derived from the raw row: sin/cos from the angle, the quaternion from
              // CausalCleaner::quaternion() when `continuous_quaternion` (the stream)
  };
  // `require_column(name)` returns the index of a column the features read, or throws the
  // caller's error naming the column; it is called in feature order (speed: north_vel, then
  // east_vel).
  RowFeatures(const std::vector<std::string>& features, Input input,
              const std::function<int(const std::string&)>& require_column, bool continuous_quaternion = false);

  std::size_t size() const { return sources_.size(); }
  // The columns compute() reads, ascending, each once.
  const std::vector<int>& columns_read() const { return columns_; }
  // The features of one row: out[f] for feature f. `quaternion` (w, x, y, z) is read only for
  // Raw input with a continuous quaternion. No allocation.
  void compute(const double* row, const double* quaternion, double* out) const;

  // Feature f's inputs, for an error: "column 'alt'", "from north_vel, east_vel".
  std::string inputs_text(std::size_t f) const;
  // The input column to name when feature f of `row` is not finite: the first whose value is
  // not, else the last (the value overflowed); -1 for the quaternion.
  int nonfinite_input(const double* row, std::size_t f) const;

  // The feature taken relative to its window (`alt`: the deviation from the mean of the
  // window's own n-1 input rows, feature definition version 2), or -1.
  int window_demeaned() const { return window_demeaned_; }
  // The same for a list of feature names, without binding columns.
  static int window_demeaned_index(const std::vector<std::string>& features);
  // That window's mean: value_at(k) for the input rows k = 0 .. steps-1, summed in this order.
  template <typename ValueAt>
  static double window_mean(ValueAt value_at, std::size_t steps) {
    double m = 0.0;
    for (std::size_t k = 0; k < steps; ++k) m += value_at(k);
    return m / static_cast<double>(steps);
  }
  // The standardized input: (x - mean) / std, as float; `inv_std` = 1 / std.
  static float standardized(double x, double mean, double inv_std) { return static_cast<float>((x - mean) * inv_std); }
  // The window-demeaned feature's standardized input: (x - window mean - mean) / std.
  static float standardized_deviation(double x, double window_mean, double mean, double inv_std) {
    return static_cast<float>((x - window_mean - mean) * inv_std);
  }

 private:
  enum class Kind { Column, Sin, Cos, Speed, Quat };
  struct Source {
    Kind kind = Kind::Column;
    int column = -1;  // the column read (the angle for Sin and Cos)
    int second = -1;  // east_vel for Speed (column: north_vel); 0..3 for Quat
    std::string column_name;
  };
  std::vector<Source> sources_;
  std::vector<int> columns_;
  int window_demeaned_ = -1;
};

}  // namespace wavedir::data
