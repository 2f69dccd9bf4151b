// Successive halving across jobs (docs/sweep.md "Halving on a cluster"): each rung sharded
// (`wavedir sweep --rung R --shard K/N --out OUT` trains into OUT/rung-R/shard-K), then merged
// (`wavedir sweep merge --rung R --out OUT` ranks it as the one-process run does and writes
// OUT/rung-R.json, the next rung's configurations; the last merge writes the table).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "sweep_outputs.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/json_text.hpp"
#include "wavedir/core/text_file.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/experiment/sweep.hpp"
#include "wavedir/experiment/sweep_halving.hpp"
#include "wavedir/experiment/sweep_params.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr const char* kRungFormat = "wavedir.sweep.rung";
constexpr int kRungFormatVersion = 1;

std::string rung_file(const std::string& out_dir, int rung) {
  return (fs::path(out_dir) / ("rung-" + std::to_string(rung) + ".json")).string();
}

std::string trials_of(const std::string& dir) { return (fs::path(dir) / "trials").string(); }

// Rung R + 1 (a shard or the merge) needs the merge of rung R.
void require_rung_file(const std::string& out_dir, int rung) {
  const std::string path = rung_file(out_dir, rung);
  if (rung >= 1 && !fs::is_regular_file(path))
    throw ConfigError(path + ": missing: rung " + std::to_string(rung + 1) + " trains the configurations the merge of rung " +
                      std::to_string(rung) + " kept; run `wavedir sweep merge --rung " + std::to_string(rung) + " --out " +
                      out_dir + "` first, once every shard of rung " + std::to_string(rung) + " has finished");
}

// OUT/rung-R.json, written by the merge of rung R, for rung R + 1.
Json read_rung_file(const std::string& out_dir, int rung, const std::string& plan_hash) {
  require_rung_file(out_dir, rung);
  const std::string path = rung_file(out_dir, rung);
  Json j;
  try {
    j = parse_json_data(read_text_file(path, kReportTextMaxBytes, "rung file", TextFileRole::Data), path);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw DataError(path + ": unreadable (" + std::string(e.what()) + ")");
  }
  if (j.value("format", "") != kRungFormat || j.value("rung", 0) != rung || !j.contains("kept") || !j.contains("rungs") ||
      !j.contains("epochs_reached"))
    throw DataError(path + ": not the rung file of `wavedir sweep merge --rung " + std::to_string(rung) + "`");
  if (j.value("plan_hash", "") != plan_hash)
    throw ConfigError(path + ": the merge of another sweep (plan hash " + j.value("plan_hash", "").substr(0, 12) +
                      ", this one's " + plan_hash.substr(0, 12) +
                      "): a rung continues only the rungs of the same config, grid, seeds and data");
  return j;
}

void check_rung_number(int rung, const std::vector<int>& rungs, const std::string& what) {
  if (rung >= 1 && static_cast<std::size_t>(rung) <= rungs.size()) return;
  std::string list;
  for (const int e : rungs) list += (list.empty() ? "" : ", ") + std::to_string(e);
  throw ConfigError(what + ": rung " + std::to_string(rung) + " is out of range: this halving has " +
                    std::to_string(rungs.size()) + " rung(s), 1 to " + std::to_string(rungs.size()) + " (epochs " + list +
                    ")");
}

std::vector<std::string> kept_of(const Json& rung_record, const HalvingPlan& plan, const std::string& path) {
  std::vector<std::string> kept;
  for (const auto& id : rung_record.at("kept")) {
    if (!id.is_string() || !plan.by_group.count(id.get<std::string>()))
      throw DataError(path + ": kept names " + id.dump() + ", not a configuration of this plan");
    kept.push_back(id.get<std::string>());
  }
  if (kept.empty()) throw DataError(path + ": no configuration kept (the merge of the last rung?)");
  return kept;
}

// The pause state a kept trial continues from, put where the next rung's shards read it (a hard
// link where the file system allows, else a copy; renamed into place).
bool place_pause_state(const std::vector<std::string>& from_dirs, const std::string& name, const std::string& to_dir) {
  for (const auto& dir : from_dirs) {
    const fs::path from = fs::path(dir) / name;
    if (!fs::is_regular_file(from)) continue;
    const fs::path to = fs::path(to_dir) / name;
    const fs::path tmp = fs::path(to_dir) / ("." + name + "." + std::to_string(::getpid()) + ".link.tmp");
    std::error_code ec;
    fs::remove(tmp, ec);
    fs::create_hard_link(from, tmp, ec);
    if (ec) {
      io::write_file_atomic(to.string(), io::read_file(from.string()));
      return true;
    }
    fs::rename(tmp, to, ec);
    if (ec) {
      fs::remove(tmp, ec);
      throw DataError(to.string() + ": cannot place the pause state (" + ec.message() + ")");
    }
    return true;
  }
  return false;
}

void remove_pause_states(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& f : fs::directory_iterator(dir, ec))
    if (f.path().extension() == ".pause") fs::remove(f.path(), ec);
}

// OUT/rung-R/shard-K folders, by K.
std::vector<std::string> shard_folders(const std::string& out_dir, int rung) {
  const fs::path dir = fs::path(out_dir) / ("rung-" + std::to_string(rung));
  std::vector<std::pair<long, std::string>> found;
  std::error_code ec;
  static const std::regex re("^shard-([0-9]{1,6})$");
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      std::smatch m;
      const std::string name = e.path().filename().string();
      if (e.is_directory() && std::regex_match(name, m, re)) found.push_back({std::stol(m[1]), e.path().string()});
    }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

}  // namespace

std::string rung_shard_dir(const std::string& out_dir, int rung, int shard) {
  return (fs::path(out_dir) / ("rung-" + std::to_string(rung)) / ("shard-" + std::to_string(shard))).string();
}

std::string sweep_output_dir(const Json& config, const std::string& out_dir) {
  const Json sweep = config.value("sweep", Json::object());
  const int rung = sweep.value("rung", 0);
  if (rung <= 0) return out_dir;
  return rung_shard_dir(out_dir, rung, parse_shard(sweep.value("shard", std::string("1/1"))).first);
}

HalvingRun run_halving_rung(const std::vector<TrialSpec>& specs, const SweepHalving& halving, int epochs, int rung,
                            const std::string& out_dir, const std::string& plan_hash, const TrialEngineOptions& options,
                            const RunRungTrial& run_trial, const TrialCallbacks& callbacks) {
  const HalvingPlan plan = halving_plan(specs, halving, epochs);
  check_rung_number(rung, plan.rungs, "/sweep/rung");
  HalvingRun out;
  std::vector<std::string> alive = plan.order;
  if (rung > 1) {
    const Json previous = read_rung_file(out_dir, rung - 1, plan_hash);
    alive = kept_of(previous, plan, rung_file(out_dir, rung - 1));
    out.rungs = previous.at("rungs");
    for (auto it = previous["epochs_reached"].begin(); it != previous["epochs_reached"].end(); ++it)
      out.epochs_reached[it.key()] = it.value().get<int>();
  }
  const int rung_epochs = plan.rungs[static_cast<std::size_t>(rung - 1)];
  // The previous rung's pause states are the merge's (OUT/trials); this rung's stay in the shard.
  const RungTrials trials =
      rung_trials(plan, static_cast<std::size_t>(rung - 1), alive, trials_of(out_dir), options.trials_dir);
  spdlog::info("sweep: halving rung {} of {} ({} epochs): {} configurations, shard {}/{}", rung, plan.rungs.size(),
               rung_epochs, alive.size(), options.shard_index, options.shard_count);
  out.trials = run_scored_trials(
      trials.specs, options,
      [&](const TrialSpec& spec, const std::function<void()>& epoch_done) {
        return run_trial(spec, trials.continuation.at(spec.id), epoch_done);
      },
      callbacks);
  for (const auto& group : alive) out.epochs_reached[group] = rung_epochs;
  out.rungs.push_back({{"epochs", rung_epochs}, {"configurations", alive.size()}, {"kept", Json::array()}});
  return out;
}

SweepRun merge_sweep_rung(const std::string& out_dir, int rung, const std::vector<std::string>& given_shards) {
  if (rung < 1) throw ConfigError("sweep merge --rung " + std::to_string(rung) + ": rungs count from 1");
  require_rung_file(out_dir, rung - 1);
  const std::vector<std::string> shard_dirs = given_shards.empty() ? shard_folders(out_dir, rung) : given_shards;
  if (shard_dirs.empty())
    throw ConfigError(rung_shard_dir(out_dir, rung, 1) + ": no shard of rung " + std::to_string(rung) +
                      " (run `wavedir sweep ... --rung " + std::to_string(rung) + " --shard K/N --out " + out_dir + "` first)");
  // Every shard's report: the same plan, this rung. A discovered folder without one is a shard
  // that did not finish: its finished trials still count, a missing one fails below.
  std::vector<Json> reports;
  std::string first_dir;
  for (const auto& dir : shard_dirs) {
    if (given_shards.empty() && !fs::is_regular_file(fs::path(dir) / "sweep.json")) continue;
    Json j = read_sweep_report(dir);
    const std::string path = (fs::path(dir) / "sweep.json").string();
    const Json& h = j["results"].value("halving", Json());
    if (!h.is_object())
      throw ConfigError(path + ": not a shard of successive halving (sweep.search \"halving\" with --rung)");
    if (!h.contains("rung"))
      throw ConfigError(path + ": a successive-halving sweep run in one job, not a shard of rung " + std::to_string(rung));
    if (h["rung"] != rung)
      throw ConfigError(path + ": a shard of rung " + h["rung"].dump() + ", not of rung " + std::to_string(rung));
    if (!reports.empty() && j["results"]["plan_hash"] != reports.front()["results"]["plan_hash"])
      throw ConfigError(path + ": a shard of another sweep (plan hash " + j["results"]["plan_hash"].get<std::string>().substr(0, 12) +
                        ", " + first_dir + " has " + reports.front()["results"]["plan_hash"].get<std::string>().substr(0, 12) +
                        "): shards merge only when their config, grid, seeds and data are the same");
    if (reports.empty()) first_dir = dir;
    reports.push_back(std::move(j));
  }
  if (reports.empty())
    throw DataError(shard_dirs.front() + ": no shard of rung " + std::to_string(rung) + " finished (no sweep.json)");
  const Json& first = reports.front();
  const std::string hash = first["results"]["plan_hash"].get<std::string>();
  std::vector<TrialSpec> specs;
  for (const auto& s : first["results"]["plan"]) specs.push_back(spec_from_json(s));
  const auto options = front_end_options("sweep", out_dir, kSweepTrialFormat, kSweepTrialFormatVersion, first.value("threads", 1));
  if (plan_hash(specs, options) != hash)
    throw DataError(first_dir + "/sweep.json: its plan does not match its plan hash (edited by hand?)");
  const Json& hj = first["results"]["halving"];
  SweepHalving halving;
  halving.min_epochs = hj.at("min_epochs").get<int>();
  halving.eta = hj.at("eta").get<int>();
  halving.metric = hj.at("metric").get<std::string>();
  const HalvingPlan plan = halving_plan(specs, halving, hj.at("epochs").get<int>());
  check_rung_number(rung, plan.rungs, "sweep merge --rung");

  std::vector<std::string> alive = plan.order;
  Json history = Json::array();
  Json reached = Json::object();
  if (rung > 1) {
    const Json previous = read_rung_file(out_dir, rung - 1, hash);
    alive = kept_of(previous, plan, rung_file(out_dir, rung - 1));
    history = previous.at("rungs");
    reached = previous.at("epochs_reached");
  }
  const std::size_t r = static_cast<std::size_t>(rung - 1);
  const int rung_epochs = plan.rungs[r];
  const bool final_rung = r + 1 == plan.rungs.size();
  std::vector<std::string> trial_dirs;
  for (const auto& dir : shard_dirs) trial_dirs.push_back(trials_of(dir));
  // The rung's trials copied into OUT/trials beside the earlier rungs', as one process leaves them.
  const auto collected = collect_trials(rung_trials(plan, r, alive, "", "").specs, options, trial_dirs);
  std::map<std::string, std::vector<TrialResult>> by_group;
  for (const auto& t : collected.trials) by_group[t.spec.group].push_back(t);
  for (const auto& group : alive) reached[group] = rung_epochs;
  const std::vector<std::string> kept = final_rung ? std::vector<std::string>{} : rung_survivors(alive, by_group, halving);
  history.push_back({{"epochs", rung_epochs}, {"configurations", alive.size()}, {"kept", kept}});
  for (const auto& group : kept)
    for (const TrialSpec* base : plan.by_group.at(group)) {
      const std::string name = pause_file_name(base->id, rung_epochs);
      // As in one process, a missing pause state only means training that trial from the start.
      if (!place_pause_state(trial_dirs, name, options.trials_dir))
        spdlog::warn("sweep merge: {} is in none of the shards of rung {}: rung {} trains {} from the start", name, rung,
                     rung + 1, base->id);
    }
  const Json rung_json = {{"format", kRungFormat},
                          {"format_version", kRungFormatVersion},
                          {"rung", rung},
                          {"rung_count", plan.rungs.size()},
                          {"epochs", rung_epochs},
                          {"plan_hash", hash},
                          {"halving", {{"min_epochs", halving.min_epochs}, {"eta", halving.eta}, {"metric", halving.metric},
                                       {"epochs", plan.epochs}}},
                          {"rungs", history},
                          {"epochs_reached", reached},
                          {"kept", kept},
                          {"merged_from", shard_dirs}};
  io::write_file_atomic(rung_file(out_dir, rung), rung_json.dump(2) + "\n");
  SweepRun out;
  start_merge_report(out.report, first);
  if (!final_rung) {
    spdlog::info("sweep merge: rung {} of {} ({} epochs): {} of {} configurations go on to rung {}", rung, plan.rungs.size(),
                 rung_epochs, kept.size(), alive.size(), rung + 1);
    out.report.results() = rung_json;
    return out;
  }

  // The last rung: every configuration's trials at the last rung it reached, from OUT/trials.
  std::vector<TrialSpec> last;
  for (const auto& group : plan.order) {
    const int e = reached.at(group).get<int>();
    const auto at = std::find(plan.rungs.begin(), plan.rungs.end(), e);
    if (at == plan.rungs.end()) throw DataError(rung_file(out_dir, rung) + ": " + group + " reached no rung of this plan");
    for (auto& s : rung_trials(plan, static_cast<std::size_t>(at - plan.rungs.begin()), {group}, "", "").specs)
      last.push_back(std::move(s));
  }
  const auto run = collect_trials(last, options, {options.trials_dir});
  Json results_base = first["results"];
  for (const char* k : {"table", "best", "trials", "trained", "reused"}) results_base.erase(k);
  results_base["shard"] = "1/1";
  results_base["halving"] = {{"min_epochs", halving.min_epochs}, {"eta", halving.eta}, {"metric", halving.metric},
                             {"epochs", plan.epochs}, {"rungs", history}, {"epochs_reached", reached}};
  Json merged = Json::array();
  for (int k = 1; k <= rung; ++k) merged.push_back((fs::path(out_dir) / ("rung-" + std::to_string(k))).string());
  results_base["merged_from"] = merged;
  // A shard names the n of the window sets it built; rung 1's shards built them all.
  for (const auto& dir : shard_folders(out_dir, 1)) {
    if (!fs::is_regular_file(fs::path(dir) / "sweep.json")) continue;
    const Json sets = read_sweep_report(dir)["results"].value("window_sets", Json::array());
    for (auto& set : results_base["window_sets"])
      for (const auto& built : sets)
        if (set["n"].is_null() && built.value("hash", "") == set.value("hash", "") && !built["n"].is_null()) set["n"] = built["n"];
  }
  write_sweep_outputs(out, run, results_base, out_dir);
  // Done: no rung continues, so no pause state is needed (every rung's trial file is kept).
  remove_pause_states(options.trials_dir);
  for (int k = 1; k <= rung; ++k)
    for (const auto& dir : shard_folders(out_dir, k)) remove_pause_states(trials_of(dir));
  return out;
}

Json sweep_plan_summary(const Json& config) {
  const auto sc = read_sweep_config(config.value("sweep", Json::object()),
                                    {&data::window_section(), &train::train_section(), &metrics::eval_section()});
  const std::size_t configurations = sweep_indices(sc).size();
  const std::size_t seeds = sc.seeds.size();
  Json out = {{"search", sc.search},
              {"configurations", configurations},
              {"seeds", seeds},
              {"trials", configurations * seeds}};
  if (sc.search != "halving") return out;
  const Json train = params::with_defaults(train::train_section(), config.value("train", Json::object()));
  const auto rungs = halving_rungs(sc.halving, train.at("epochs").get<int>());
  // At most: a rung keeps fewer when fewer than its share have an ok trial.
  std::size_t n = configurations;
  out["rungs"] = Json::array();
  for (std::size_t r = 0; r < rungs.size(); ++r) {
    out["rungs"].push_back({{"rung", r + 1}, {"epochs", rungs[r]}, {"configurations", n}, {"trials", n * seeds}});
    n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(static_cast<double>(n) / sc.halving.eta)));
  }
  return out;
}

}  // namespace wavedir::experiment
