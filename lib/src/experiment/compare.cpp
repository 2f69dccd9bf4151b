#include "wavedir/experiment/compare.hpp"

#include <filesystem>
#include <map>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/compare_params.hpp"
#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/scored_trial.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/metric_table.hpp"
#include "wavedir/models/model.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr const char* kTrialFormat = "wavedir.compare.trial";
// 2: metrics, timings and model apart (timings.train_s, model.parameters), sections.train.
constexpr int kTrialFormatVersion = 2;

// The timings a row aggregates over seeds (keys of a trial's timings).
const std::vector<std::string> kRowTimings = {"train_s", "windows_per_s"};

std::vector<std::string> row_metric_keys() {
  std::vector<std::string> keys;
  for (const auto& m : metrics::metrics_at(metrics::MetricLevel::Seeds)) keys.push_back(m.key);
  return keys;
}

std::string feature_set_name(const std::vector<std::string>& names) {
  if (names == data::paper_features()) return "paper";
  if (names == data::body_features()) return "body";
  return "custom (" + std::to_string(names.size()) + " features)";
}

using CompareData = WindowFolder;

// The trial's train section: the shared one, the model's own values, one thread (parallelism
// is across trials).
Json model_train_section(const Json& train_json, const CompareModel& model) {
  Json train = train_json;
  train["model"] = model.model;
  if (model.lr) train["lr"] = *model.lr;
  if (model.epochs) train["epochs"] = *model.epochs;
  if (model.batch_size) train["batch_size"] = *model.batch_size;
  train["threads"] = 1;
  return train;
}

// Every trial, each model checked (ConfigError naming it) before any work.
struct ComparePlan {
  std::vector<TrialSpec> trials;
  std::vector<std::int64_t> parameters;  // per model, from a probe
};

ComparePlan plan_compare(const CompareConfig& cc, const Json& train_json, const Json& eval_json, const CompareData& d,
                         const std::string& data_dir) {
  ComparePlan plan;
  const std::string data_hash =
      sha256_hex(io::canonical_dump(Json{{"train_sha256", d.train_sha}, {"test_sha256", d.test_sha}}));
  for (std::size_t m = 0; m < cc.models.size(); ++m) {
    const auto& model = cc.models[m];
    const Json train = model_train_section(train_json, model);
    double cost = 0.0;
    int epochs = 0;
    try {
      const auto tc = train::train_config_from_json(train);
      const auto probe = models::make_model<float>(train::model_config(tc, d.train.features, d.train.steps), 0);
      plan.parameters.push_back(probe->num_params());
      epochs = tc.epochs;
      // Forward multiply-adds of the whole trial: its cost relative to the others.
      cost = probe->macs_per_window() * double(tc.epochs) * double(d.train.count);
    } catch (const ConfigError& e) {
      throw ConfigError("/compare/models/" + std::to_string(m) + " (" + model.key + "): " + e.what());
    }
    for (const auto seed : cc.seeds) {
      TrialSpec t;
      t.id = model.key + "-seed" + std::to_string(seed);
      t.group = model.key;
      t.seed = seed;
      t.sections = {{"train", train}, {"eval", eval_json}};
      t.sections["train"]["seed"] = seed;
      t.cost = cost;
      t.work = epochs;
      t.data = data_dir;
      t.data_hash = data_hash;
      plan.trials.push_back(std::move(t));
    }
  }
  return plan;
}

// Trains and scores one trial.
TrialOutcome run_compare_trial(const TrialSpec& spec, const CompareModel& model, const Json& config, const CompareData& d,
                               const metrics::EvalConfig& eval_config, const std::function<void()>& epoch_done) {
  Json trial_config = {{"train", spec.sections["train"]}};
  for (const char* s : {"clean", "segment"})
    if (config.contains(s)) trial_config[s] = config[s];
  TrialOutcome out = train_and_score(trial_config, d.train, d.test, eval_config, epoch_done, trial_resume(spec, trial_config));
  out.extra["key"] = model.key;
  out.extra["label"] = model.label;
  out.extra["type"] = model.model.at("type");
  return out;
}

Json model_row(const CompareModel& model, const TrialRun& run, std::int64_t probe_parameters, const std::string& features) {
  Json row = aggregate_group(run, model.key, row_metric_keys(), kRowTimings);
  // The trained model's config and size (what a trial recorded), else the probe's.
  Json model_config = model.model;
  Json parameters = probe_parameters;
  for (const auto& t : run.trials) {
    if (t.spec.group != model.key || t.record.value("status", "") != "ok" || !t.record.contains("model")) continue;
    model_config = t.record["model"];
    parameters = t.record["model"].value("parameters", parameters);
  }
  Json overrides = Json::object();
  if (model.lr) overrides["lr"] = *model.lr;
  if (model.epochs) overrides["epochs"] = *model.epochs;
  if (model.batch_size) overrides["batch_size"] = *model.batch_size;
  row["key"] = model.key;
  row["label"] = model.label;
  row["type"] = model.model.at("type");
  row["training_free"] = false;
  row["features"] = features;
  row["overrides"] = overrides;
  row["model"] = model_hyperparameters(model_config);
  row["model"]["parameters"] = parameters;
  return row;
}

Json baseline_row(const std::string& key, const std::string& label, const std::string& features, const metrics::Evaluation& e,
                  const std::string& note) {
  Json row = {{"key", key},         {"label", label},          {"type", key},      {"training_free", true},
              {"features", features}, {"seeds", Json::array()}, {"trials_ok", 0},   {"note", note},
              {"model", {{"parameters", 0}}}, {"metrics", Json::object()},
              {"timings", {{"train_s", nullptr}, {"windows_per_s", nullptr}}}};
  for (const auto& k : row_metric_keys()) {
    const Json v = e.metrics.value(k, Json());
    Json stat = v.is_number() ? stat_json({v.get<double>()}) : stat_json({});
    stat.erase("std_null_reason");
    stat["std_null_reason"] = "training-free: no seeds";
    row["metrics"][k] = stat;
  }
  return row;
}

}  // namespace

std::string trial_file_name(const std::string& key, std::uint64_t seed) { return key + "-seed" + std::to_string(seed) + ".json"; }

CompareRun run_compare(const std::string& data_dir, const Json& config, const std::string& out_dir, const CompareCallbacks& callbacks) {
  CompareRun out;
  const Json train_json = params::with_defaults(train::train_section(), config.value("train", Json::object()));
  const Json eval_json = params::with_defaults(metrics::eval_section(), config.value("eval", Json::object()));
  const auto cc = compare_config_from_json(config.value("compare", Json::object()), train_json);
  const auto eval_config = metrics::eval_config_from_json(eval_json);
  const auto d = load_window_folder(data_dir);
  const std::string features = feature_set_name(d.train.feature_names);
  const auto plan = plan_compare(cc, train_json, eval_json, d, data_dir);
  spdlog::info("compare: {} models x {} seeds on {} training / {} test windows ({} features)", cc.models.size(),
               cc.seeds.size(), d.train.count, d.test.count, features);

  std::map<std::string, const CompareModel*> by_key;
  for (const auto& m : cc.models) by_key[m.key] = &m;
  TrialEngineOptions options;
  options.name = "compare";
  options.trials_dir = (fs::path(out_dir) / "trials").string();
  options.format = kTrialFormat;
  options.format_version = kTrialFormatVersion;
  options.jobs = cc.jobs;
  options.required_metrics = paper_metric_ranges();
  TrialEngineCallbacks engine_callbacks;
  engine_callbacks.on_trial = callbacks.on_trial;
  engine_callbacks.on_work = callbacks.on_epoch;
  const auto run = run_trials(
      plan.trials, options,
      [&](const TrialSpec& spec, const std::function<void()>& epoch_done) {
        return run_compare_trial(spec, *by_key.at(spec.group), config, d, eval_config, epoch_done);
      },
      engine_callbacks);
  out.trained = run.run;
  out.reused = run.reused;

  // One row per model (mean and sample std over the seeds), then the training-free rows.
  for (std::size_t m = 0; m < cc.models.size(); ++m)
    out.table.push_back(model_row(cc.models[m], run, plan.parameters[m], features));
  const auto training = training_directions(d.train);
  const auto baselines = evaluate_baselines(window_samples(d.test), training, eval_config);
  out.table.push_back(baseline_row("constant", "Constant predictor (training mean)", "none", baselines.constant,
                                   "the circular mean of the training relative direction for every window: the bar a model "
                                   "must beat to have learned anything about the direction"));
  out.table.push_back(baseline_row("heading_shortcut", "Heading shortcut", "yaw", baselines.heading_shortcut,
                                   "wrap(yaw - training mean wave direction): with a fixed wave direction the heading alone "
                                   "gives the target, so for the \"paper\" features (which contain the heading) it is a "
                                   "ceiling a model can reach without learning waves, not a bar to beat"));

  auto& report = out.report;
  report.set_config(config);
  report.add_input_hashed(d.train_path, d.train_sha, d.train.count);
  report.add_input_hashed(d.test_path, d.test_sha, d.test.count);
  report.set_threads(cc.jobs);
  Json trial_list = Json::array();
  for (const auto& t : run.trials)
    trial_list.push_back({{"trial", t.spec.id}, {"file", fs::path(t.path).lexically_relative(out_dir).string()},
                          {"reused", t.reused}, {"config_hash", t.hash}, {"status", t.record.value("status", "")}});
  report.results() = {{"table", out.table},
                      {"trials", trial_list},
                      {"trained", out.trained},
                      {"reused", out.reused},
                      {"seeds", cc.seeds},
                      {"features", features},
                      {"feature_names", d.train.feature_names},
                      {"features_carry_heading", data::features_carry_heading(d.train.feature_names)},
                      {"n", d.train.n},
                      {"rate_hz", d.train.rate_hz},
                      {"split", d.train.info.value("split", Json())},
                      {"windows", {{"train", d.train.count}, {"test", d.test.count}}},
                      {"data", data_dir},
                      {"shared", {{"lr", train_json["lr"]}, {"epochs", train_json["epochs"]},
                                  {"batch_size", train_json["batch_size"]},
                                  {"share_lstm_hyperparameters", cc.share_lstm_hyperparameters}}},
                      {"mape_floor", eval_config.mape_floor},
                      {"training_mean_rel_deg", rad_to_deg(training.mean_rel)},
                      {"training_mean_wave_dir_deg", wrap360(rad_to_deg(training.mean_wave_dir))}};
  report.timings()["trials_train_s"] = run.run_train_s;
  report.finish();
  const Json results = out.to_report()["results"];
  io::write_file_atomic((fs::path(out_dir) / "compare.csv").string(), compare_csv(out.table));
  io::write_file_atomic((fs::path(out_dir) / "compare.md").string(), compare_markdown(out.table, results));
  report.write((fs::path(out_dir) / "compare.json").string());
  return out;
}

}  // namespace wavedir::experiment
