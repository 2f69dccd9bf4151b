#pragma once
// `wavedir eval` as a library function: a checkpoint and either a window file or raw/cleaned
// logs (run through clean, segment and window with the checkpoint's own configs and
// statistics) in; predictions and every metric of docs/design.md §8 out, beside the training-free
// baselines (constant predictor, heading shortcut).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/data/pipeline_spec.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/fused_estimate.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/metrics.hpp"
#include "wavedir/metrics/samples.hpp"
#include "wavedir/models/checkpoint.hpp"

namespace wavedir::experiment {

// An input of an evaluation, with the SHA-256 of its bytes when they were hashed as they were
// read (else the report hashes the file).
struct EvalInput {
  std::string path;
  std::int64_t rows = 0;
  std::optional<std::string> sha256;
};

struct EvalResult {
  metrics::EvalSamples samples;
  metrics::Evaluation evaluation;
  nlohmann::json results;  // metrics, baselines, windows, model
  std::vector<std::string> model_sha256s;  // each checkpoint's, when hashed as it was read
  std::vector<EvalInput> inputs;
  std::vector<metrics::ExtraColumn> extra_columns;  // appended to the predictions CSV (eval.fuse's)
};

// `data`: one .safetensors window file, or one or more logs (CSV, or exports read through
// `format_path`). A log whose rate differs from the checkpoint's by more than 2 % is refused.
// `format_overrides` replace the format file's values (the config's `format` section).
// Several `model_paths`: an ensemble of checkpoints of one pipeline (experiment/ensemble.hpp).
EvalResult run_eval(const std::vector<std::string>& model_paths, const std::vector<std::string>& data, const std::string& format_path,
                 const metrics::EvalConfig& config, const io::FormatOverrides& format_overrides = {});

// `wavedir eval`: where its outputs go (predictions optional: "" = not written).
struct EvalOutputs {
  std::string report, predictions;
};
struct EvalRun {
  io::Report report{"eval"};  // metrics: the evaluation; results: baselines, windows, features, model
  nlohmann::json to_report() const { return report.to_json(); }
};
// run_eval (or, with `causal`, run_eval_causal of experiment/predict_run.hpp) with the resolved
// eval section in `config`, then the predictions CSV and the report, each written atomically.
// ConfigError naming the key for a bad eval section.
EvalRun run_eval_command(const std::vector<std::string>& model_paths, const std::vector<std::string>& data,
                                   const std::string& format_path, const nlohmann::json& config, const EvalOutputs& outputs,
                                   bool causal = false);

// The targets, yaw, time, transect and trajectory of every window of `set`, predictions zero.
metrics::EvalSamples window_samples(const data::WindowSet& set);
// window_samples() with the predictions of `model` (what run_eval scores); a von_mises model's
// concentrations with `calibration` (the checkpoint's, none by default).
metrics::EvalSamples predict_samples(models::Model<float>& model, const data::WindowSet& set,
                                     const vonmises::Calibration& calibration = {});

// The training-free rows on the windows of `samples` (their predictions are ignored): the
// constant predictor (the training mean relative direction for every window) and the heading
// shortcut wrap(yaw - training mean wave direction), which in a fixed-direction pool needs
// nothing but the heading.
struct BaselineEvaluations {
  metrics::Evaluation constant, heading_shortcut;
};
BaselineEvaluations evaluate_baselines(const metrics::EvalSamples& samples, const TrainingDirections& training,
                                       const metrics::EvalConfig& config);

// The windows of new logs, prepared as the checkpoint's training windows were: through clean,
// segment and window with the settings and statistics of `spec` (data::read_pipeline_spec
// with PipelineUse::Logs). With `fuse` (eval.fuse.window_s set), each segmented log's
// unflagged spectral windows too, into `spectral` (one list per log).
data::WindowSet windows_for_logs(const std::vector<std::string>& logs, const std::string& format_path,
                                 const data::PipelineSpec& spec, const std::optional<double>& reference_dir_deg,
                                 const io::FormatOverrides& format_overrides = {}, const metrics::FuseConfig* fuse = nullptr,
                                 std::vector<std::vector<SpectralDirection>>* spectral = nullptr);

}  // namespace wavedir::experiment
