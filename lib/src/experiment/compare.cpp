#include "wavedir/experiment/compare.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/compare_params.hpp"
#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/models/model.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr const char* kTrialFormat = "wavedir.compare.trial";
constexpr int kTrialFormatVersion = 1;
// The metrics a row aggregates over seeds (keys of metrics::Evaluation::metrics).
const char* const kRowMetrics[] = {"mape_pct", "angular_score_deg", "mae_deg", "median_abs_err_deg", "mape_floored_fraction"};

struct Trial {
  std::size_t model = 0;  // index into CompareConfig::models
  std::uint64_t seed = 0;
  std::string name;       // "<key>-seed<k>"
  std::string path;       // OUTDIR/trials/<name>.json
  Json train;             // the trial's train section
  std::string hash;
  Json record;            // the trial file's content once finished
  bool reused = false;
  int epochs = 0;         // the trial's train.epochs, for progress
};

std::string feature_set_name(const std::vector<std::string>& names) {
  if (names == data::paper_features()) return "paper";
  if (names == data::body_features()) return "body";
  return "custom (" + std::to_string(names.size()) + " features)";
}

Json model_hyperparameters(const Json& model_config) {
  Json h = Json::object();
  for (auto it = model_config.begin(); it != model_config.end(); ++it)
    if (it.key() != "type" && it.key() != "features" && it.key() != "steps") h[it.key()] = it.value();
  return h;
}

std::optional<Json> read_trial(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    auto j = Json::parse(io::read_file(path));
    if (j.value("format", "") != kTrialFormat || j.value("format_version", 0) != kTrialFormatVersion) return std::nullopt;
    return j;
  } catch (const std::exception& e) {
    spdlog::warn("{}: unreadable trial file, training it again ({})", path, e.what());
    return std::nullopt;
  }
}

// Trains and scores one trial; the record for its file.
Json run_trial(const Trial& trial, const CompareModel& model, const Json& config, const data::WindowSet& train_set,
               const data::WindowSet& test_set, const metrics::EvalConfig& eval_config,
               const std::function<void()>& epoch_done) {
  Json trial_config = {{"train", trial.train}};
  for (const char* s : {"clean", "segment"})
    if (config.contains(s)) trial_config[s] = config[s];
  Json record = {{"format", kTrialFormat},
                 {"format_version", kTrialFormatVersion},
                 {"key", model.key},
                 {"label", model.label},
                 {"type", model.model.at("type")},
                 {"seed", trial.seed},
                 {"config_hash", trial.hash},
                 {"train", trial.train},
                 {"test_windows", test_set.count}};
  try {
    train::TrainCallbacks train_callbacks;
    train_callbacks.on_epoch = [&](const train::EpochStats&) { epoch_done(); };
    auto run = run_train(trial_config, train_set, train_callbacks);
    const auto samples = predict_samples(*run.model, test_set);
    const auto evaluation = metrics::evaluate(samples, eval_config);
    record["status"] = "ok";
    record["error"] = nullptr;
    record["metrics"] = evaluation.metrics;
    record["parameters"] = run.model->num_params();
    record["model"] = run.model->config();
    record["train_s"] = run.result.seconds;
    record["windows_per_s"] = run.results["windows_per_s"];
    record["final_train_loss"] = run.results["final_train_loss"];
    record["train_windows"] = run.result.train_windows;
    record["val_windows"] = run.result.val_windows;
    record["epochs_run"] = run.result.history.size();
  } catch (const DataError& e) {
    // Deterministic for the trial's config (a non-finite loss, a set that does not fit): a row
    // with null metrics and the reason, not a failed comparison.
    record["status"] = "failed";
    record["error"] = e.what();
  }
  record["created_at"] = io::utc_now_iso8601();
  return io::sanitized(record);
}

Json stat_json(const std::vector<double>& values) {
  const auto ms = mean_std(values);
  Json j = {{"mean", ms.mean ? Json(*ms.mean) : Json()}, {"std", ms.std ? Json(*ms.std) : Json()}, {"values", values}};
  if (!ms.mean) j["null_reason"] = "no trial produced this value";
  else if (!ms.std) j["std_null_reason"] = "fewer than two values";
  return j;
}

Json baseline_row(const std::string& key, const std::string& label, const std::string& features, const metrics::Evaluation& e,
                  const std::string& note) {
  Json row = {{"key", key}, {"label", label}, {"type", key}, {"training_free", true}, {"features", features},
              {"seeds", Json::array()}, {"trials_ok", 0}, {"parameters", 0}, {"note", note}};
  for (const char* m : kRowMetrics) {
    const Json v = e.metrics.value(m, Json());
    row[m] = v.is_number() ? stat_json({v.get<double>()}) : stat_json({});
    row[m].erase("std_null_reason");
    row[m]["std_null_reason"] = "training-free: no seeds";
  }
  row["train_s"] = nullptr;
  row["windows_per_s"] = nullptr;
  return row;
}

std::string fixed(const Json& v, int decimals) {
  if (!v.is_number()) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v.get<double>());
  return buf;
}

std::string grouped(double x) {  // 12,345
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", std::round(x));
  std::string s = buf, out;
  const std::size_t start = (!s.empty() && s[0] == '-') ? 1 : 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > start && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string mean_pm_std(const Json& stat, int decimals) {
  if (!stat.is_object() || !stat["mean"].is_number()) return "–";
  std::string s = fixed(stat["mean"], decimals);
  if (stat["std"].is_number()) s += " ± " + fixed(stat["std"], decimals);
  return s;
}

std::string csv_cell(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

Json stat_field(const Json& row, const char* metric, const char* field) {
  if (!row.contains(metric) || !row[metric].is_object()) return Json();
  return row[metric].value(field, Json());
}

std::string hyper_text(const Json& row) {
  std::string s;
  if (row.contains("model") && row["model"].is_object())
    for (auto it = row["model"].begin(); it != row["model"].end(); ++it)
      s += (s.empty() ? "" : ", ") + it.key() + " " + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
  for (const char* k : {"lr", "epochs", "batch_size"})
    if (row.contains("overrides") && row["overrides"].contains(k))
      s += (s.empty() ? "" : ", ") + std::string(k) + " " + row["overrides"][k].dump();
  return s.empty() ? "–" : s;
}

}  // namespace

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd out;
  out.count = values.size();
  if (values.empty()) return out;
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  out.mean = mean;
  if (values.size() >= 2) {
    double ss = 0.0;
    for (double v : values) ss += (v - mean) * (v - mean);
    out.std = std::sqrt(ss / static_cast<double>(values.size() - 1));
  }
  return out;
}

std::string trial_file_name(const std::string& key, std::uint64_t seed) { return key + "-seed" + std::to_string(seed) + ".json"; }

CompareRun run_compare(const std::string& data_dir, const Json& config, const std::string& out_dir, const CompareCallbacks& callbacks) {
  const auto started = std::chrono::steady_clock::now();
  const Json train_json = params::with_defaults(train::train_section(), config.value("train", Json::object()));
  const Json eval_json = params::with_defaults(metrics::eval_section(), config.value("eval", Json::object()));
  const auto cc = compare_config_from_json(config.value("compare", Json::object()), train_json);
  const auto eval_config = metrics::eval_config_from_json(eval_json);

  // The windows.
  const std::string train_path = (fs::path(data_dir) / "train.safetensors").string();
  const std::string test_path = (fs::path(data_dir) / "test.safetensors").string();
  for (const auto& p : {train_path, test_path})
    if (!fs::is_regular_file(p)) throw DataError(p + ": missing (the folder must be written by `wavedir window`)");
  const auto train_set = data::load_windows(train_path);
  const auto test_set = data::load_windows(test_path);
  if (train_set.feature_names != test_set.feature_names || train_set.n != test_set.n)
    throw DataError(data_dir + ": train.safetensors and test.safetensors differ in their features or n");
  if (train_set.count == 0) throw DataError(train_path + ": no training window");
  if (test_set.count == 0) throw DataError(test_path + ": no test window");
  const std::string train_sha = sha256_file_hex(train_path), test_sha = sha256_file_hex(test_path);
  const std::string features = feature_set_name(train_set.feature_names);

  // Plan every trial and check every model before any training.
  std::vector<Trial> trials;
  std::vector<std::int64_t> param_counts(cc.models.size(), 0);
  std::vector<double> cost(cc.models.size(), 0.0);
  std::vector<int> epochs(cc.models.size(), 0);  // forward multiply-adds of a trial, for scheduling
  for (std::size_t m = 0; m < cc.models.size(); ++m) {
    const auto& model = cc.models[m];
    const std::string where = "/compare/models/" + std::to_string(m) + " (" + model.key + ")";
    Json train = train_json;
    train["model"] = model.model;
    if (model.lr) train["lr"] = *model.lr;
    if (model.epochs) train["epochs"] = *model.epochs;
    if (model.batch_size) train["batch_size"] = *model.batch_size;
    train["threads"] = 1;  // parallelism is across trials
    try {
      const auto tc = train::train_config_from_json(train);
      const auto probe = models::make_model<float>(train::model_config(tc, train_set.features, train_set.steps), 0);
      param_counts[m] = probe->num_params();
      epochs[m] = tc.epochs;
      cost[m] = probe->macs_per_window() * double(tc.epochs) * double(train_set.count);
    } catch (const ConfigError& e) {
      throw ConfigError(where + ": " + e.what());
    }
    for (const auto seed : cc.seeds) {
      Trial t;
      t.model = m;
      t.seed = seed;
      t.name = model.key + "-seed" + std::to_string(seed);
      t.path = (fs::path(out_dir) / "trials" / trial_file_name(model.key, seed)).string();
      t.train = train;
      t.train["seed"] = seed;
      t.epochs = epochs[m];
      t.hash = sha256_hex(io::canonical_dump(Json{{"format", kTrialFormat},
                                                  {"format_version", kTrialFormatVersion},
                                                  {"train", t.train},
                                                  {"eval", eval_json},
                                                  {"windows", {{"train_sha256", train_sha}, {"test_sha256", test_sha}}}}));
      trials.push_back(std::move(t));
    }
  }

  // Finished trials from an earlier run.
  std::vector<std::size_t> pending;
  CompareRun out;
  std::size_t done = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    auto& t = trials[i];
    if (auto rec = read_trial(t.path)) {
      if (rec->value("config_hash", "") == t.hash) {
        t.record = std::move(*rec);
        t.reused = true;
        ++out.reused;
        continue;
      }
      spdlog::info("compare: {}: its config or windows changed since it ran; training it again", t.name);
    }
    pending.push_back(i);
  }
  // The costliest trials first, so that the last ones to finish are short (the results do not
  // depend on the order: each trial is seeded on its own).
  std::stable_sort(pending.begin(), pending.end(),
                   [&](std::size_t a, std::size_t b) { return cost[trials[a].model] > cost[trials[b].model]; });
  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "trials", ec);
  if (ec) throw DataError(out_dir + ": cannot create the output folder (" + ec.message() + ")");
  spdlog::info("compare: {} models x {} seeds on {} training / {} test windows ({} features); {} to train, {} reused, {} job(s)",
               cc.models.size(), cc.seeds.size(), train_set.count, test_set.count, features, pending.size(), out.reused,
               cc.jobs);
  std::mutex mu;
  std::int64_t epochs_done = 0, epochs_total = 0;
  for (const auto& t : trials) {
    epochs_total += t.epochs;
    if (t.reused) epochs_done += t.epochs;
  }
  if (callbacks.on_epoch) callbacks.on_epoch(epochs_done, epochs_total);
  if (callbacks.on_trial)
    for (const auto& t : trials)
      if (t.reused) callbacks.on_trial(++done, trials.size(), t.name, true);

  // The pending trials on `jobs` threads, each trial on one.
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  auto worker = [&] {
    while (!stop.load()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size()) return;
      auto& t = trials[pending[k]];
      try {
        throw_if_interrupted();
        int reported = 0;  // epochs of this trial counted so far
        const auto epoch_done = [&] {
          std::lock_guard<std::mutex> lock(mu);
          ++reported;
          ++epochs_done;
          if (callbacks.on_epoch) callbacks.on_epoch(epochs_done, epochs_total);
        };
        Json record = run_trial(t, cc.models[t.model], config, train_set, test_set, eval_config, epoch_done);
        io::write_file_atomic(t.path, record.dump(2) + "\n");
        std::lock_guard<std::mutex> lock(mu);
        epochs_done += t.epochs - reported;  // stopped early or failed: the rest of its epochs
        if (callbacks.on_epoch && t.epochs != reported) callbacks.on_epoch(epochs_done, epochs_total);
        t.record = std::move(record);
        ++out.trained;
        if (t.record["status"] == "ok") {
          const auto& mj = t.record["metrics"];
          auto metric = [&](const char* k) { return mj.contains(k) && mj[k].is_number() ? mj[k].get<double>() : NAN; };
          spdlog::info("compare: {} in {:.1f} s: angular score {:.3f} deg, MAPE {:.2f} %", t.name, t.record["train_s"].get<double>(),
                       metric("angular_score_deg"), metric("mape_pct"));
        }
        else
          spdlog::warn("compare: {} failed: {}", t.name, t.record["error"].get<std::string>());
        if (callbacks.on_trial) callbacks.on_trial(++done, trials.size(), t.name, false);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        stop.store(true);
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(cc.jobs), pending.size());
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t j = 0; j < threads; ++j) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);

  // The table: one row per model (mean and sample std over the seeds), then the training-free rows.
  Json table = Json::array();
  double trials_train_s = 0.0;
  for (std::size_t m = 0; m < cc.models.size(); ++m) {
    const auto& model = cc.models[m];
    std::map<std::string, std::vector<double>> values;
    std::vector<double> train_s, wps;
    Json failed = Json::array(), model_config = model.model;
    std::int64_t parameters = param_counts[m];
    int ok = 0;
    for (const auto& t : trials) {
      if (t.model != m) continue;
      const auto& r = t.record;
      if (r.value("status", "") != "ok") {
        failed.push_back({{"seed", t.seed}, {"error", r.value("error", Json())}});
        continue;
      }
      ++ok;
      for (const char* k : kRowMetrics) {
        const Json v = r["metrics"].value(k, Json());
        if (v.is_number()) values[k].push_back(v.get<double>());
      }
      if (r["train_s"].is_number()) train_s.push_back(r["train_s"].get<double>());
      if (r["windows_per_s"].is_number()) wps.push_back(r["windows_per_s"].get<double>());
      if (!t.reused && r["train_s"].is_number()) trials_train_s += r["train_s"].get<double>();
      parameters = r.value("parameters", parameters);
      if (r.contains("model")) model_config = r["model"];
    }
    Json overrides = Json::object();
    if (model.lr) overrides["lr"] = *model.lr;
    if (model.epochs) overrides["epochs"] = *model.epochs;
    if (model.batch_size) overrides["batch_size"] = *model.batch_size;
    Json row = {{"key", model.key},
                {"label", model.label},
                {"type", model.model.at("type")},
                {"training_free", false},
                {"features", features},
                {"model", model_hyperparameters(model_config)},
                {"overrides", overrides},
                {"seeds", cc.seeds},
                {"trials_ok", ok},
                {"failed", failed},
                {"parameters", parameters},
                {"train_s", stat_json(train_s)},
                {"windows_per_s", stat_json(wps)}};
    for (const char* k : kRowMetrics) row[k] = stat_json(values[k]);
    table.push_back(row);
  }
  const auto training = training_directions(train_set);
  const auto baselines = evaluate_baselines(window_samples(test_set), training, eval_config);
  table.push_back(baseline_row("constant", "Constant predictor (training mean)", "none", baselines.constant,
                               "the circular mean of the training relative direction for every window: the bar a model "
                               "must beat to have learned anything about the direction"));
  table.push_back(baseline_row("heading_shortcut", "Heading shortcut", "yaw", baselines.heading_shortcut,
                               "wrap(yaw - training mean wave direction): with a fixed wave direction the heading alone "
                               "gives the target, so for the \"paper\" features (which contain the heading) it is a ceiling "
                               "a model can reach without learning waves, not a bar to beat"));
  out.table = table;

  // compare.json, .csv, .md.
  io::Report report("compare");
  report.set_config(config);
  report.add_input_hashed(train_path, train_sha, train_set.count);
  report.add_input_hashed(test_path, test_sha, test_set.count);
  report.set_threads(cc.jobs);
  Json trial_list = Json::array();
  for (const auto& t : trials)
    trial_list.push_back({{"trial", t.name}, {"file", fs::path(t.path).lexically_relative(out_dir).string()}, {"reused", t.reused},
                          {"config_hash", t.hash}, {"status", t.record.value("status", "")}});
  report.results() = {{"table", table},
                      {"trials", trial_list},
                      {"trained", out.trained},
                      {"reused", out.reused},
                      {"seeds", cc.seeds},
                      {"features", features},
                      {"feature_names", train_set.feature_names},
                      {"n", train_set.n},
                      {"rate_hz", train_set.rate_hz},
                      {"split", train_set.info.value("split", Json())},
                      {"windows", {{"train", train_set.count}, {"test", test_set.count}}},
                      {"data", data_dir},
                      {"shared", {{"lr", train_json["lr"]}, {"epochs", train_json["epochs"]},
                                  {"batch_size", train_json["batch_size"]},
                                  {"share_lstm_hyperparameters", cc.share_lstm_hyperparameters}}},
                      {"mape_floor", eval_config.mape_floor},
                      {"training_mean_rel_deg", rad_to_deg(training.mean_rel)},
                      {"training_mean_wave_dir_deg", wrap360(rad_to_deg(training.mean_wave_dir))}};
  report.timings()["trials_train_s"] = trials_train_s;
  report.timings()["total_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.report = report.to_json();
  const Json& results = out.report["results"];
  io::write_file_atomic((fs::path(out_dir) / "compare.csv").string(), compare_csv(table));
  io::write_file_atomic((fs::path(out_dir) / "compare.md").string(), compare_markdown(table, results));
  report.write((fs::path(out_dir) / "compare.json").string());
  return out;
}

std::string compare_csv(const Json& table) {
  std::string out =
      "key,label,type,training_free,features,seeds,trials_ok,mape_pct_mean,mape_pct_std,angular_score_deg_mean,"
      "angular_score_deg_std,mae_deg_mean,mae_deg_std,median_abs_err_deg_mean,median_abs_err_deg_std,parameters,"
      "train_s_mean,windows_per_s_mean\n";
  for (const auto& row : table) {
    std::vector<Json> cells = {row["key"], row["label"], row["type"], row["training_free"], row["features"],
                               Json(row["seeds"].size()), row["trials_ok"]};
    for (const char* m : {"mape_pct", "angular_score_deg", "mae_deg", "median_abs_err_deg"}) {
      cells.push_back(stat_field(row, m, "mean"));
      cells.push_back(stat_field(row, m, "std"));
    }
    cells.push_back(row["parameters"]);
    cells.push_back(stat_field(row, "train_s", "mean"));
    cells.push_back(stat_field(row, "windows_per_s", "mean"));
    std::string line;
    for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_cell(cells[i]);
    out += line + "\n";
  }
  return out;
}

std::string compare_markdown(const Json& table, const Json& context) {
  auto num = [](const Json& v) { return v.is_number() ? v.dump() : std::string("?"); };
  std::string seeds;
  for (const auto& s : context.value("seeds", Json::array())) seeds += (seeds.empty() ? "" : ", ") + s.dump();
  const Json split = context.value("split", Json());
  const Json shared = context.value("shared", Json::object());
  std::string out = "# Model comparison (`wavedir compare`)\n\n";
  out += "Windows `" + context.value("data", std::string("?")) + "`: features \"" + context.value("features", std::string("?")) +
         "\", split " + (split.is_object() ? split.value("method", std::string("?")) : std::string("?")) + ", n = " +
         num(context.value("n", Json())) + ", " + grouped(context["windows"].value("train", 0.0)) + " training / " +
         grouped(context["windows"].value("test", 0.0)) + " test windows. Shared: lr " + num(shared.value("lr", Json())) + ", " +
         num(shared.value("epochs", Json())) + " epochs, batch " + num(shared.value("batch_size", Json())) +
         " (a row's own values are listed with its hyperparameters). MAPE floor " + num(context.value("mape_floor", Json())) +
         ". Mean ± sample standard deviation over seeds " + seeds + "; training time and windows/s are means.\n\n";
  out += "| Model | MAPE (%) | Angular score (°) | MAE (°) | Parameters | Training time (s) | Windows/s | Seeds | Features | "
         "Hyperparameters |\n";
  out += "|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  for (const auto& row : table) {
    const bool free = row.value("training_free", false);
    std::string label = row.value("label", std::string("?"));
    if (free) label = "*" + label + (row["key"] == "heading_shortcut" ? "* †" : "*");
    std::string seeds_cell = free ? "–" : std::to_string(row.value("trials_ok", 0));
    if (!free && row["failed"].is_array() && !row["failed"].empty())
      seeds_cell += " (" + std::to_string(row["failed"].size()) + " failed)";
    out += "| " + label + " | " + mean_pm_std(row["mape_pct"], 2) + " | " + mean_pm_std(row["angular_score_deg"], 2) + " | " +
           mean_pm_std(row["mae_deg"], 2) + " | " + (free ? "–" : grouped(row.value("parameters", 0.0))) + " | " +
           (free ? "–" : fixed(stat_field(row, "train_s", "mean"), 1)) + " | " +
           (free ? "–" : (stat_field(row, "windows_per_s", "mean").is_number()
                              ? grouped(stat_field(row, "windows_per_s", "mean").get<double>())
                              : std::string("–"))) +
           " | " + seeds_cell + " | " + row.value("features", std::string("?")) + " | " + (free ? "–" : hyper_text(row)) + " |\n";
  }
  out +=
      "\nThe constant predictor gives every window the circular mean of the training relative direction: a model that does "
      "not beat it has learned nothing about the direction.\n\n"
      "† wrap(yaw - training mean wave direction). With a fixed wave direction, as in a pool, the heading alone gives the "
      "target: for the \"paper\" features, which contain the heading, this row is a ceiling a model can reach without "
      "learning anything about waves, not a bar to beat. The \"body\" features do not contain the heading.\n";
  bool any_failed = false;
  for (const auto& row : table)
    if (row.contains("failed") && row["failed"].is_array())
      for (const auto& f : row["failed"]) {
        if (!any_failed) out += "\nFailed trials (not in the means):\n\n";
        any_failed = true;
        out += "- " + row.value("key", std::string("?")) + " seed " + f["seed"].dump() + ": " +
               (f["error"].is_string() ? f["error"].get<std::string>() : std::string("?")) + "\n";
      }
  return out;
}

}  // namespace wavedir::experiment
