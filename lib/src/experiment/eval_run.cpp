#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/predict_run.hpp"
#include "wavedir/experiment/ensemble.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/von_mises.hpp"
#include "wavedir/data/pipeline_spec.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/data/stream_rate.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/io/output_plan.hpp"
#include "wavedir/metrics/metric_table.hpp"
#include "wavedir/metrics/predictions.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/nn/loss.hpp"
#include "wavedir/train/predict.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;

namespace {

// A checkpoint's key that wavedir train always writes; DataError naming the file when absent.
template <typename V>
const V& required(const std::optional<V>& value, const std::string& key, const std::string& model) {
  if (!value) throw DataError(model + ": checkpoint metadata '" + key + "' missing (not written by wavedir train?)");
  return *value;
}

// The scratch folders are "wavedir-eval-<pid>-<random>" in the temporary folder: the pid lets a
// later eval remove those of a process that died without its destructor (SIGKILL).
void remove_stale_scratch(const fs::path& parent) {
  const std::string prefix = "wavedir-eval-";
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const auto dash = name.find('-', prefix.size());
    const std::string pid = name.substr(prefix.size(), dash == std::string::npos ? 0 : dash - prefix.size());
    if (pid.empty() || pid.size() > 18 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (io::process_alive(std::stol(pid)) || !it->is_directory(ec)) continue;
    std::error_code rm;
    fs::remove_all(it->path(), rm);
  }
}

// A scratch folder for the intermediate clean/segment files, removed with its contents.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    const fs::path parent = fs::temp_directory_path();
    remove_stale_scratch(parent);
    std::string tmpl = (parent / ("wavedir-eval-" + std::to_string(::getpid()) + "-XXXXXX")).string();
    if (mkdtemp(tmpl.data()) == nullptr) throw DataError(parent.string() + ": cannot create a temporary folder");
    path = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

nlohmann::json summary(const metrics::Evaluation& e) { return metrics::summary_metrics(e.metrics); }

}  // namespace

metrics::EvalSamples window_samples(const data::WindowSet& set) {
  metrics::EvalSamples s;
  const auto n = static_cast<std::size_t>(set.count);
  s.cos_pred.assign(n, 0.0);
  s.sin_pred.assign(n, 0.0);
  s.cos_true.resize(n);
  s.sin_true.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    s.cos_true[k] = set.y[2 * k];
    s.sin_true[k] = set.y[2 * k + 1];
  }
  s.yaw = set.yaw;
  s.time = set.time;
  s.transect = set.transect;
  s.trajectory = set.trajectory;
  s.lat = set.lat;
  s.lon = set.lon;
  s.north_m = set.north_m;
  s.east_m = set.east_m;
  return s;
}

metrics::EvalSamples predict_samples(models::Model<float>& model, const data::WindowSet& set,
                                     const vonmises::Calibration& calibration) {
  auto s = window_samples(set);
  const auto pred = train::predict(model, set);
  const auto O = static_cast<std::size_t>(model.outputs());
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.cos_pred[k] = pred[O * k];
    s.sin_pred[k] = pred[O * k + 1];
  }
  // A von_mises model's third output is its raw concentration.
  if (O == 3) {
    s.kappa.resize(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) s.kappa[k] = calibration.scale * vonmises::kappa_from_raw(pred[O * k + 2]);
    s.outlier = calibration.outlier;
  }
  return s;
}

BaselineEvaluations evaluate_baselines(const metrics::EvalSamples& s, const TrainingDirections& training,
                                       const metrics::EvalConfig& config) {
  // The training set's mean relative direction for every window, and the heading shortcut
  // wrap(yaw - training mean wave direction).
  metrics::EvalSamples constant = s, heading = s;
  constant.kappa.clear();  // the training-free rows state no concentration
  heading.kappa.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    constant.cos_pred[i] = std::cos(training.mean_rel);
    constant.sin_pred[i] = std::sin(training.mean_rel);
    const double rel = wrap_pi(s.yaw[i] - training.mean_wave_dir);
    heading.cos_pred[i] = std::cos(rel);
    heading.sin_pred[i] = std::sin(rel);
  }
  return {metrics::evaluate(constant, config), metrics::evaluate(heading, config)};
}

data::WindowSet windows_for_logs(const std::vector<std::string>& logs, const std::string& format_path,
                                 const data::PipelineSpec& spec, const std::optional<double>& reference_dir_deg,
                                 const io::FormatOverrides& format_overrides, const metrics::FuseConfig* fuse,
                                 std::vector<std::vector<SpectralDirection>>* spectral) {
  const auto& clean_cfg = spec.clean;
  const auto& seg_cfg = spec.segment;
  auto win = spec.window;
  win.n = spec.n;
  win.features = spec.features;
  if (spec.standardize == "train") {
    win.fixed_mean = spec.mean;
    win.fixed_std = spec.stddev;
  } else {
    win.standardize = "per_split";
  }
  win.split.method = "random";
  win.split.test_fraction = 0.0;
  win.split.test_trajectories.clear();
  win.rate_hz = 0.0;
  win.duration_s = 0.0;              // n is the checkpoint's
  win.fixed_resample = spec.resample;  // resampled as the model's windows were (the same filter)

  ScratchDir scratch;
  std::vector<std::string> segmented;
  bool all_have_truth = true;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const std::string clean = (scratch.path / ("clean_" + std::to_string(k) + ".csv")).string();
    const std::string seg = (scratch.path / ("seg_" + std::to_string(k) + ".csv")).string();
    data::clean_log(logs[k], format_path, clean, clean_cfg, format_overrides);
    const auto segmented_rows = data::segment_log(clean, "", seg, seg_cfg).rows_out;
    // Name the log, not the scratch file the windowing would name ("cannot estimate the rate").
    if (segmented_rows < 2)
      throw DataError(logs[k] + ": no transect left after cleaning and segmenting it with the checkpoint's configs (" +
                      std::to_string(segmented_rows) + " rows; segment.min_duration_s = " + std::to_string(seg_cfg.min_duration_s) +
                      " s): the log is too short or never steady");
    io::CsvReader header(seg);
    all_have_truth = all_have_truth && header.column_index("wave_dir_deg") >= 0;
    segmented.push_back(seg);
    if (fuse && spectral) spectral->push_back(spectral_directions(seg, *fuse));
  }
  if (all_have_truth) {
    win.wave_dir_deg = "column";
  } else if (reference_dir_deg) {
    win.wave_dir_deg = *reference_dir_deg;
  } else {
    throw ConfigError("the logs have no wave_dir_deg column: give the true direction with --reference-dir DEG");
  }
  auto result = data::make_windows(segmented, win);
  // The logs must have the rate the model's logs had (resampled models: the rate their filter
  // was designed at).
  const double rate = spec.input_rate_hz();
  const double measured = spec.resample ? result.input_rate_hz : result.train.rate_hz;
  if (std::abs(measured - rate) > data::kRateTolerance * rate)
    throw DataError(logs[0] + ": the log's rate " + std::to_string(measured) + " Hz differs from the " +
                    (spec.resample ? "rate the model's logs were resampled from, " : "model's ") + std::to_string(rate) +
                    " Hz; resample the log or train at its rate");
  for (std::size_t k = 0; k < logs.size(); ++k) result.train.info["sources"][k]["path"] = logs[k];
  return std::move(result.train);
}

EvalResult run_eval(const std::vector<std::string>& model_paths, const std::vector<std::string>& data, const std::string& format_path,
                 const metrics::EvalConfig& config, const io::FormatOverrides& format_overrides) {
  EvalResult run;
  if (model_paths.empty()) throw ConfigError("eval: a --model is required");
  const std::string& model_path = model_paths.front();
  // Every member of an ensemble, hashed as it is read; the first one's pipeline is everyone's.
  std::vector<models::Checkpoint> members;
  std::vector<models::CheckpointMeta> metas;
  for (const auto& path : model_paths) {
    std::string sha256;
    members.push_back(models::load_checkpoint(path, &sha256));
    metas.push_back(members.back().meta);
    run.model_sha256s.push_back(sha256);
  }
  check_ensemble(model_paths, metas);
  auto& ckpt = members.front();
  const auto& meta = ckpt.meta;
  const bool window_file = data.size() == 1 && fs::path(data[0]).extension() == ".safetensors";
  // The fusion needs the logs (a window file holds no heave series for the spectral estimate)
  // and the model's calibrated concentrations: refused before any work.
  if (config.fuse.window_s && window_file)
    throw ConfigError("/eval/fuse/window_s: the fused estimate runs the spectral estimate on logs: give logs with --data, not a window file");
  if (config.fuse.window_s) require_fusable(ckpt.model->loss());
  check_ensemble_calibration(config.ensemble, members.size(), ckpt.model->loss() == nn::Loss::VonMises);
  std::vector<std::vector<SpectralDirection>> spectral;
  const auto spec = data::read_pipeline_spec(meta, window_file ? data::PipelineUse::Windows : data::PipelineUse::Logs, model_path);
  const auto& features = spec.features;
  data::WindowSet set;
  if (window_file) {
    std::string sha256;  // hashed as it is loaded: the file is read once
    set = data::load_windows(data[0], &sha256);
    spec.check_windows(set, data[0]);
    run.inputs.push_back({data[0], set.count, sha256});
    // Windows of logs cleaned or segmented otherwise than the model's: allowed, and said.
    if (set.info.contains("provenance")) {
      for (const std::string stage : {"clean", "segment"}) {
        const auto recorded = meta.json_sections.find(stage + "_config");
        if (!set.info["provenance"].contains(stage) || recorded == meta.json_sections.end()) continue;
        const std::string d = data::first_difference(set.info["provenance"][stage], recorded->second, stage);
        if (!d.empty())
          spdlog::warn("{}: its logs went through other {} settings than the model's data ({}, windows against model)",
                       data[0], stage, d);
      }
    }
    // The model has learnt these windows: their error says how well it fits, not how it does on
    // data it has not seen. Allowed (a fit check), said, and recorded in the report.
    if (set.info.value("split_part", "") == "train") {
      spdlog::warn("{}: these are training windows (split_part \"train\"): the metrics measure the fit, not a test; "
                   "evaluate test.safetensors for a test",
                   data[0]);
    }
  } else {
    set = windows_for_logs(data, format_path, spec, config.reference_dir_deg, format_overrides,
                           config.fuse.window_s ? &config.fuse : nullptr, &spectral);
    for (std::size_t k = 0; k < data.size(); ++k)
      run.inputs.push_back({data[k], set.info["sources"][k]["rows"].get<std::int64_t>(), std::nullopt});
  }
  if (set.count == 0) throw DataError(data[0] + ": no window to evaluate");
  std::vector<metrics::EvalSamples> member_samples;
  for (auto& m : members) member_samples.push_back(predict_samples(*m.model, set, models::calibration_of(m.meta)));
  run.samples = combine_samples(member_samples, config.ensemble);
  run.evaluation = metrics::evaluate(run.samples, config);
  nlohmann::json fused;
  if (config.fuse.window_s) {
    const auto rows = fuse_samples(run.samples, spectral, fused_step_s(config.fuse) + 1.0 / set.rate_hz, config.fuse);
    fused = fused_results(rows, config.fuse, config);
    run.extra_columns = fused_columns(rows, run.samples.size());
  }

  // Training-free rows, from the training directions the checkpoint recorded.
  TrainingDirections training;
  training.mean_rel = deg_to_rad(required(meta.training_mean_rel_deg, "training_mean_rel_deg", model_path));
  training.mean_wave_dir = deg_to_rad(required(meta.training_mean_wave_dir_deg, "training_mean_wave_dir_deg", model_path));
  const auto baselines = evaluate_baselines(run.samples, training, config);
  run.results = {{"metrics", run.evaluation.metrics},
                 {"baselines", {{"constant", summary(baselines.constant)},
                                {"heading_shortcut", summary(baselines.heading_shortcut)}}},
                 {"windows", set.count},
                 {"windows_split_part", set.info.value("split_part", "")},
                 {"features", features},
                 {"features_carry_heading", data::features_carry_heading(features)},
                 {"model", meta.model}};
  if (!fused.is_null()) run.results["fused"] = fused;
  // An ensemble's members, each on the same windows: rows of their own beside the ensemble's.
  if (members.size() > 1) {
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t k = 0; k < members.size(); ++k)
      rows.push_back({{"model", model_paths[k]}, {"metrics", summary(metrics::evaluate(member_samples[k], config))}});
    run.results["ensemble"] = {{"members", rows}};
    if (config.ensemble.given())
      run.results["ensemble"]["calibration"] = {{"kappa_scale", config.ensemble.kappa_scale.value_or(1.0)},
                                                {"outlier", run.samples.outlier}};
  }
  return run;
}

EvalRun run_eval_command(const std::vector<std::string>& model_paths, const std::vector<std::string>& data,
                                   const std::string& format_path, const nlohmann::json& config, const EvalOutputs& outputs,
                                   bool causal) {
  const auto eval_config = metrics::eval_binder().read_checked(config.at("eval"), "eval config");
  if (causal && data.size() == 1 && fs::path(data[0]).extension() == ".safetensors")
    throw ConfigError("--causal scores raw logs as predict streams them, not a window file: give logs with --data");
  const auto overrides = io::format_overrides_from_config(config);
  const auto run = causal ? run_eval_causal(model_paths, data, format_path, eval_config, overrides)
                          : run_eval(model_paths, data, format_path, eval_config, overrides);
  if (!outputs.predictions.empty())
    metrics::write_predictions_csv(outputs.predictions, run.samples, run.evaluation, run.extra_columns);
  EvalRun out;
  auto& report = out.report;
  report.set_config(config);
  for (std::size_t k = 0; k < model_paths.size(); ++k) {
    if (k < run.model_sha256s.size()) report.add_input_read(model_paths[k], run.model_sha256s[k]);
    else report.add_input(model_paths[k]);
  }
  for (const auto& in : run.inputs) {
    if (in.sha256) report.add_input_read(in.path, *in.sha256, in.rows);
    else report.add_input(in.path, in.rows);
  }
  report.metrics() = run.results["metrics"];
  report.results() = {{"baselines", run.results["baselines"]},
                      {"windows", run.results["windows"]},
                      {"windows_split_part", run.results.value("windows_split_part", "")},
                      {"features", run.results["features"]},
                      {"features_carry_heading", run.results["features_carry_heading"]},
                      {"model", run.results["model"]}};
  if (causal) report.results()["causal"] = run.results["causal"];
  if (run.results.contains("fused")) report.results()["fused"] = run.results["fused"];
  if (run.results.contains("ensemble")) report.results()["ensemble"] = run.results["ensemble"];
  report.finish();
  if (!outputs.report.empty()) report.write(outputs.report);
  return out;
}

}  // namespace wavedir::experiment
