#include "wavedir/experiment/predict_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/trailing_circular_mean.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/data/pipeline_spec.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/experiment/ensemble.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/csv.hpp"
#include "wavedir/io/log_reader.hpp"
#include "wavedir/io/stream_csv.hpp"
#include "wavedir/metrics/metric_table.hpp"
#include "wavedir/metrics/predictions.hpp"
#include "wavedir/models/checkpoint.hpp"

namespace wavedir::experiment {

nlohmann::json StreamStats::to_json() const {
  nlohmann::json out = {{"lines", lines}, {"estimates", estimates}, {"steady", steady}, {"resets", resets}, {"rows_dropped", dropped}};
  if (spectral_windows >= 0)
    out["fuse"] = {{"windows", spectral_windows}, {"windows_skipped", spectral_windows_skipped}, {"fused", fused}};
  return out;
}

namespace {

// The streams of an ensemble's members (experiment/ensemble.hpp): one Predictor per checkpoint
// of one pipeline, fed the same rows, so that they give their estimates for the same rows; each
// is combined into the ensemble's, whose smoothing runs over the ensemble's own directions with
// the predictor's rule (restarted with every run of steady estimates).
class EnsembleStream {
 public:
  EnsembleStream(const std::vector<std::string>& model_paths, const std::vector<std::string>& columns,
                 const train::PredictorConfig& config, const metrics::EnsembleCalibration& calibration)
      : calibration_(calibration), smooth_s_(config.smooth_s), smoother_(config.smooth_s > 0.0 ? config.smooth_s : 1.0) {
    std::vector<models::Checkpoint> checkpoints;
    std::vector<models::CheckpointMeta> metas;
    for (const auto& path : model_paths) {
      checkpoints.push_back(models::load_checkpoint(path));
      metas.push_back(checkpoints.back().meta);
    }
    check_ensemble(model_paths, metas);
    check_ensemble_calibration(calibration, checkpoints.size(), checkpoints.front().model->loss() == nn::Loss::VonMises);
    for (std::size_t k = 0; k < checkpoints.size(); ++k)
      members_.emplace_back(std::move(checkpoints[k]), columns, model_paths[k], config);
    answers_.resize(members_.size());
  }
  train::Predictor& first() { return members_.front(); }
  // One row in; estimates() are the ensemble's of it, dropped() whether the lead dropped it.
  void push(const double* row) {
    const std::int64_t before = rows_dropped();
    for (auto& m : members_) m.push(row);
    dropped_ = rows_dropped() != before;
    combine();
  }
  void push_unreadable(const std::string& why) {
    for (auto& m : members_) m.push_unreadable(why);
    estimates_.clear();
    dropped_ = true;
  }
  const std::vector<train::Estimate>& estimates() const { return estimates_; }
  bool dropped() const { return dropped_; }

 private:
  std::int64_t rows_dropped() const {
    std::int64_t n = 0;
    for (const auto& [reason, count] : members_.front().dropped()) n += count;
    return n;
  }
  void combine() {
    const auto& lead = members_.front();
    estimates_.clear();
    if (members_.size() == 1) {
      for (std::size_t i = 0; i < lead.estimates(); ++i) estimates_.push_back(lead.estimate(i));
      return;
    }
    for (std::size_t i = 0; i < lead.estimates(); ++i) {
      train::Estimate e = lead.estimate(i);
      for (std::size_t k = 0; k < members_.size(); ++k) {
        const auto& m = members_[k];
        // The same pipeline gives the same rows to every member (check_ensemble).
        if (m.estimates() != lead.estimates() || m.estimate(i).time != e.time)
          throw std::logic_error("ensemble: the members' streams went out of step");
        const auto& x = m.estimate(i);
        answers_[k] = {x.cos_pred, x.sin_pred, x.kappa, x.outlier};
      }
      const auto a = combine_answers(answers_.data(), answers_.size(), calibration_);
      e.cos_pred = a.cos_pred;
      e.sin_pred = a.sin_pred;
      e.kappa = a.kappa;
      e.outlier = a.outlier;
      e.wave_dir_pred_deg = absolute_direction_deg(e.yaw, std::atan2(e.sin_pred, e.cos_pred));
      e.wave_dir_smooth_deg = std::numeric_limits<double>::quiet_NaN();
      if (e.steady) {
        if (e.run != run_) smoother_.restart();
        run_ = e.run;
        if (smooth_s_ > 0.0) e.wave_dir_smooth_deg = smoother_.add(e.time, e.wave_dir_pred_deg);
      }
      estimates_.push_back(e);
    }
  }

  std::vector<train::Predictor> members_;
  metrics::EnsembleCalibration calibration_;
  std::vector<train::Estimate> estimates_;
  bool dropped_ = false;
  std::vector<MemberAnswer> answers_;
  double smooth_s_;
  TrailingCircularMean smoother_;
  std::int64_t run_ = -1;
};

}  // namespace

StreamStats stream_predictions(const std::vector<std::string>& model_paths, const std::string& input, const std::string& format_path,
                               const train::PredictorConfig& config, const EstimateSink& sink,
                               const ColumnsSink& start, const io::FormatOverrides& format_overrides,
                               const metrics::EvalConfig* eval, bool keep_spectral) {
  io::require_format_file(format_overrides, input, format_path);
  if (model_paths.empty()) throw ConfigError("predict: a --model is required");
  const metrics::FuseConfig* fuse = eval && eval->fuse.window_s ? &eval->fuse : nullptr;
  const metrics::EnsembleCalibration calibration = eval ? eval->ensemble : metrics::EnsembleCalibration{};
  StreamStats stats;
  const std::string name = input == "-" ? "<stdin>" : input;
  train::PredictorConfig named = config;
  named.input_name = name;
  auto warn = [&name](const train::ResetEvent& e) { spdlog::warn("{}: {}", name, e.message); };
  std::vector<double> row;
  std::unique_ptr<FusedStream> fusion;
  const FusedDirections none;
  // The members reset on the same rows: the lead's warnings are the one report.
  auto begin = [&](EnsembleStream& stream, const std::vector<std::string>& columns) {
    stream.first().set_reset_handler(warn);
    if (fuse) {
      require_fusable(stream.first().model().loss());
      fusion = std::make_unique<FusedStream>(columns, *fuse, stream.first().rate_hz(),
                                             (stream.first().n() - 1) / stream.first().rate_hz(), name, keep_spectral);
    }
    if (start) start(stream.first().position_columns());
  };
  auto take = [&](EnsembleStream& stream, const double* values) {
    stream.push(values);
    const auto& estimates = stream.estimates();
    if (fusion) fusion->push(values, stream.dropped(), estimates);
    for (std::size_t i = 0; i < estimates.size(); ++i) {
      ++stats.estimates;
      stats.steady += estimates[i].steady ? 1 : 0;
      sink(estimates[i], fusion ? fusion->fused(i) : none);
    }
  };
  auto finish = [&](EnsembleStream& stream) {
    stats.resets = stream.first().resets();
    stats.dropped = stream.first().dropped();
    if (fusion) {
      stats.spectral_windows = fusion->windows();
      stats.spectral_windows_skipped = fusion->windows_skipped();
      stats.fused = fusion->paired();
      stats.spectral = fusion->directions();
    }
  };
  if (format_path.empty()) {
    io::StreamCsvReader reader(input);
    EnsembleStream stream(model_paths, reader.header(), named, calibration);
    begin(stream, reader.header());
    for (;;) {
      const auto status = reader.next(row);
      if (status == io::StreamCsvReader::Status::End) break;
      if ((++stats.lines & 0xfff) == 0) throw_if_interrupted();
      if (status == io::StreamCsvReader::Status::Bad) {
        stream.push_unreadable(reader.error());
        continue;
      }
      take(stream, row.data());
    }
    finish(stream);
  } else {
    auto reader = io::open_log(input, format_path, format_overrides);
    EnsembleStream stream(model_paths, reader->columns(), named, calibration);
    begin(stream, reader->columns());
    while (reader->next(row)) {
      if ((++stats.lines & 0xfff) == 0) throw_if_interrupted();
      take(stream, row.data());
    }
    finish(stream);
  }
  return stats;
}

std::vector<std::string> stream_prediction_columns(const std::vector<std::string>& position_columns, bool fused) {
  auto columns = metrics::prediction_columns();
  columns.insert(columns.end(), position_columns.begin(), position_columns.end());
  columns.push_back("steady");
  if (fused) {
    columns.push_back("wave_dir_spectral_deg");
    columns.push_back("wave_dir_fused_deg");
  }
  return columns;
}

PredictionLine::PredictionLine(const std::vector<std::string>& position_columns, bool fused) : fused_(fused) {
  fix_ = position_columns == std::vector<std::string>{"lat", "lon"};
  if (!fix_ && position_columns != std::vector<std::string>{"north_m", "east_m"})
    throw ConfigError("predictions: position columns are lat, lon or north_m, east_m");
  // metrics::prediction_row writes the pair that is filled.
  (fix_ ? samples_.lat : samples_.north_m).resize(1);
  (fix_ ? samples_.lon : samples_.east_m).resize(1);
  samples_.cos_pred.resize(1);
  samples_.sin_pred.resize(1);
  samples_.cos_true.resize(1);
  samples_.sin_true.resize(1);
  samples_.yaw.resize(1);
  samples_.time.resize(1);
  evaluation_.wave_dir_pred_deg.resize(1);
  evaluation_.wave_dir_smooth_deg.resize(1);
}

const std::string& PredictionLine::format(const train::Estimate& e, const FusedDirections& directions) {
  samples_.cos_pred[0] = e.cos_pred;
  samples_.sin_pred[0] = e.sin_pred;
  // A concentration (a von_mises model) sets confidence to A(kappa) and fills interval_68_deg.
  samples_.kappa.assign(std::isnan(e.kappa) ? 0 : 1, e.kappa);
  samples_.outlier = e.outlier;
  const double rel_true = wrap_pi(e.yaw - e.wave_dir_true);
  samples_.cos_true[0] = std::cos(rel_true);
  samples_.sin_true[0] = std::sin(rel_true);
  samples_.yaw[0] = e.yaw;
  samples_.time[0] = e.time;
  evaluation_.wave_dir_pred_deg[0] = e.wave_dir_pred_deg;
  evaluation_.wave_dir_smooth_deg[0] = e.wave_dir_smooth_deg;
  if (fix_) {
    samples_.lat[0] = e.lat;
    samples_.lon[0] = e.lon;
  } else {
    samples_.north_m[0] = e.north_m;
    samples_.east_m[0] = e.east_m;
  }
  const auto values = metrics::prediction_row(samples_, evaluation_, 0);
  text_.clear();
  for (double v : values) {
    if (!std::isnan(v)) io::append_number(text_, v);  // a value that does not exist is an empty cell
    text_ += ',';
  }
  text_ += e.steady ? "1" : "0";
  if (fused_) {
    for (const double v : {directions.spectral_deg, directions.fused_deg}) {
      text_ += ',';
      if (!std::isnan(v)) io::append_number(text_, v);
    }
  }
  text_ += '\n';
  return text_;
}

PredictRun run_predict_command(const std::vector<std::string>& model_paths, const std::string& input,
                                         const std::string& format_path, const nlohmann::json& config,
                                         const PredictOutputs& outputs) {
  train::PredictorConfig predictor_config;
  const auto eval_config = metrics::eval_binder().read_checked(config.at("eval"), "eval config");
  predictor_config.smooth_s = eval_config.smooth_s;
  const bool fused = eval_config.fuse.window_s.has_value();
  std::unique_ptr<io::AtomicFile> file;
  if (!outputs.predictions.empty()) file = std::make_unique<io::AtomicFile>(outputs.predictions);
  const auto write = [&](const std::string& text) {
    if (file) {
      file->write(text);
    } else if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
      throw DataError("standard output: write failed");
    }
  };
  PredictRun result;
  // The header as soon as the input's columns are known (they decide the position columns).
  std::unique_ptr<PredictionLine> line;
  const auto start = [&](const std::vector<std::string>& position_columns) {
    result.columns = stream_prediction_columns(position_columns, fused);
    std::string header;
    for (const auto& c : result.columns) header += (header.empty() ? "" : ",") + c;
    write(header + "\n");
    line = std::make_unique<PredictionLine>(position_columns, fused);
  };
  result.stats = stream_predictions(
      model_paths, input, format_path, predictor_config,
      [&](const train::Estimate& e, const FusedDirections& d) { write(line->format(e, d)); }, start,
      io::format_overrides_from_config(config), &eval_config);
  if (file) file->commit();
  auto& report = result.report;
  report.set_config(config);
  for (const auto& path : model_paths) report.add_input(path, std::nullopt);
  if (input == "-") {
    report.add_input_hashed("-", "", result.stats.lines);  // a stream has no file to hash
  } else {
    report.add_input(input, result.stats.lines);
  }
  report.results() = result.stats.to_json();
  report.results()["columns"] = result.columns;
  if (fused) {
    auto& f = report.results()["fuse"];
    f["window_s"] = *eval_config.fuse.window_s;
    f["kappa"] = eval_config.fuse.kappa.value_or(kSpectralKappa);
    f["outlier"] = eval_config.fuse.outlier.value_or(kSpectralOutlier);
  }
  report.finish();
  if (!outputs.report.empty()) report.write(outputs.report);
  return result;
}

EvalResult run_eval_causal(const std::vector<std::string>& model_paths, const std::vector<std::string>& logs, const std::string& format_path,
                        const metrics::EvalConfig& config, const io::FormatOverrides& format_overrides) {
  if (model_paths.empty()) throw ConfigError("eval: a --model is required");
  const std::string& model_path = model_paths.front();
  const auto meta = models::load_checkpoint(model_path).meta;
  // The checks each stream's Predictor makes, once before the first log.
  const auto spec = data::read_pipeline_spec(meta, data::PipelineUse::Stream, model_path);
  train::PredictorConfig pc;
  pc.smooth_s = config.smooth_s;
  EvalResult run;
  auto& s = run.samples;
  std::int64_t estimates = 0, run_base = 0;
  std::vector<double> lat, lon, north_m, east_m;  // of every sample; one pair is kept at the end
  nlohmann::json streams = nlohmann::json::array();
  std::vector<std::vector<SpectralDirection>> spectral;  // per log, with eval.fuse
  for (std::size_t k = 0; k < logs.size(); ++k) {
    std::int64_t max_run = -1;
    const auto stats = stream_predictions(model_paths, logs[k], format_path, pc, [&](const train::Estimate& e, const FusedDirections&) {
      if (!e.steady) return;
      double truth = e.wave_dir_true;
      if (std::isnan(truth)) {
        if (!config.reference_dir_deg)
          throw ConfigError(logs[k] + " has no wave_dir_deg column: give the true direction with --reference-dir DEG");
        truth = deg_to_rad(*config.reference_dir_deg);
      }
      const double rel = wrap_pi(e.yaw - truth);
      s.cos_pred.push_back(e.cos_pred);
      s.sin_pred.push_back(e.sin_pred);
      if (!std::isnan(e.kappa)) s.kappa.push_back(e.kappa);
      s.outlier = e.outlier;
      s.cos_true.push_back(std::cos(rel));
      s.sin_true.push_back(std::sin(rel));
      s.yaw.push_back(e.yaw);
      s.time.push_back(e.time);
      s.transect.push_back(static_cast<std::int32_t>(run_base + e.run));
      s.trajectory.push_back(static_cast<std::int32_t>(k));
      lat.push_back(e.lat);
      lon.push_back(e.lon);
      north_m.push_back(e.north_m);
      east_m.push_back(e.east_m);
      max_run = std::max(max_run, e.run);
    }, {}, format_overrides, &config, true);
    spectral.push_back(stats.spectral);
    run_base += max_run + 1;
    estimates += stats.estimates;
    run.inputs.push_back({logs[k], stats.lines, std::nullopt});
    streams.push_back(stats.to_json());
  }
  if (s.size() == 0) throw DataError(logs[0] + ": no steady estimate to evaluate");
  // A log with a fix has one on every accepted row (a non-finite value drops the row).
  if (std::all_of(lat.begin(), lat.end(), [](double v) { return std::isfinite(v); })) {
    s.lat = std::move(lat);
    s.lon = std::move(lon);
  } else {
    s.north_m = std::move(north_m);
    s.east_m = std::move(east_m);
  }
  // Runs are the transects, and within one the predictor allows no gap: the smoothing restarts
  // at run changes only, exactly where predict's does.
  metrics::EvalConfig ec = config;
  if (!ec.max_gap_s) ec.max_gap_s = std::numeric_limits<double>::max();
  run.evaluation = metrics::evaluate(s, ec);
  TrainingDirections training;
  if (!meta.training_mean_rel_deg || !meta.training_mean_wave_dir_deg)
    throw DataError(model_path + ": checkpoint metadata 'training_mean_rel_deg' or 'training_mean_wave_dir_deg' missing");
  training.mean_rel = deg_to_rad(*meta.training_mean_rel_deg);
  training.mean_wave_dir = deg_to_rad(*meta.training_mean_wave_dir_deg);
  const auto baselines = evaluate_baselines(s, training, ec);
  auto summary = [](const metrics::Evaluation& e) { return metrics::summary_metrics(e.metrics); };
  run.results = {{"metrics", run.evaluation.metrics},
                 {"baselines", {{"constant", summary(baselines.constant)}, {"heading_shortcut", summary(baselines.heading_shortcut)}}},
                 {"windows", static_cast<std::int64_t>(s.size())},
                 {"features", spec.features},
                 {"features_carry_heading", data::features_carry_heading(spec.features)},
                 {"model", meta.model},
                 {"causal", {{"estimates", estimates}, {"streams", streams}}}};
  // The stream's spectral windows paired with the steady estimates as batch eval pairs them.
  if (config.fuse.window_s) {
    const auto rows = fuse_samples(s, spectral, fused_step_s(config.fuse) + 1.0 / spec.rate_hz, config.fuse);
    run.results["fused"] = fused_results(rows, config.fuse, config);
    run.extra_columns = fused_columns(rows, s.size());
  }
  return run;
}

}  // namespace wavedir::experiment
