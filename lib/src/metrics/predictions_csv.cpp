// Kept apart from predictions.cpp: only this file needs lib/io's CsvWriter.
#include "wavedir/io/csv.hpp"
#include "wavedir/metrics/predictions.hpp"

namespace wavedir::metrics {

void write_predictions_csv(const std::string& path, const EvalSamples& samples, const Evaluation& evaluation,
                           const std::vector<ExtraColumn>& extra) {
  auto header = prediction_columns(samples);
  for (const auto& c : extra) header.push_back(c.name);
  io::CsvWriter writer(path, header);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    auto row = prediction_row(samples, evaluation, i);
    for (const auto& c : extra) row.push_back(c.values[i]);
    writer.row(row);
  }
  writer.commit();
}

}  // namespace wavedir::metrics
