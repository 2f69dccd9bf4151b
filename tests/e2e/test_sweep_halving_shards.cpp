// End to end: successive halving across jobs (docs/sweep.md "Halving on a cluster"), by hand,
// without Slurm: every rung run as 3 shards into one OUT and merged with `sweep merge --rung`,
// against the one-process halving run of the same config (configs/sweep/smoke.json, 4 epochs,
// eta 2: rungs of 1, 2 and 4 epochs for 4, 2 and 1 configurations).
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "pool_small.hpp"
#include "run_command.hpp"
#include "run_ok.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;
using wavedir::test::pool_small_segments;
using wavedir::test::run_ok;
using wavedir::test::run_wavedir;
using wavedir::test::source_path;
using wavedir::test::TempDir;

namespace {

Json sweep_json(const std::string& out) { return Json::parse(wavedir::test::read_text(out + "/sweep.json")); }

// What a row holds besides its timings (which differ between any two runs).
Json row_facts(const Json& row) {
  Json r = row;
  r.erase("timings");
  return r;
}

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& f : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(f.path(), dir).string());
  return names;
}

}  // namespace

TEST_CASE("halving across jobs: sharded rungs merged by hand give the one-process table", "[e2e][sweep][halving]") {
  TempDir dir;
  const auto inputs = pool_small_segments(dir);
  const std::string halving = "sweep --config " + source_path("configs/sweep/smoke.json") + inputs +
                              " --set train.epochs=4 --set sweep.search=halving --set sweep.halving.eta=2";
  const Json one = run_ok(halving + " --out " + dir.file("one"));

  // The plan a submit script reads: 3 rungs, at most 4, 2 and 1 configurations.
  const Json plan = run_ok(halving + " --plan");
  REQUIRE(plan["rungs"].size() == 3);
  CHECK(plan["rungs"][0] == Json{{"rung", 1}, {"epochs", 1}, {"configurations", 4}, {"trials", 8}});
  CHECK(plan["rungs"][2] == Json{{"rung", 3}, {"epochs", 4}, {"configurations", 1}, {"trials", 2}});
  CHECK_FALSE(fs::exists(dir.file("one/rung-1")));

  const std::string out = dir.file("sharded");
  for (int rung = 1; rung <= 3; ++rung) {
    INFO("rung " << rung);
    for (int k = 3; k >= 1; --k) {
      const Json shard = run_ok(halving + " --rung " + std::to_string(rung) + " --shard " + std::to_string(k) + "/3 --out " + out);
      CHECK(shard["results"]["halving"]["rung"] == rung);
      // The last rung has 2 trials: shard 3 has nothing to do, and says so with an empty table.
      if (rung == 3 && k == 3) CHECK(shard["results"]["table"].empty());
    }
    const Json merged = run_ok("sweep merge --rung " + std::to_string(rung) + " --out " + out);
    const Json rung_file = Json::parse(wavedir::test::read_text(out + "/rung-" + std::to_string(rung) + ".json"));
    // The same configurations go on as in one process.
    CHECK(rung_file["rungs"].back() == one["results"]["halving"]["rungs"][rung - 1]);
    if (rung < 3) {
      CHECK(merged["results"]["kept"] == one["results"]["halving"]["rungs"][rung - 1]["kept"]);
      CHECK_FALSE(fs::exists(out + "/sweep.json"));
    }
  }

  // The table: every row's metrics, epochs and partial flag; the rungs, best rows and trial files.
  const Json sharded = sweep_json(out);
  const auto& a = one["results"];
  const auto& b = sharded["results"];
  REQUIRE(b["table"].size() == a["table"].size());
  for (std::size_t i = 0; i < a["table"].size(); ++i) {
    INFO(a["table"][i]["id"]);
    CHECK(row_facts(b["table"][i]) == row_facts(a["table"][i]));
  }
  CHECK(b["halving"] == a["halving"]);
  CHECK(b["best"] == a["best"]);
  CHECK(b["plan_hash"] == a["plan_hash"]);
  CHECK(b["window_sets"] == a["window_sets"]);
  CHECK(sharded["config"] == one["config"]);
  CHECK(files_in(out + "/trials") == files_in(dir.file("one/trials")));
  for (const auto& f : fs::recursive_directory_iterator(out)) CHECK(f.path().extension() != ".pause");

  // Resumable: a resubmitted shard trains nothing, a merge again writes the same table.
  const Json again = run_ok(halving + " --rung 3 --shard 1/3 --out " + out);
  CHECK(again["results"]["trained"] == 0);
  CHECK(again["results"]["reused"] == 1);
  const Json remerged = run_ok("sweep merge --rung 3 --out " + out);
  CHECK(remerged["results"]["table"] == b["table"]);
  // A rung shard is not a grid shard.
  const auto grid_merge = run_wavedir("sweep merge --out " + dir.file("grid-merge") + " " + out + "/rung-1/shard-1");
  CHECK(grid_merge.exit_code == 2);
  CHECK_THAT(grid_merge.err, Catch::Contains("sweep merge --rung 1"));
  CHECK_FALSE(fs::exists(dir.file("grid-merge")));
}

TEST_CASE("halving across jobs refuses a rung it cannot continue, exit 2, nothing written", "[e2e][sweep][halving]") {
  TempDir dir;
  const auto inputs = pool_small_segments(dir);
  const std::string halving = "sweep --config " + source_path("configs/sweep/smoke.json") + inputs +
                              " --set train.epochs=4 --set sweep.search=halving --set sweep.halving.eta=2";
  struct Case {
    std::string args, message;
  };
  const std::string fresh = dir.file("fresh");
  const std::vector<Case> cases = {
      {halving + " --rung 2 --shard 1/2 --out " + fresh, "rung-1.json: missing: rung 2 trains the configurations"},
      {"sweep merge --rung 2 --out " + fresh, "rung-1.json: missing"},
      {halving + " --rung 4 --out " + fresh, "/sweep/rung: 4 is out of range: this halving has 3 rung(s)"},
      {"sweep merge --rung 1 --out " + fresh, "no shard of rung 1"},
      {halving + " --shard 1/2 --out " + fresh, "/sweep/shard: successive halving"},
      {"sweep --config " + source_path("configs/sweep/smoke.json") + inputs + " --rung 1 --out " + fresh,
       "/sweep/rung: a rung of successive halving"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const auto r = run_wavedir(c.args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK_FALSE(fs::exists(fresh));
  }

  // Rung 1 of this plan merged; then a rung 2 of another plan (another lr) over it, and a
  // rung 1 merge whose shards are of two plans.
  const std::string out = dir.file("out");
  run_ok(halving + " --rung 1 --out " + out);
  run_ok("sweep merge --rung 1 --out " + out);
  auto r = run_wavedir(halving + " --set train.lr=0.01 --rung 2 --out " + out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("rung-1.json: the merge of another sweep"));
  CHECK_FALSE(fs::exists(out + "/rung-2"));
  run_ok(halving + " --set train.lr=0.01 --rung 1 --shard 2/2 --out " + out);
  const auto before = files_in(out);
  r = run_wavedir("sweep merge --rung 1 --out " + out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("shard-2/sweep.json: a shard of another sweep"));
  CHECK(files_in(out) == before);
}
