// wavedir compare at library level, on tiny window files the test writes: the table's rows,
// the mean and sample std over seeds, resuming, and independence of the number of jobs.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/rng.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/compare.hpp"
#include "wavedir/experiment/compare_params.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/train/train_params.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;
using wavedir::test::TempDir;

namespace {

// Windows whose steps carry the target angle's cosine and sine plus noise; the heading is
// random and the wave direction fixed (60 deg), as in a pool.
wavedir::data::WindowSet tiny_windows(std::int64_t count, std::uint64_t seed) {
  wavedir::data::WindowSet s;
  s.count = count;
  s.steps = 4;
  s.features = 3;
  s.n = 5;
  s.rate_hz = 10.0;
  s.feature_names = {"c", "s", "noise"};
  wavedir::Rng rng(seed);
  const double wave = 60.0 * 3.14159265358979 / 180.0;
  for (std::int64_t i = 0; i < count; ++i) {
    const double yaw = rng.uniform(-3.14159, 3.14159);
    const double rel = std::atan2(std::sin(yaw - wave), std::cos(yaw - wave));
    for (std::int64_t t = 0; t < s.steps; ++t) {
      s.X.push_back(float(std::cos(rel) + 0.1 * rng.normal()));
      s.X.push_back(float(std::sin(rel) + 0.1 * rng.normal()));
      s.X.push_back(float(rng.normal()));
    }
    s.y.push_back(float(std::cos(rel)));
    s.y.push_back(float(std::sin(rel)));
    s.time.push_back(0.1 * double(i));
    s.yaw.push_back(yaw);
    s.transect.push_back(0);
    s.trajectory.push_back(0);
  }
  s.info = {{"split", {{"method", "random"}, {"test_fraction", 0.2}, {"seed", 0}}}};
  return s;
}

std::string write_windows(const TempDir& dir) {
  const std::string data = dir.file("windows");
  fs::create_directories(data);
  wavedir::data::save_windows(tiny_windows(96, 1), data + "/train.safetensors");
  wavedir::data::save_windows(tiny_windows(32, 2), data + "/test.safetensors");
  return data;
}

// 2 models x 2 seeds, 2 epochs.
Json tiny_config(int jobs = 1) {
  Json train = wavedir::params::with_defaults(wavedir::train::train_section(), {{"epochs", 2}, {"batch_size", 16}});
  Json compare = {{"models", Json::array({{{"type", "lstm"}, {"hidden", 6}, {"layers", 1}},
                                          {{"type", "mlp"}, {"units", {8}}, {"label", "small MLP"}}})},
                  {"seeds", {0, 1}},
                  {"jobs", jobs}};
  return {{"train", train},
          {"compare", wavedir::params::with_defaults(wavedir::experiment::compare_section(), compare)},
          {"eval", wavedir::params::with_defaults(wavedir::metrics::eval_section(), Json::object())}};
}

Json read_json(const std::string& path) { return Json::parse(wavedir::io::read_file(path)); }

const Json& row_of(const Json& table, const std::string& key) {
  for (const auto& row : table)
    if (row["key"] == key) return row;
  FAIL("no row " << key);
  return table;
}

}  // namespace

TEST_CASE("mean_std gives the mean and the sample standard deviation", "[compare]") {
  const auto ms = wavedir::experiment::mean_std({1.0, 2.0, 4.0});
  REQUIRE(ms.mean);
  REQUIRE(ms.std);
  CHECK(*ms.mean == Approx(7.0 / 3.0));
  // ((4/3)^2 + (1/3)^2 + (5/3)^2) / (3 - 1) = 7/3
  CHECK(*ms.std == Approx(std::sqrt(7.0 / 3.0)));
  CHECK(ms.count == 3);
  const auto one = wavedir::experiment::mean_std({5.0});
  CHECK(*one.mean == 5.0);
  CHECK_FALSE(one.std);
  CHECK_FALSE(wavedir::experiment::mean_std({}).mean);
}

TEST_CASE("compare config shares the LSTM's hidden size and layers as the paper does", "[compare]") {
  using wavedir::experiment::read_compare_config;
  const Json train = wavedir::params::with_defaults(wavedir::train::train_section(), Json::object());
  const Json given = {{"models", Json::array({{{"type", "lstm"}, {"hidden", 8}, {"layers", 2}},
                                              {{"type", "mlstm"}},
                                              {{"type", "transformer"}, {"d_model", 16}},
                                              {{"type", "mlstm"}, {"key", "mlstm_wide"}, {"hidden", 40}, {"lr", 0.01}},
                                              {{"type", "mlp"}}})}};
  const auto c = read_compare_config(given, train);
  REQUIRE(c.models.size() == 5);
  CHECK(c.models[1].model == Json({{"type", "mlstm"}, {"hidden", 8}, {"layers", 2}}));
  CHECK(c.models[2].model == Json({{"type", "transformer"}, {"d_model", 16}, {"layers", 2}}));
  // Explicit values win; compare's own keys do not reach the model.
  CHECK(c.models[3].model == Json({{"type", "mlstm"}, {"hidden", 40}, {"layers", 2}}));
  CHECK(c.models[3].key == "mlstm_wide");
  REQUIRE(c.models[3].lr);
  CHECK(*c.models[3].lr == 0.01);
  CHECK(c.models[4].model == Json({{"type", "mlp"}}));
  CHECK(c.models[0].label == "LSTM (proposed)");
  CHECK(c.seeds == std::vector<std::uint64_t>{0, 1, 2});
  CHECK(c.jobs == 1);

  Json no_share = given;
  no_share["share_lstm_hyperparameters"] = false;
  CHECK(read_compare_config(no_share, train).models[1].model == Json({{"type", "mlstm"}}));

  // Without an lstm entry the train section's model is the LSTM.
  Json train_h = train;
  train_h["model"]["hidden"] = 12;
  const auto c2 = read_compare_config({{"models", Json::array({{{"type", "mlstm"}}})}}, train_h);
  CHECK(c2.models[0].model["hidden"] == 12);
}

TEST_CASE("compare config errors name the problem", "[compare]") {
  using wavedir::experiment::read_compare_config;
  const Json train = wavedir::params::with_defaults(wavedir::train::train_section(), Json::object());
  CHECK_THROWS_WITH(read_compare_config({{"models", Json::array({{{"type", "lstn"}}})}}, train),
                    Catch::Contains("did you mean \"lstm\""));
  CHECK_THROWS_WITH(read_compare_config({{"models", Json::array({{{"type", "mlp"}}, {{"type", "mlp"}}})}}, train),
                    Catch::Contains("its own \"key\""));
  CHECK_THROWS_WITH(read_compare_config({{"seeds", {1, 1}}}, train), Catch::Contains("distinct"));
  CHECK_THROWS_WITH(read_compare_config({{"models", Json::array()}}, train), Catch::Contains("/compare/models"));
  CHECK_THROWS_AS(read_compare_config({{"jobs", 0}}, train), wavedir::ConfigError);
}

TEST_CASE("a bad model hyperparameter is a config error before any work", "[compare]") {
  TempDir dir;
  const auto data = write_windows(dir);
  Json config = tiny_config();
  config["compare"]["models"][1]["units"] = Json::array({0});
  CHECK_THROWS_WITH(wavedir::experiment::run_compare(data, config, dir.file("out")), Catch::Contains("/compare/models/1 (mlp)"));
  CHECK_FALSE(fs::exists(dir.file("out")));
}

TEST_CASE("compare trains every model for every seed and adds the training-free rows", "[compare]") {
  TempDir dir;
  const auto data = write_windows(dir);
  const std::string out = dir.file("out");
  std::size_t calls = 0;
  wavedir::experiment::CompareCallbacks callbacks;
  callbacks.on_trial = [&](std::size_t done, std::size_t total, const std::string&, bool reused) {
    ++calls;
    CHECK(done == calls);
    CHECK(total == 4);
    CHECK_FALSE(reused);
  };
  std::int64_t last_epoch = -1, epoch_total = 0;
  callbacks.on_epoch = [&](std::int64_t done, std::int64_t total) {
    CHECK(done > last_epoch);
    last_epoch = done;
    epoch_total = total;
  };
  const auto run = wavedir::experiment::run_compare(data, tiny_config(), out, callbacks);
  CHECK(calls == 4);
  CHECK(epoch_total == 4 * 2);  // 2 models x 2 seeds x 2 epochs
  CHECK(last_epoch == epoch_total);
  CHECK(run.trained == 4);
  CHECK(run.reused == 0);
  REQUIRE(run.table.size() == 4);
  CHECK(run.table[0]["key"] == "lstm");
  CHECK(run.table[1]["key"] == "mlp");
  CHECK(run.table[1]["label"] == "small MLP");
  CHECK(run.table[2]["key"] == "constant");
  CHECK(run.table[3]["key"] == "heading_shortcut");
  for (const auto& row : run.table) {
    INFO(row["key"]);
    CHECK(row["metrics"]["angular_score_deg"]["mean"].is_number());
    CHECK(row["metrics"]["mape_pct"]["mean"].is_number());
    CHECK(row["metrics"]["mae_deg"]["mean"].is_number());
  }
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& row = run.table[k];
    CHECK(row["trials_ok"] == 2);
    CHECK(row["features"] == "custom (3 features)");
    CHECK(row["model"]["parameters"].get<long long>() > 0);
    CHECK(row["timings"]["train_s"]["mean"].is_number());
    CHECK(row["timings"]["windows_per_s"]["mean"].get<double>() > 0.0);
    // Timings are not among the metrics, so two runs' metrics compare equal.
    CHECK_FALSE(row["metrics"].contains("train_s"));
    CHECK(row["metrics"]["angular_score_deg"]["std"].is_number());
  }
  // LSTM hidden 6 on 3 features: 4*6*(3+6) + 2*4*6 weights and biases, then a 6 -> 2 head.
  CHECK(run.table[0]["model"]["parameters"] == 4 * 6 * 9 + 2 * 4 * 6 + 6 * 2 + 2);
  // In a fixed-direction pool the heading alone gives the target.
  CHECK(row_of(run.table, "heading_shortcut")["metrics"]["angular_score_deg"]["mean"].get<double>() < 1e-3);
  CHECK(row_of(run.table, "constant")["metrics"]["angular_score_deg"]["mean"].get<double>() > 30.0);

  for (const char* f : {"compare.json", "compare.csv", "compare.md", "trials/lstm-seed0.json", "trials/lstm-seed1.json",
                        "trials/mlp-seed0.json", "trials/mlp-seed1.json"})
    CHECK(fs::exists(out + "/" + f));
  const auto report = read_json(out + "/compare.json");
  CHECK(report["command"] == "compare");
  CHECK(report["inputs"].size() == 2);
  CHECK(report["results"]["table"] == run.table);
  CHECK(report["threads"] == 1);
  const auto md = wavedir::io::read_file(out + "/compare.md");
  for (const char* s : {"| Model | MAPE (%) | Angular score (°) |", "| LSTM (proposed) |", "| small MLP |",
                        "*Constant predictor (training mean)*", "*Heading shortcut* †", "not a bar"})
    CHECK(md.find(s) != std::string::npos);
  const auto csv = wavedir::io::read_file(out + "/compare.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);  // header and 4 rows
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(out)) CHECK(e.path().filename().string()[0] != '.');
}

TEST_CASE("compare rows are the mean and sample std of the trial files", "[compare]") {
  TempDir dir;
  const auto data = write_windows(dir);
  const std::string out = dir.file("out");
  const auto run = wavedir::experiment::run_compare(data, tiny_config(), out);
  for (const std::string key : {"lstm", "mlp"}) {
    for (const std::string metric : {"angular_score_deg", "mape_pct", "mae_deg"}) {
      INFO(key << " " << metric);
      const double a = read_json(out + "/trials/" + key + "-seed0.json")["metrics"][metric].get<double>();
      const double b = read_json(out + "/trials/" + key + "-seed1.json")["metrics"][metric].get<double>();
      const auto& stat = row_of(run.table, key)["metrics"][metric];
      CHECK(stat["mean"].get<double>() == Approx((a + b) / 2));
      // Two values: the sample std is |a - b| / sqrt(2).
      CHECK(stat["std"].get<double>() == Approx(std::abs(a - b) / std::sqrt(2.0)));
      CHECK(stat["values"] == Json::array({a, b}));
    }
  }
}

TEST_CASE("a rerun of compare reuses the finished trials", "[compare]") {
  TempDir dir;
  const auto data = write_windows(dir);
  const std::string out = dir.file("out");
  Json config = tiny_config();
  const auto first = wavedir::experiment::run_compare(data, config, out);
  REQUIRE(first.trained == 4);
  std::map<std::string, fs::file_time_type> mtimes;
  for (const auto& e : fs::directory_iterator(out + "/trials")) mtimes[e.path().string()] = fs::last_write_time(e.path());
  REQUIRE(mtimes.size() == 4);

  wavedir::experiment::CompareCallbacks callbacks;
  std::vector<std::int64_t> progress;
  callbacks.on_epoch = [&](std::int64_t done, std::int64_t) { progress.push_back(done); };
  const auto second = wavedir::experiment::run_compare(data, config, out, callbacks);
  CHECK(progress == std::vector<std::int64_t>{8});  // every epoch counted as done at once
  CHECK(second.trained == 0);
  CHECK(second.reused == 4);
  CHECK(second.table == first.table);
  for (const auto& [path, t] : mtimes) CHECK(fs::last_write_time(path) == t);

  // A removed trial is trained again, alone.
  fs::remove(out + "/trials/mlp-seed1.json");
  const auto third = wavedir::experiment::run_compare(data, config, out);
  CHECK(third.trained == 1);
  CHECK(third.reused == 3);
  for (std::size_t k = 0; k < first.table.size(); ++k)  // training is deterministic; its time is not
    for (const char* m : {"angular_score_deg", "mape_pct", "mae_deg"}) CHECK(third.table[k]["metrics"][m] == first.table[k]["metrics"][m]);

  // A model whose config changed is trained again; the others are not.
  config["compare"]["models"][1]["epochs"] = 3;
  const auto fourth = wavedir::experiment::run_compare(data, config, out);
  CHECK(fourth.trained == 2);
  CHECK(fourth.reused == 2);
  CHECK(fs::last_write_time(out + "/trials/lstm-seed0.json") == mtimes[out + "/trials/lstm-seed0.json"]);
  CHECK(row_of(fourth.table, "mlp")["overrides"]["epochs"] == 3);
}

TEST_CASE("compare gives the same numbers with 1 and 2 jobs", "[compare]") {
  TempDir dir;
  const auto data = write_windows(dir);
  const auto one = wavedir::experiment::run_compare(data, tiny_config(1), dir.file("one"));
  const auto two = wavedir::experiment::run_compare(data, tiny_config(2), dir.file("two"));
  CHECK(two.to_report()["threads"] == 2);
  for (const std::string trial : {"lstm-seed0", "lstm-seed1", "mlp-seed0", "mlp-seed1"}) {
    INFO(trial);
    const auto a = read_json(dir.file("one/trials/" + trial + ".json"));
    const auto b = read_json(dir.file("two/trials/" + trial + ".json"));
    CHECK(a["metrics"] == b["metrics"]);
    CHECK(a["training"]["final_train_loss"] == b["training"]["final_train_loss"]);
    CHECK(a["config_hash"] == b["config_hash"]);
  }
  for (std::size_t k = 0; k < one.table.size(); ++k)
    for (const char* m : {"angular_score_deg", "mape_pct", "mae_deg"}) CHECK(one.table[k]["metrics"][m] == two.table[k]["metrics"][m]);
}
