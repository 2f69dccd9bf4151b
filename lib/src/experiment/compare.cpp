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

std::string feature_set_name(const std::vector<std::string>& names) {
  if (names == data::paper_features()) return "paper";
  if (names == data::body_features()) return "body";
  return "custom (" + std::to_string(names.size()) + " features)";
}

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

ComparePlan plan_compare(const CompareConfig& cc, const Json& train_json, const Json& eval_json, const WindowFolder& d,
                         const std::string& data_dir) {
  ComparePlan plan;
  const std::string data_hash =
      sha256_hex(io::canonical_dump(Json{{"train_sha256", d.train_sha}, {"test_sha256", d.test_sha}}));
  for (std::size_t m = 0; m < cc.models.size(); ++m) {
    const auto& model = cc.models[m];
    const Json train = model_train_section(train_json, model);
    ModelProbe probe;
    try {
      probe = probe_model(train, d.train.features, d.train.steps, d.train.count);
    } catch (const ConfigError& e) {
      throw ConfigError("/compare/models/" + std::to_string(m) + " (" + model.key + "): " + e.what());
    }
    plan.parameters.push_back(probe.parameters);
    add_seed_trials(plan.trials, model.key, {{"train", train}, {"eval", eval_json}}, cc.seeds, probe, data_dir, data_hash);
  }
  return plan;
}

TableRow model_row(const CompareModel& model, const TrialEngineResult& run, std::int64_t probe_parameters, const std::string& features) {
  TableRow row = aggregate_row(run, model.key);
  // The trained model's config and size (what a trial recorded), else the probe's size.
  Json model_config = model.model;
  Json parameters = probe_parameters;
  if (const auto trial = last_ok_trial(run, model.key); trial && !trial->model.is_null()) {
    model_config = trial->model;
    parameters = trial->model.value("parameters", parameters);
  }
  CompareRowInfo info;
  info.key = model.key;
  info.label = model.label;
  info.type = model.model.at("type").get<std::string>();
  info.features = features;
  if (model.lr) info.overrides["lr"] = *model.lr;
  if (model.epochs) info.overrides["epochs"] = *model.epochs;
  if (model.batch_size) info.overrides["batch_size"] = *model.batch_size;
  row.compare = info;
  row.model = row_model(model_config, parameters);
  return row;
}

TableRow baseline_row(const std::string& key, const std::string& label, const std::string& features, const metrics::Evaluation& e,
                      const std::string& note) {
  TableRow row;
  CompareRowInfo info;
  info.key = key;
  info.label = label;
  info.type = key;
  info.training_free = true;
  info.features = features;
  info.note = note;
  row.compare = info;
  row.model = {{"parameters", 0}};
  for (const auto& m : metrics::metrics_at(metrics::MetricLevel::Seeds)) {
    const Json v = e.metrics.value(m.key, Json());
    Stat stat = v.is_number() ? stat_of({v.get<double>()}) : stat_of({});
    stat.std_null_reason = "training-free: no seeds";
    row.metrics[m.key] = stat;
  }
  return row;
}

}  // namespace

std::string trial_file_name(const std::string& key, std::uint64_t seed) { return key + "-seed" + std::to_string(seed) + ".json"; }

CompareRun run_compare(const std::string& data_dir, const Json& config, const std::string& out_dir, const CompareCallbacks& callbacks) {
  CompareRun out;
  const Json train_json = params::with_defaults(train::train_section(), config.value("train", Json::object()));
  const Json eval_json = params::with_defaults(metrics::eval_section(), config.value("eval", Json::object()));
  const auto cc = read_compare_config(config.value("compare", Json::object()), train_json);
  const auto eval_config = metrics::eval_binder().read_checked(eval_json, "eval config");
  const auto d = load_window_folder(data_dir);
  const std::string features = feature_set_name(d.train.feature_names);
  const auto plan = plan_compare(cc, train_json, eval_json, d, data_dir);
  spdlog::info("compare: {} models x {} seeds on {} training / {} test windows ({} features)", cc.models.size(),
               cc.seeds.size(), d.train.count, d.test.count, features);

  std::map<std::string, const CompareModel*> by_key;
  for (const auto& m : cc.models) by_key[m.key] = &m;
  const auto options = front_end_options("compare", out_dir, kTrialFormat, kTrialFormatVersion, cc.jobs);
  const auto run = run_scored_trials(
      plan.trials, options,
      [&](const TrialSpec& spec, const std::function<void()>& epoch_done) {
        ScoredTrial trial = run_scored_trial(spec, config, d.train, d.test, epoch_done);
        const auto& model = *by_key.at(spec.group);
        trial.labels = TrialLabels{model.key, model.label, model.model.at("type").get<std::string>()};
        return trial;
      },
      callbacks);
  out.trained = run.run;
  out.reused = run.reused;

  // One row per model (mean and sample std over the seeds), then the training-free rows.
  for (std::size_t m = 0; m < cc.models.size(); ++m)
    out.rows.push_back(model_row(cc.models[m], run, plan.parameters[m], features));
  const auto training = training_directions(d.train);
  const auto baselines = evaluate_baselines(window_samples(d.test), training, eval_config);
  out.rows.push_back(baseline_row("constant", "Constant predictor (training mean)", "none", baselines.constant,
                                   "the circular mean of the training relative direction for every window: the bar a model "
                                   "must beat to have learned anything about the direction"));
  out.rows.push_back(baseline_row("heading_shortcut", "Heading shortcut", "yaw", baselines.heading_shortcut,
                                   "wrap(yaw - training mean wave direction): with a fixed wave direction the heading alone "
                                   "gives the target, so for the \"paper\" features (which contain the heading) it is a "
                                   "ceiling a model can reach without learning waves, not a bar to beat"));

  out.table = to_json(out.rows);
  auto& report = out.report;
  report.set_config(config);
  report.add_input_hashed(d.train_path, d.train_sha, d.train.count);
  report.add_input_hashed(d.test_path, d.test_sha, d.test.count);
  report.set_threads(cc.jobs);
  report.results() = {{"table", out.table},
                      {"trials", trial_list(run, out_dir)},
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
  write_outputs(report, run, out_dir, "compare", [&](const Json&) { return compare_csv(out.rows); },
                [&](const Json& results) { return compare_markdown(out.rows, results); });
  return out;
}

}  // namespace wavedir::experiment
