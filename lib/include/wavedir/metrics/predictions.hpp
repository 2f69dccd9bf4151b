#pragma once
// The predictions CSV of docs/design.md §5: one row per sample, in the samples' order.
#include <string>
#include <vector>

#include "wavedir/metrics/metrics.hpp"
#include "wavedir/metrics/samples.hpp"

namespace wavedir::metrics {

// time, yaw_deg, rel_true_deg, rel_pred_deg, cos_pred, sin_pred, confidence,
// wave_dir_pred_deg, wave_dir_smooth_deg, interval_68_deg: the columns every predictions CSV has.
const std::vector<std::string>& prediction_columns();

// The position columns that follow them: lat, lon when the samples carry a fix, else north_m,
// east_m when they carry a local position, else none.
std::vector<std::string> prediction_position_columns(const EvalSamples& samples);

// prediction_columns() followed by prediction_position_columns(samples).
std::vector<std::string> prediction_columns(const EvalSamples& samples);

// Row i, in the order of prediction_columns(samples): yaw_deg in [0, 360); rel_*_deg in
// (-180, 180]; confidence in [0, 1] (larger = surer) = the mean resultant length
// I1(kappa) / I0(kappa) when the samples carry a concentration (a von_mises model), else
// |(cos_pred, sin_pred)|; wave_dir_smooth_deg is NaN (written "nan") when the evaluation ran
// without smoothing; interval_68_deg = the half-width (deg) of the central 68 % von Mises
// interval, NaN without a concentration.
std::vector<double> prediction_row(const EvalSamples& samples, const Evaluation& evaluation, std::size_t i);

// A column appended after those, one value per sample (NaN is written "nan", as a missing smoothed value).
struct ExtraColumn {
  std::string name;
  std::vector<double> values;
};

// Writes every row atomically through io::CsvWriter (nothing is left behind on failure), with
// `extra` columns after the others (eval.fuse's).
void write_predictions_csv(const std::string& path, const EvalSamples& samples, const Evaluation& evaluation,
                           const std::vector<ExtraColumn>& extra = {});

}  // namespace wavedir::metrics
