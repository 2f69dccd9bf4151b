#include "wavedir/experiment/trial_engine.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <spdlog/spdlog.h>

#include "wavedir/core/error.hpp"
#include "wavedir/core/json_text.hpp"
#include "wavedir/core/interrupt.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/core/text_file.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/output_plan.hpp"
#include "wavedir/io/report.hpp"

namespace wavedir::experiment {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// What is wrong with a finished trial's record, or "": a file edited by hand or damaged must not
// enter a table (an angular score of -5, a MAPE missing).
std::string trial_record_problem(const Json& j, const std::vector<MetricRange>& required) {
  if (!j.contains("id") || !j["id"].is_string()) return "no trial id";
  if (!j.contains("status") || (j["status"] != "ok" && j["status"] != "failed")) return "status is neither \"ok\" nor \"failed\"";
  if (j["status"] != "ok") return "";
  if (!j.contains("metrics") || !j["metrics"].is_object()) return "no metrics";
  const Json& m = j["metrics"];
  for (const auto& [key, value] : m.items())
    if (value.is_number() && !std::isfinite(value.get<double>())) return "metrics." + key + " is not finite";
  for (const auto& r : required) {
    if (!m.contains(r.key) || !m[r.key].is_number()) return "metrics." + r.key + " is missing";
    const double v = m[r.key].get<double>();
    if (v < r.lo || v > r.hi)
      return "metrics." + r.key + " is " + m[r.key].dump() + ", outside [" + Json(r.lo).dump() + ", " + Json(r.hi).dump() + "]";
  }
  return "";
}

std::optional<Json> read_trial(const std::string& path, const TrialEngineOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    auto j = parse_json_data(read_text_file(path, kReportTextMaxBytes, "trial file", TextFileRole::Data), path);  // a duplicate key is damage too: run it again
    if (j.value("format", "") != options.format || j.value("format_version", 0) != options.format_version)
      return std::nullopt;
    if (const auto problem = trial_record_problem(j, options.required_metrics); !problem.empty()) {
      spdlog::warn("{}: damaged trial file ({}), not used", path, problem);
      return std::nullopt;
    }
    return j;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    spdlog::warn("{}: unreadable trial file, running it again ({})", path, e.what());
    return std::nullopt;
  }
}

Json trial_record(const TrialSpec& spec, const std::string& hash, const TrialOutcome& outcome,
                  const TrialEngineOptions& options) {
  Json record = outcome.extra;
  record["format"] = options.format;
  record["format_version"] = options.format_version;
  record["id"] = spec.id;
  record["group"] = spec.group;
  record["seed"] = spec.seed;
  record["config_hash"] = hash;
  record["sections"] = spec.sections;
  record["status"] = outcome.ok ? "ok" : "failed";
  record["error"] = outcome.ok ? Json() : Json(outcome.error);
  record["metrics"] = outcome.ok ? outcome.metrics : Json::object();
  record["timings"] = outcome.ok ? outcome.timings : Json::object();
  record["created_at"] = io::utc_now_iso8601();
  return io::sanitized(record);
}

}  // namespace

std::string trial_hash(const TrialSpec& spec, const TrialEngineOptions& options) {
  return sha256_hex(io::canonical_dump(Json{{"format", options.format},
                                            {"format_version", options.format_version},
                                            {"sections", spec.sections},
                                            {"seed", spec.seed},
                                            {"data_hash", spec.data_hash}}));
}

std::string plan_hash(const std::vector<TrialSpec>& specs, const TrialEngineOptions& options) {
  Json list = Json::array();
  for (const auto& spec : specs) list.push_back({spec.id, trial_hash(spec, options)});
  return sha256_hex(io::canonical_dump(list));
}

std::vector<int> shard_assignment(const std::vector<TrialSpec>& specs, int shard_count) {
  if (shard_count < 1) throw ConfigError("shard count " + std::to_string(shard_count) + ": expected N >= 1");
  std::vector<std::size_t> order(specs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return specs[a].cost > specs[b].cost; });
  const std::size_t n = static_cast<std::size_t>(shard_count);
  const std::size_t room = (specs.size() + n - 1) / n;  // at most ceil(M / N) trials per shard
  std::vector<double> load(n, 0.0);
  std::vector<std::size_t> count(n, 0);
  std::vector<int> out(specs.size(), 1);
  for (const std::size_t i : order) {
    std::size_t best = n;
    for (std::size_t k = 0; k < n; ++k)
      if (count[k] < room && (best == n || load[k] < load[best])) best = k;
    out[i] = static_cast<int>(best) + 1;
    load[best] += std::max(0.0, specs[i].cost);
    ++count[best];
  }
  return out;
}

Json spec_to_json(const TrialSpec& spec) {
  return {{"id", spec.id},     {"group", spec.group}, {"sections", spec.sections}, {"seed", spec.seed},
          {"cost", spec.cost}, {"work", spec.work},   {"data", spec.data},         {"data_hash", spec.data_hash}};
}

TrialSpec spec_from_json(const Json& j) {
  for (const char* k : {"id", "group", "sections", "seed", "cost", "work", "data", "data_hash"})
    if (!j.is_object() || !j.contains(k)) throw DataError(std::string("trial plan entry without \"") + k + "\"");
  TrialSpec spec;
  try {
    spec.id = j.at("id").get<std::string>();
    spec.group = j.at("group").get<std::string>();
    spec.sections = j.at("sections");
    spec.seed = j.at("seed").get<std::uint64_t>();
    spec.cost = j.at("cost").get<double>();
    spec.work = j.at("work").get<std::int64_t>();
    spec.data = j.at("data").get<std::string>();
    spec.data_hash = j.at("data_hash").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw DataError("trial plan entry " + j.value("id", std::string("?")) + ": " + e.what());
  }
  return spec;
}

TrialEngineResult collect_trials(const std::vector<TrialSpec>& specs, const TrialEngineOptions& options,
                        const std::vector<std::string>& source_dirs) {
  TrialEngineResult out;
  // Every trial found before the first is written: a missing one writes nothing.
  for (const auto& spec : specs) {
    TrialResult t;
    t.spec = spec;
    t.hash = trial_hash(spec, options);
    t.path = (fs::path(options.trials_dir) / (spec.id + ".json")).string();
    bool found = false;
    for (const auto& dir : source_dirs) {
      auto rec = read_trial((fs::path(dir) / (spec.id + ".json")).string(), options);
      if (!rec || rec->value("config_hash", "") != t.hash) continue;
      t.record = std::move(*rec);
      found = true;
      break;
    }
    if (!found) {
      std::string dirs;
      for (const auto& d : source_dirs) dirs += (dirs.empty() ? "" : ", ") + d;
      throw DataError(options.name + ": trial " + spec.id + " is in none of " + dirs +
                      " with its hash (a shard that did not finish, or of another run)");
    }
    t.reused = true;
    ++out.reused;
    out.trials.push_back(std::move(t));
  }
  std::error_code ec;
  fs::create_directories(options.trials_dir, ec);
  if (ec) throw DataError(options.trials_dir + ": cannot create the output folder (" + ec.message() + ")");
  for (const auto& t : out.trials) {
    throw_if_interrupted();
    io::write_file_atomic(t.path, t.record.dump(2) + "\n");
  }
  return out;
}

TrialEngineResult run_trials(const std::vector<TrialSpec>& all_specs, const TrialEngineOptions& options, const RunTrial& run_trial,
                    const TrialEngineCallbacks& callbacks) {
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count)
    throw ConfigError("shard " + std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count) +
                      ": expected K/N with 1 <= K <= N");
  std::set<std::string> ids;
  for (const auto& spec : all_specs)
    if (!ids.insert(spec.id).second) throw ConfigError(options.name + ": two trials named '" + spec.id + "'");
  const auto shards = shard_assignment(all_specs, options.shard_count);
  TrialEngineResult out;
  for (std::size_t i = 0; i < all_specs.size(); ++i) {
    const auto& spec = all_specs[i];
    if (shards[i] != options.shard_index) continue;
    TrialResult t;
    t.spec = spec;
    t.hash = trial_hash(spec, options);
    t.path = (fs::path(options.trials_dir) / (spec.id + ".json")).string();
    t.spec.state_path = (fs::path(options.trials_dir) / (spec.id + ".resume")).string();
    out.trials.push_back(std::move(t));
  }

  // Finished trials from an earlier run.
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < out.trials.size(); ++i) {
    auto& t = out.trials[i];
    if (auto rec = read_trial(t.path, options)) {
      if (rec->value("config_hash", "") == t.hash) {
        t.record = std::move(*rec);
        t.reused = true;
        ++out.reused;
        continue;
      }
      spdlog::info("{}: {}: its config or data changed since it ran; running it again", options.name, t.spec.id);
    }
    pending.push_back(i);
  }
  // The costliest first, so that the last trials to finish are short.
  std::stable_sort(pending.begin(), pending.end(),
                   [&](std::size_t a, std::size_t b) { return out.trials[a].spec.cost > out.trials[b].spec.cost; });
  std::error_code ec;
  fs::create_directories(options.trials_dir, ec);
  if (ec) throw DataError(options.trials_dir + ": cannot create the output folder (" + ec.message() + ")");
  io::remove_stale_temporaries(options.trials_dir, true);  // trial files of runs killed while writing
  spdlog::info("{}: {} trials: {} to run, {} reused, {} job(s)", options.name, out.trials.size(), pending.size(), out.reused,
               options.jobs);

  std::mutex mu;
  std::size_t done = 0;
  std::int64_t work_done = 0, work_total = 0;
  for (const auto& t : out.trials) {
    work_total += t.spec.work;
    if (t.reused) work_done += t.spec.work;
  }
  if (callbacks.on_work) callbacks.on_work(work_done, work_total);
  if (callbacks.on_trial)
    for (const auto& t : out.trials)
      if (t.reused) callbacks.on_trial(++done, out.trials.size(), t.spec.id, true);

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  auto worker = [&] {
    while (!stop.load()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size()) return;
      auto& t = out.trials[pending[k]];
      try {
        throw_if_interrupted();
        std::int64_t reported = 0;  // work of this trial counted so far
        const auto unit_done = [&] {
          std::lock_guard<std::mutex> lock(mu);
          ++reported;
          ++work_done;
          if (callbacks.on_work) callbacks.on_work(work_done, work_total);
        };
        Json record = trial_record(t.spec, t.hash, run_trial(t.spec, unit_done), options);
        io::write_file_atomic(t.path, record.dump(2) + "\n");
        std::error_code removed;
        fs::remove(t.spec.state_path, removed);  // the trial file supersedes its training state
        std::lock_guard<std::mutex> lock(mu);
        work_done += t.spec.work - reported;  // stopped early or failed: the rest of its work
        if (callbacks.on_work && t.spec.work != reported) callbacks.on_work(work_done, work_total);
        t.record = std::move(record);
        ++out.run;
        if (callbacks.on_finished) callbacks.on_finished(t);
        if (callbacks.on_trial) callbacks.on_trial(++done, out.trials.size(), t.spec.id, false);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        stop.store(true);
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.jobs)), pending.size());
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t j = 0; j < threads; ++j) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

}  // namespace wavedir::experiment
