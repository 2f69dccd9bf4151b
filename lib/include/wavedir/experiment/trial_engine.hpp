#pragma once
// The trial engine under `wavedir compare` and `wavedir sweep`: what every experiment that
// runs many seeded trainings shares, with no knowledge of what a trial trains.
//
// A front end plans TrialSpecs (an id, the resolved config sections that determine the trial,
// a seed, a cost estimate, the content hash of its data) and supplies how to run one trial.
// The engine
//   - hashes each trial (its format, sections, seed and data hash) and reuses a finished trial
//     whose file DIR/<id>.json holds the same hash, so a rerun resumes where it stopped;
//   - runs the other trials on `jobs` workers, one thread each, costliest first (the results do
//     not depend on the order or on `jobs`: each trial is seeded on its own);
//   - writes each finished trial atomically at once, so Ctrl-C (wavedir::Interrupted, rethrown
//     after the running trials stop) keeps every finished one;
//   - reports progress and each finished trial through callbacks: what a trial's metrics and
//     timings mean (its log line, a row's aggregate) is the front end's (trial_front_end.hpp).
// A trial file: {format, format_version, id, group, seed, config_hash, sections, status
// ("ok" | "failed"), error, metrics, timings, ..., created_at}; RunTrial fills in the rest.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::experiment {

struct TrialSpec {
  std::string id;             // unique, file-name safe: the file DIR/<id>.json
  std::string group;          // the row this trial is aggregated into
  nlohmann::json sections;    // the resolved sections that determine the trial: {"train": ..., "eval": ...}
  std::uint64_t seed = 0;
  double cost = 0.0;          // any unit, for scheduling only
  std::int64_t work = 0;      // progress units (epochs) of the whole trial
  // Which data the front end runs it on (compare: the window folder; sweep: one window set per
  // distinct window section), and the hash of what determines that data (the windows' sha256,
  // or for data the front end builds, its section and inputs' hashes): a change reruns the trial.
  std::string data;
  std::string data_hash;
  // Set by the engine, not part of the hash: where an interrupted trial keeps its training state
  // (DIR/<id>.resume) so that a rerun continues it mid-trial; removed once the trial file is written.
  std::string state_path;
};

// The outcome of one trial: the trial file without the engine's fields. `metrics` and
// `timings` are objects; everything else the front end wants in the file goes in `extra`.
struct TrialOutcome {
  bool ok = true;
  std::string error;          // when !ok: why (a DataError of the trial, e.g. a non-finite loss)
  nlohmann::json metrics = nlohmann::json::object();
  nlohmann::json timings = nlohmann::json::object();
  nlohmann::json extra = nlohmann::json::object();
};

// Runs one trial. `work_done()` after each progress unit (epoch). Returns the outcome; a
// DataError that depends only on the trial's config should be returned as !ok, not thrown:
// anything thrown stops the whole run and is rethrown by run_trials.
using RunTrial = std::function<TrialOutcome(const TrialSpec& spec, const std::function<void()>& work_done)>;

// A metric's valid range, inclusive: {"angular_score_deg", 0, 180}.
struct MetricRange {
  std::string key;
  double lo, hi;
};

struct TrialEngineOptions {
  std::string name = "trials";   // log prefix: "compare"
  std::string trials_dir;        // where DIR/<id>.json live (created on the first run)
  std::string format;            // the trial files' "format": "wavedir.compare.trial"
  int format_version = 1;        // bump when a trial file's content changes meaning
  int jobs = 1;
  // Only the trials of shard K of N (shard_assignment) are run (sweep --shard K/N); a run
  // without a shard over the same folder reuses every shard's files, and collect_trials gathers
  // them from several folders.
  int shard_index = 1, shard_count = 1;
  // Metrics a finished trial's file must hold, each a finite number in its range; a file
  // without them (or with a non-finite metric) is damaged: a run trains the trial again, a
  // merge refuses it. Every metric present must be finite whatever this holds.
  std::vector<MetricRange> required_metrics;
};

struct TrialResult {
  TrialSpec spec;
  std::string hash;
  std::string path;
  nlohmann::json record;  // the trial file's content
  bool reused = false;
};

struct TrialEngineCallbacks {
  // After each trial (run or reused): trials done so far, total, its id, reused. Under a lock.
  std::function<void(std::size_t done, std::size_t total, const std::string& id, bool reused)> on_trial;
  // After each unit of work of any trial: done and total over all trials (a reused trial counts
  // all its work). Under the same lock.
  std::function<void(std::int64_t done, std::int64_t total)> on_work;
  // After each trial run now (not reused), its file written: for its log line. Under the same
  // lock, before on_trial.
  std::function<void(const TrialResult& trial)> on_finished;
};

struct TrialEngineResult {
  std::vector<TrialResult> trials;  // plan order
  std::size_t run = 0, reused = 0;
};

// The content hash of a trial (sha256 over its format, sections, seed and data hash).
std::string trial_hash(const TrialSpec& spec, const TrialEngineOptions& options);

// The hash of a whole plan (every trial's id and hash, in plan order): two shards belong to the
// same run exactly when their plans hash the same.
std::string plan_hash(const std::vector<TrialSpec>& specs, const TrialEngineOptions& options);

// The shard (1..shard_count) of every trial of the plan: deterministic, the trial counts of two
// shards differ by at most one, and the cost is balanced greedily (the costliest trial first,
// ties in plan order, each to the least loaded shard that still has room).
std::vector<int> shard_assignment(const std::vector<TrialSpec>& specs, int shard_count);

// A spec as JSON and back ({id, group, sections, seed, cost, work, data, data_hash}), so that a
// run's output can carry its plan (sweep merge re-plans nothing). from_json throws DataError
// naming the missing field.
nlohmann::json spec_to_json(const TrialSpec& spec);
TrialSpec spec_from_json(const nlohmann::json& j);

// Plans, resumes, runs and writes the trials. Specs are validated first (distinct ids; ConfigError).
// Throws what a trial throws (the first, after the other workers stopped), Interrupted on Ctrl-C.
TrialEngineResult run_trials(const std::vector<TrialSpec>& specs, const TrialEngineOptions& options, const RunTrial& run_trial,
                    const TrialEngineCallbacks& callbacks = {});

// The finished trials of `specs` (all shards) gathered from the trial folders `source_dirs`
// (each shard's DIR of options.trials_dir) and copied into options.trials_dir: each trial file
// is taken from the first folder where its hash matches. DataError naming the trial and the
// folders when one is missing or none matches (a shard not run, or of another plan), before
// any file is written or options.trials_dir created.
TrialEngineResult collect_trials(const std::vector<TrialSpec>& specs, const TrialEngineOptions& options,
                        const std::vector<std::string>& source_dirs);

}  // namespace wavedir::experiment
