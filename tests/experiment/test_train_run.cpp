#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/data/window_set.hpp"
#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/models/checkpoint.hpp"

using namespace wavedir;

namespace {
// 64 windows of 3 steps x 2 features; window 40 holds a NaN, so some batch gives a NaN loss.
data::WindowSet poisoned_set() {
  data::WindowSet s;
  s.count = 64;
  s.steps = 3;
  s.features = 2;
  s.n = 4;
  s.rate_hz = 10.0;
  s.feature_names = {"accel_x", "gyro_x"};
  s.feature_mean = {0.0, 0.0};
  s.feature_std = {1.0, 1.0};
  for (int i = 0; i < 64; ++i) {
    for (int k = 0; k < 6; ++k) s.X.push_back(static_cast<float>(std::sin(0.3 * i + k)));
    s.y.push_back(static_cast<float>(std::cos(0.1 * i)));
    s.y.push_back(static_cast<float>(std::sin(0.1 * i)));
    s.time.push_back(i * 0.1);
    s.yaw.push_back(0.0);
    s.transect.push_back(0);
    s.trajectory.push_back(0);
  }
  s.X[40 * 6 + 1] = std::numeric_limits<float>::quiet_NaN();
  return s;
}
}  // namespace

TEST_CASE("a non-finite loss keeps the last good parameters beside the checkpoint, never at it", "[train_run]") {
  test::TempDir dir;
  const nlohmann::json config = {{"train", {{"model", {{"type", "lstm"}, {"hidden", 4}, {"layers", 1}}}, {"epochs", 3}}}};
  const auto path = dir.file("m.safetensors.resume");
  experiment::TrainResume resume;
  resume.path = path;
  try {
    experiment::run_train(config, poisoned_set(), {}, resume);
    FAIL("expected a DataError");
  } catch (const DataError& e) {
    const auto ckpt = models::load_checkpoint(path);
    REQUIRE(ckpt.metadata.count("incomplete") == 1);
    CHECK(ckpt.metadata.at("incomplete") == e.what());
    // The saved parameters are finite: the NaN step was not applied.
    const auto* p = ckpt.model->params();
    for (nn::Index i = 0; i < ckpt.model->num_params(); ++i) REQUIRE(std::isfinite(p[i]));
    // Nothing to continue: a resume refuses it, saying why.
    resume.resume = true;
    resume.required = true;
    CHECK_THROWS_WITH(experiment::run_train(config, poisoned_set(), {}, resume),
                      Catch::Contains(path) && Catch::Contains("no training to continue"));
  }
  CHECK_FALSE(test::file_exists(dir.file("m.safetensors")));
}

TEST_CASE("eval refuses a checkpoint or windows of another feature definition, saying why", "[train_run][eval]") {
  test::TempDir dir;
  auto set = poisoned_set();
  set.X[40 * 6 + 1] = 0.0f;
  set.info = {{"feature_definition_version", data::kFeatureDefinitionVersion}};
  const nlohmann::json config = {{"train", {{"model", {{"type", "lstm"}, {"hidden", 4}, {"layers", 1}}}, {"epochs", 1}}}};
  const auto run = experiment::run_train(config, set, {});
  const auto current = dir.file("current.safetensors");
  experiment::save_train_run(run, current);
  const auto windows = dir.file("windows.safetensors");
  data::save_windows(set, windows);
  // The same model and windows of this build's definition evaluate.
  CHECK(std::int64_t(experiment::run_eval({current}, {windows}, "", {}).samples.cos_pred.size()) == set.count);

  // A checkpoint whose windows recorded no version predates it: version 1, alt over the transect.
  auto stale_meta = run.checkpoint_meta;
  auto info = set.info;
  info.erase("feature_definition_version");
  stale_meta["windows_info"] = info.dump();
  const auto old_model = dir.file("old.safetensors");
  {
    std::map<std::string, std::string> meta;
    for (auto it = stale_meta.begin(); it != stale_meta.end(); ++it) meta[it.key()] = it.value().get<std::string>();
    models::save_checkpoint(*run.model, old_model, meta);
  }
  try {
    experiment::run_eval({old_model}, {windows}, "", {});
    FAIL("expected a DataError");
  } catch (const DataError& e) {
    CHECK_THAT(e.what(), Catch::Contains(old_model) && Catch::Contains("feature definition version 1") &&
                             Catch::Contains("window's own mean"));
  }
  // Windows written before the version was recorded are refused too.
  auto old_set = set;
  old_set.info = nlohmann::json::object();
  const auto old_windows = dir.file("old_windows.safetensors");
  data::save_windows(old_set, old_windows);
  CHECK_THROWS_WITH(experiment::run_eval({current}, {old_windows}, "", {}),
                    Catch::Contains(old_windows) && Catch::Contains("feature definition version 1"));
}
