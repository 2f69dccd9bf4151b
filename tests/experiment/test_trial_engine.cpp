// The trial engine alone, with a fake trial: hashing and resuming, the costliest-first order,
// shards, failures; and the front end's aggregate of a group over seeds (trial_front_end.hpp).
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <mutex>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/experiment/trial_engine.hpp"
#include "wavedir/experiment/trial_front_end.hpp"
#include "wavedir/io/atomic_file.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace wavedir::experiment;
using wavedir::test::TempDir;

namespace {

// Two groups x three seeds; group "big" costs more than "small".
std::vector<TrialSpec> specs() {
  std::vector<TrialSpec> out;
  for (const std::string group : {"small", "big"})
    for (std::uint64_t seed : {0, 1, 2}) {
      TrialSpec t;
      t.id = group + "-seed" + std::to_string(seed);
      t.group = group;
      t.seed = seed;
      t.sections = {{"train", {{"lr", 0.1}, {"seed", seed}}}};
      t.cost = group == "big" ? 10.0 : 1.0;
      t.work = 2;
      t.data = "memory";
      t.data_hash = "abc";
      out.push_back(t);
    }
  return out;
}

TrialEngineOptions options(const TempDir& dir, int jobs = 1) {
  TrialEngineOptions o;
  o.name = "test";
  o.trials_dir = dir.file("trials");
  o.format = "wavedir.test.trial";
  o.format_version = 1;
  o.jobs = jobs;
  return o;
}

// A trial whose metric is its seed plus the group's offset; records the order of the calls.
struct FakeTrials {
  std::mutex mu;
  std::vector<std::string> calls;
  RunTrial fn() {
    return [this](const TrialSpec& spec, const std::function<void()>& work_done) {
      {
        std::lock_guard<std::mutex> lock(mu);
        calls.push_back(spec.id);
      }
      work_done();
      work_done();
      TrialOutcome out;
      out.metrics = {{"angular_score_deg", double(spec.seed) + (spec.group == "big" ? 10.0 : 0.0)}};
      out.timings = {{"train_s", 0.5}};
      out.extra = {{"note", "fake"}};
      return out;
    };
  }
};

}  // namespace

TEST_CASE("the engine runs the costliest trials first and writes one file per trial", "[trial_engine]") {
  TempDir dir;
  FakeTrials fake;
  std::int64_t last_done = 0, total = 0;
  TrialEngineCallbacks callbacks;
  callbacks.on_work = [&](std::int64_t done, std::int64_t t) {
    last_done = done;
    total = t;
  };
  std::vector<std::string> finished;  // the log callback: each trial run, its file written
  callbacks.on_finished = [&](const TrialResult& t) {
    CHECK(fs::exists(t.path));
    CHECK(t.record["status"] == "ok");
    finished.push_back(t.spec.id);
  };
  const auto run = run_trials(specs(), options(dir), fake.fn(), callbacks);
  CHECK(finished.size() == 6);
  CHECK(run.run == 6);
  CHECK(run.reused == 0);
  CHECK(trials_train_s(run) == Approx(3.0));  // the trials run now
  CHECK(total == 12);
  CHECK(last_done == 12);
  REQUIRE(fake.calls.size() == 6);
  CHECK(fake.calls[0] == "big-seed0");  // costliest first, plan order among equals
  CHECK(fake.calls[3] == "small-seed0");
  CHECK(run.trials[0].spec.id == "small-seed0");  // results stay in plan order
  const auto record = Json::parse(wavedir::io::read_file(dir.file("trials/big-seed1.json")));
  CHECK(record["format"] == "wavedir.test.trial");
  CHECK(record["status"] == "ok");
  CHECK(record["config_hash"] == trial_hash(specs()[4], options(dir)));
  CHECK(record["metrics"]["angular_score_deg"] == 11.0);
  CHECK(record["timings"]["train_s"] == 0.5);
  CHECK(record["note"] == "fake");
  CHECK(record["sections"] == specs()[4].sections);
}

TEST_CASE("a rerun reuses the trials whose file holds the same hash", "[trial_engine]") {
  TempDir dir;
  FakeTrials first;
  run_trials(specs(), options(dir), first.fn());
  FakeTrials second;
  auto changed = specs();
  changed[1].sections["train"]["lr"] = 0.2;  // small-seed1 changes
  changed[5].data_hash = "def";              // big-seed2's data changes
  std::size_t finished = 0;  // reused trials are not logged as finished
  TrialEngineCallbacks callbacks;
  callbacks.on_finished = [&](const TrialResult&) { ++finished; };
  const auto run = run_trials(changed, options(dir), second.fn(), callbacks);
  CHECK(finished == 2);
  CHECK(run.reused == 4);
  CHECK(run.run == 2);
  CHECK(second.calls.size() == 2);
  CHECK(run.trials[0].reused);
  CHECK_FALSE(run.trials[1].reused);
  // A new format version makes every file stale.
  auto v2 = options(dir);
  v2.format_version = 2;
  FakeTrials third;
  CHECK(run_trials(specs(), v2, third.fn()).run == 6);
}

TEST_CASE("the number of jobs does not change the results", "[trial_engine]") {
  TempDir a, b;
  FakeTrials one, two;
  const auto r1 = run_trials(specs(), options(a, 1), one.fn());
  const auto r2 = run_trials(specs(), options(b, 3), two.fn());
  for (std::size_t k = 0; k < r1.trials.size(); ++k) {
    CHECK(r1.trials[k].record["metrics"] == r2.trials[k].record["metrics"]);
    CHECK(r1.trials[k].hash == r2.trials[k].hash);
  }
}

TEST_CASE("shards split the plan and a merge run reuses every shard's trials", "[trial_engine]") {
  TempDir dir;
  auto o = options(dir);
  o.shard_count = 2;
  for (int k : {1, 2}) {
    o.shard_index = k;
    FakeTrials fake;
    const auto run = run_trials(specs(), o, fake.fn());
    CHECK(run.trials.size() == 3);
    CHECK(run.run == 3);
  }
  FakeTrials merge;
  const auto all = run_trials(specs(), options(dir), merge.fn());
  CHECK(all.reused == 6);
  CHECK(merge.calls.empty());
  o.shard_index = 3;
  CHECK_THROWS_AS(run_trials(specs(), o, merge.fn()), wavedir::ConfigError);
}

TEST_CASE("a failed trial is kept apart, and a thrown error stops the run", "[trial_engine]") {
  TempDir dir;
  const RunTrial failing = [](const TrialSpec& spec, const std::function<void()>&) {
    TrialOutcome out;
    if (spec.id == "small-seed1") {
      out.ok = false;
      out.error = "non-finite loss";
    } else {
      out.metrics = {{"angular_score_deg", double(spec.seed)}};
      out.timings = {{"train_s", 1.0}};
    }
    return out;
  };
  const auto run = run_trials(specs(), options(dir), failing);
  const auto row = to_json(aggregate_row(run, "small"));
  CHECK(row["trials_ok"] == 2);
  CHECK(row["seeds"] == Json::array({0, 1, 2}));
  CHECK(row["failed"] == Json::array({{{"seed", 1}, {"error", "non-finite loss"}}}));
  CHECK(row["metrics"]["angular_score_deg"]["values"] == Json::array({0.0, 2.0}));
  CHECK(row["metrics"]["angular_score_deg"]["mean"] == 1.0);
  CHECK(row["timings"]["train_s"]["mean"] == 1.0);

  TempDir other;
  const RunTrial throwing = [](const TrialSpec& spec, const std::function<void()>&) -> TrialOutcome {
    if (spec.id == "big-seed1") throw wavedir::DataError("disk full");
    return {};
  };
  CHECK_THROWS_WITH(run_trials(specs(), options(other), throwing), "disk full");
  CHECK(fs::exists(other.file("trials/big-seed0.json")));  // finished before the failure
  CHECK_FALSE(fs::exists(other.file("trials/big-seed1.json")));
  std::vector<TrialSpec> twice = specs();
  twice[1].id = twice[0].id;
  CHECK_THROWS_WITH(run_trials(twice, options(other), throwing), Catch::Contains("two trials named 'small-seed0'"));
}
