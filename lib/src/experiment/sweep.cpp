#include "wavedir/experiment/sweep.hpp"

#include "sweep_outputs.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include <spdlog/spdlog.h>

#include "wavedir/core/error.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/core/json_text.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/core/text_file.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/experiment/scored_trial.hpp"
#include "wavedir/experiment/sweep_halving.hpp"
#include "wavedir/experiment/sweep_params.hpp"
#include "wavedir/experiment/trial_front_end.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/output_plan.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/metrics/metric_table.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// "003-n=10-hidden=20-layers=1-lr=0.001": the grid index keeps it unique, the values make it
// readable; only file-name-safe characters.
std::string point_id(const SweepPoint& point, const std::vector<std::string>& varied) {
  char index[32];
  std::snprintf(index, sizeof index, "%03zu", point.index);
  std::string id = index;
  for (const auto& key : varied) {
    const std::string name = key.substr(key.rfind('.') + 1);
    const Json& v = point.params.at(key);
    std::string text = v.is_string() ? v.get<std::string>() : v.dump();
    for (char& c : text)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    id += "-" + name + "=" + text;
  }
  if (id.size() > 120) id = id.substr(0, 120);
  return id;
}

// One window set of the sweep: windowed in memory when a trial first needs it (the window
// folder's sets are there from the start); the entries exist before the trials start, each with
// its own lock.
struct WindowSetEntry {
  std::string hash;
  std::string dir;  // the window folder (--data); none for a set windowed in memory
  Json section;
  std::mutex mu;
  bool loaded = false;
  data::WindowSet train, test;
};

const WindowSetEntry& window_set(WindowSetEntry& e, const std::vector<std::string>& inputs) {
  std::lock_guard<std::mutex> lock(e.mu);
  if (!e.loaded) {
    spdlog::info("sweep: windowing {} logs for window set {} (n = {})", inputs.size(), e.hash.substr(0, 16),
                 e.section.value("n", 0));
    auto result = data::make_windows(inputs, data::window_binder().read(e.section));
    // As `wavedir window` records it: what a trained model carries on to its checkpoint.
    result.train.info["window_config"] = e.section;
    result.test.info["window_config"] = e.section;
    check_window_pair(result.train, result.test, "window set " + e.hash.substr(0, 16));
    e.train = std::move(result.train);
    e.test = std::move(result.test);
    e.loaded = true;
  }
  return e;
}

// A configuration of the plan: what its row shows besides the aggregate.
Json configuration_info(const std::string& id, const SweepPoint& point, const Json& model_config, std::int64_t parameters) {
  return {{"id", id}, {"index", point.index}, {"params", point.params}, {"model", sweep_model(model_config, parameters)}};
}

}  // namespace

SweepRun run_sweep(const Json& config, const SweepData& data, const std::string& out_dir, const SweepCallbacks& callbacks) {
  const bool from_logs = data.data_dir.empty();
  if (from_logs == data.inputs.empty()) throw ConfigError("sweep: give either a window folder (--data) or segmented logs (--input)");
  std::vector<const params::Section*> base = {&train::train_section(), &metrics::eval_section()};
  if (from_logs) base.insert(base.begin(), &data::window_section());
  const auto sc = read_sweep_config(config.value("sweep", Json::object()), {&data::window_section(),
                                                                                   &train::train_section(),
                                                                                   &metrics::eval_section()});
  for (const auto& axis : sc.grid)
    if (!from_logs && axis.key.rfind("window.", 0) == 0)
      throw ConfigError("/sweep/grid/" + axis.key + ": a window key needs the segmented logs (--input), not a window folder (--data)");
  const bool halving = sc.search == "halving";
  if (sc.rung_number() > 0 && !halving)
    throw ConfigError("/sweep/rung: a rung of successive halving; only with sweep.search \"halving\"");
  if (halving) {
    if (sc.shard_count > 1 && sc.rung_number() == 0)
      throw ConfigError("/sweep/shard: successive halving ranks every configuration at each rung, so its shards are "
                        "those of one rung: give the rung (--rung R, merged with `wavedir sweep merge --rung R`; "
                        "docs/sweep.md), or run every rung as one job with --jobs");
    for (const auto& axis : sc.grid)
      if (axis.key == "train.epochs")
        throw ConfigError("/sweep/grid/train.epochs: successive halving decides how long each configuration trains "
                          "(sweep.halving); give train.epochs, the last rung, in the train section");
  }
  // A shard of a rung writes its own folder in OUT (the CLI's output folder, sweep_output_dir);
  // OUT itself holds the merges' rung files and trials.
  const std::string dir = sweep_output_dir(config, out_dir);
  // Window sets an older wavedir was building when killed (SIGKILL) left ".tmp-<hash>-<pid>"
  // folders in OUT/windows/: removed here.
  if (from_logs) io::remove_stale_temp_folders((fs::path(dir) / "windows").string());
  const auto indices = sweep_indices(sc);  // each configuration made as the plan reaches it
  const std::vector<std::string> varied = varied_keys(sc);

  Json base_config = {{"train", params::with_defaults(train::train_section(), config.value("train", Json::object()))},
                      {"eval", params::with_defaults(metrics::eval_section(), config.value("eval", Json::object()))}};
  if (from_logs) base_config["window"] = params::with_defaults(data::window_section(), config.value("window", Json::object()));
  const int epochs = base_config["train"].at("epochs").get<int>();
  if (halving) {
    const auto rungs = halving_rungs(sc.halving, epochs);  // min_epochs above train.epochs: refused before any work
    if (static_cast<std::size_t>(sc.rung_number()) > rungs.size())
      throw ConfigError("/sweep/rung: " + std::to_string(sc.rung_number()) + " is out of range: this halving has " +
                        std::to_string(rungs.size()) + " rung(s)");
  }

  // What determines the data: the window folder's files, or the logs (hashed once).
  SweepRun out;
  auto& report = out.report;
  std::map<std::string, std::unique_ptr<WindowSetEntry>> sets;
  std::unique_ptr<WindowFolder> folder;
  std::string inputs_hash;
  if (from_logs) {
    Json shas = Json::array();
    for (const auto& p : data.inputs) {
      if (!fs::is_regular_file(p)) throw DataError(p + ": no such file");
      const std::string sha = sha256_file_hex(p);
      shas.push_back(sha);
      report.add_input_hashed(p, sha);
    }
    inputs_hash = io::canonical_dump(shas);
  } else {
    folder = std::make_unique<WindowFolder>(load_window_folder(data.data_dir));
    report.add_input_hashed(folder->train_path, folder->train_sha, folder->train.count);
    report.add_input_hashed(folder->test_path, folder->test_sha, folder->test.count);
  }
  const std::string folder_hash =
      folder ? sha256_hex(io::canonical_dump(Json{{"train_sha256", folder->train_sha}, {"test_sha256", folder->test_sha}})) : "";

  // The plan: every configuration's model checked (ConfigError naming it) before any work.
  std::vector<TrialSpec> specs;
  Json configurations = Json::array();
  for (const std::size_t index : indices) {
    throw_if_interrupted();  // a large plan takes seconds: Ctrl-C must not wait for it
    const SweepPoint point = sweep_point(sc, index);
    const std::string id = point_id(point, varied);
    const Json cfg = apply_point(base_config, point);
    Json train = cfg["train"];
    train["threads"] = 1;
    std::string data_hash, data_name;
    std::int64_t features = 0, steps = 0, count = 1;
    if (from_logs) {
      const Json window = cfg["window"];
      const auto wc = data::window_binder().read(window);
      const std::string hash = sha256_hex(io::canonical_dump(
          Json{{"window", window}, {"inputs", inputs_hash}, {"feature_definition_version", data::kFeatureDefinitionVersion}}));
      if (!sets.count(hash)) {
        auto e = std::make_unique<WindowSetEntry>();
        e->hash = hash;
        e->section = window;
        sets[hash] = std::move(e);
      }
      data_hash = hash;
      data_name = "window set " + hash.substr(0, 16);
      features = static_cast<std::int64_t>(data::resolve_features(window.at("features"), "/window/features").size());
      steps = wc.n - 1;
    } else {
      data_hash = folder_hash;
      data_name = data.data_dir;
      features = folder->train.features;
      steps = folder->train.steps;
      count = folder->train.count;
    }
    // The trial's cost: per window when the count is not known yet (the logs are not windowed).
    ModelProbe probe;
    try {
      probe = probe_model(train, features, steps, count);
    } catch (const ConfigError& e) {
      throw ConfigError("sweep configuration " + id + " (" + point.params.dump() + "): " + e.what());
    }
    configurations.push_back(configuration_info(id, point, probe.model_config, probe.parameters));
    Json sections = {{"train", train}, {"eval", cfg["eval"]}};
    if (from_logs) sections["window"] = cfg["window"];
    add_seed_trials(specs, id, sections, sc.seeds, probe, data_name, data_hash);
  }
  if (folder) {
    auto e = std::make_unique<WindowSetEntry>();
    e->hash = folder_hash;
    e->dir = data.data_dir;
    e->train = std::move(folder->train);
    e->test = std::move(folder->test);
    e->loaded = true;
    sets[folder_hash] = std::move(e);
  }
  spdlog::info("sweep: {} configurations x {} seeds, shard {}/{}, {} window set(s)", indices.size(), sc.seeds.size(),
               sc.shard_index, sc.shard_count, sets.size());

  const auto options =
      front_end_options("sweep", dir, kSweepTrialFormat, kSweepTrialFormatVersion, sc.jobs, sc.shard_index, sc.shard_count);
  metrics::eval_binder().read_checked(base_config["eval"], "eval config");  // validated before any work
  const auto run_one = [&](const TrialSpec& spec, const TrialContinuation& continuation,
                           const std::function<void()>& epoch_done) {
    const auto& set = window_set(*sets.at(spec.data_hash), data.inputs);
    return run_scored_trial(spec, config, set.train, set.test, epoch_done, continuation);
  };
  TrialEngineResult run;
  Json halving_results;
  if (halving) {
    auto h = sc.rung_number() > 0 ? run_halving_rung(specs, sc.halving, epochs, sc.rung_number(), out_dir, plan_hash(specs, options), options,
                                            run_one, callbacks)
                         : run_halving(specs, sc.halving, epochs, options, run_one, callbacks);
    run = std::move(h.trials);
    halving_results = {{"min_epochs", sc.halving.min_epochs}, {"eta", sc.halving.eta},   {"metric", sc.halving.metric},
                       {"epochs", epochs},                    {"rungs", h.rungs},        {"epochs_reached", h.epochs_reached}};
    if (sc.rung_number() > 0) halving_results["rung"] = sc.rung_number();
  } else {
    run = run_scored_trials(
        specs, options,
        [&](const TrialSpec& spec, const std::function<void()>& epoch_done) { return run_one(spec, {}, epoch_done); },
        callbacks);
  }

  Json window_sets = Json::array();
  for (const auto& [hash, e] : sets) {
    window_sets.push_back({{"hash", hash}, {"n", e->loaded ? Json(e->train.n) : Json()}});
    if (!e->dir.empty()) window_sets.back()["dir"] = e->dir;
  }
  Json plan = Json::array();
  for (const auto& s : specs) plan.push_back(spec_to_json(s));
  report.set_config(config);
  report.set_threads(sc.jobs);
  Json results_base = {{"search", sc.search},
                       {"varied", varied},
                       {"configurations", configurations},
                       {"seeds", sc.seeds},
                       {"shard", std::to_string(sc.shard_index) + "/" + std::to_string(sc.shard_count)},
                       {"plan_hash", plan_hash(specs, options)},
                       {"plan", plan},
                       {"data", from_logs ? Json(data.inputs) : Json(data.data_dir)},
                       {"window_sets", window_sets}};
  if (halving) results_base["halving"] = halving_results;
  write_sweep_outputs(out, run, results_base, dir);
  return out;
}

SweepRun merge_sweeps(const std::string& out_dir, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw ConfigError("sweep merge: no shard output given");
  std::vector<Json> shards;
  for (const auto& dir : shard_dirs) {
    const std::string path = (fs::path(dir) / "sweep.json").string();
    Json j = read_sweep_report(dir);
    if (!shards.empty() && j["results"]["plan_hash"] != shards.front()["results"]["plan_hash"])
      throw ConfigError(path + ": a shard of another sweep (plan hash " + j["results"]["plan_hash"].get<std::string>().substr(0, 12) +
                        ", " + shard_dirs.front() + " has " +
                        shards.front()["results"]["plan_hash"].get<std::string>().substr(0, 12) +
                        "): shards merge only when their config, grid, seeds and data are the same");
    shards.push_back(std::move(j));
  }
  const Json& first = shards.front();
  if (first["results"].contains("halving")) {
    const Json& h = first["results"]["halving"];
    throw ConfigError(shard_dirs.front() + "/sweep.json: a successive-halving sweep" +
                      (h.contains("rung") ? ", a shard of rung " + h["rung"].dump() + ": merge its rung with `wavedir sweep merge --rung " +
                                                h["rung"].dump() + " --out OUT`"
                                          : std::string(" run as one job: nothing to merge")));
  }
  std::vector<TrialSpec> specs;
  for (const auto& s : first["results"]["plan"]) specs.push_back(spec_from_json(s));
  const int jobs = first.value("threads", 1);
  const auto options = front_end_options("sweep", out_dir, kSweepTrialFormat, kSweepTrialFormatVersion, jobs);
  if (plan_hash(specs, options) != first["results"]["plan_hash"])
    throw DataError(shard_dirs.front() + "/sweep.json: its plan does not match its plan hash (edited by hand?)");
  std::vector<std::string> trial_dirs;
  for (const auto& dir : shard_dirs) trial_dirs.push_back((fs::path(dir) / "trials").string());
  const auto run = collect_trials(specs, options, trial_dirs);

  SweepRun out;
  start_merge_report(out.report, first);
  Json results_base = first["results"];
  for (const char* k : {"table", "best", "trials", "trained", "reused"}) results_base.erase(k);
  results_base["shard"] = "1/1";
  results_base["merged_from"] = shard_dirs;
  write_sweep_outputs(out, run, results_base, out_dir);
  return out;
}

}  // namespace wavedir::experiment
