#pragma once
// `wavedir eval` as a library function: a checkpoint and either a window file or raw/cleaned
// logs (run through clean, segment and window with the checkpoint's own configs and
// statistics) in; predictions and every metric of DESIGN.md §8 out, beside the training-free
// baselines (constant predictor, heading shortcut).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/data/window_set.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/metrics.hpp"
#include "wavedir/metrics/samples.hpp"

namespace wavedir::experiment {

struct EvalRun {
  metrics::EvalSamples samples;
  metrics::Evaluation evaluation;
  nlohmann::json results;  // metrics, baselines, windows, model
  std::vector<std::pair<std::string, std::int64_t>> inputs;  // path, rows
};

// `data`: one .safetensors window file, or one or more logs (CSV, or exports read through
// `format_path`). A log whose rate differs from the checkpoint's by more than 2 % is refused.
EvalRun run_eval(const std::string& model_path, const std::vector<std::string>& data, const std::string& format_path,
                 const metrics::EvalConfig& config);

// The windows of new logs, prepared as the checkpoint's training windows were.
data::WindowSet windows_for_logs(const std::vector<std::string>& logs, const std::string& format_path,
                                 const std::map<std::string, std::string>& checkpoint_meta,
                                 const std::optional<double>& reference_dir_deg);

}  // namespace wavedir::experiment
