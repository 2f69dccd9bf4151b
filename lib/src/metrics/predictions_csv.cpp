// Kept apart from predictions.cpp: only this file needs lib/io's CsvWriter.
#include "wavedir/io/csv.hpp"
#include "wavedir/metrics/predictions.hpp"

namespace wavedir::metrics {

void write_predictions_csv(const std::string& path, const EvalSamples& samples, const Evaluation& evaluation) {
  io::CsvWriter writer(path, prediction_columns(samples));
  for (std::size_t i = 0; i < samples.size(); ++i) writer.row(prediction_row(samples, evaluation, i));
  writer.commit();
}

}  // namespace wavedir::metrics
