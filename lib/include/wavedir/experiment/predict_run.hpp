#pragma once
// `wavedir predict` and `eval --causal` as library functions: a log streamed row by row through
// train::Predictor (docs/predict.md), and the predictions CSV of docs/design.md §5 (the columns
// of metrics::prediction_columns(), the position columns) with the `steady` column last.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/fused_stream.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/metrics.hpp"
#include "wavedir/metrics/samples.hpp"
#include "wavedir/train/predictor.hpp"

namespace wavedir::experiment {

struct StreamStats {
  std::int64_t lines = 0;      // data lines read (rows and unreadable lines)
  std::int64_t estimates = 0;  // rows that produced an estimate
  std::int64_t steady = 0;     // ... of which steady
  std::int64_t resets = 0;     // reset events (one warning each)
  std::map<std::string, std::int64_t> dropped;  // rows per reason
  // eval.fuse on (experiment/fused_stream.hpp): the spectral windows estimated and skipped (fewer
  // than two segments), the estimates fused, and (keep_spectral) the unflagged windows;
  // spectral_windows -1: off.
  std::int64_t spectral_windows = -1, spectral_windows_skipped = 0, fused = 0;
  std::vector<SpectralDirection> spectral;
  nlohmann::json to_json() const;  // with "fuse" {windows, windows_skipped, fused} when on
};

using EstimateSink = std::function<void(const train::Estimate&, const FusedDirections&)>;
using ColumnsSink = std::function<void(const std::vector<std::string>& position_columns)>;

// Streams `input` (canonical CSV, "-" for standard input; or an export read through
// `format_path`, whose reader stops at a bad row with a DataError) through a Predictor built
// from the checkpoint at `model_path`; `sink` gets each estimate as its row arrives, and every
// reset is logged as one warning. A garbled line never stops the stream. `start`, when given,
// is called once with the Predictor's position_columns() as soon as the input's header is
// read, before any estimate. `format_overrides` replace the format file's values. `eval`, when
// given: its ensemble calibration (eval.ensemble.*, experiment/ensemble.hpp) and, with
// eval.fuse.window_s set, the fusion of each steady estimate with the stream's trailing spectral
// estimate (FusedStream; the sink gets the directions, NaN otherwise): ConfigError unless the
// models are von_mises ones, DataError naming the column the spectral estimate lacks;
// `keep_spectral` keeps every unflagged spectral window in StreamStats::spectral.
StreamStats stream_predictions(const std::vector<std::string>& model_paths, const std::string& input, const std::string& format_path,
                               const train::PredictorConfig& config, const EstimateSink& sink,
                               const ColumnsSink& start = {}, const io::FormatOverrides& format_overrides = {},
                               const metrics::EvalConfig* eval = nullptr, bool keep_spectral = false);

// The predictions header: metrics::prediction_columns(), `position_columns` (lat, lon or
// north_m, east_m: train::Predictor::position_columns()), "steady", then with `fused`
// wave_dir_spectral_deg and wave_dir_fused_deg (the names of batch eval's columns).
std::vector<std::string> stream_prediction_columns(const std::vector<std::string>& position_columns, bool fused = false);
// One estimate as a CSV line (with "\n") in those columns, through metrics::prediction_row;
// values that do not exist (rel_true_deg without truth, wave_dir_smooth_deg when not steady)
// are empty cells. Reuses its buffers.
class PredictionLine {
 public:
  // ConfigError unless `position_columns` is {"lat", "lon"} or {"north_m", "east_m"}. `fused`:
  // the two fused columns follow "steady".
  explicit PredictionLine(const std::vector<std::string>& position_columns, bool fused = false);
  const std::string& format(const train::Estimate& estimate, const FusedDirections& directions = {});

 private:
  metrics::EvalSamples samples_;
  metrics::Evaluation evaluation_;
  bool fix_ = false;  // lat, lon rather than north_m, east_m
  bool fused_ = false;
  std::string text_;
};

// `wavedir predict`: where its outputs go. predictions "" = standard output, one flushed line
// per row; else a file written atomically at the end. report "" = none.
struct PredictOutputs {
  std::string predictions, report;
};
struct PredictRun {
  StreamStats stats;
  std::vector<std::string> columns;  // the predictions header (stream_prediction_columns)
  io::Report report{"predict"};      // results: the stream counts and the columns
  nlohmann::json to_report() const { return report.to_json(); }
};
// stream_predictions with the resolved eval and format sections in `config`: the header as soon
// as the input's columns are known, then one line per estimate, then the report. DataError when
// standard output cannot be written.
PredictRun run_predict_command(const std::vector<std::string>& model_paths, const std::string& input,
                                         const std::string& format_path, const nlohmann::json& config,
                                         const PredictOutputs& outputs);

// `eval --causal`: each log streamed as predict streams it (causal cleaning, no segmentation);
// the steady estimates are scored, each run of consecutive steady estimates counting as a
// transect (the smoothing restarts with it). Positions as the window stage keeps them: lat, lon
// when every log has a fix, else north_m, east_m (each log's from its first accepted row). Truth: the log's wave_dir_deg, else
// config.reference_dir_deg (ConfigError when neither). DataError when nothing is steady.
EvalResult run_eval_causal(const std::vector<std::string>& model_paths, const std::vector<std::string>& logs, const std::string& format_path,
                        const metrics::EvalConfig& config, const io::FormatOverrides& format_overrides = {});

}  // namespace wavedir::experiment
