// The trainer and prediction with a model that has buffers (ResNet-18's batch norm): steps run
// in training mode and move the running statistics, evaluate() and predict() run in eval mode
// and leave them alone, a NaN step restores them, and ResNet-18 learns the synthetic task.
#include <catch2/catch.hpp>

#include <cmath>

#include "synthetic.hpp"
#include "wavedir/train/predict.hpp"
#include "wavedir/train/trainer.hpp"

using namespace wavedir;

namespace {

train::TrainConfig resnet_config() {
  train::TrainConfig cfg;
  cfg.model = {{"type", "resnet18"}, {"width", 0.125}};
  cfg.batch_size = 16;
  cfg.lr = 3e-3;
  cfg.epochs = 8;
  return cfg;
}

std::vector<float> buffers(const models::Model<float>& m) { return {m.buffers(), m.buffers() + m.num_buffers()}; }

}  // namespace

TEST_CASE("steps train batch norm and evaluation and prediction use its running statistics", "[train][modes]") {
  const auto set = synthetic::angle_windows(64, 6, 3);
  const auto cfg = resnet_config();
  auto m = models::make_model<float>(train::model_config(cfg, set.features, set.steps), 1);
  train::Trainer trainer(*m, cfg);
  trainer.step(set.X.data(), set.y.data(), 16);
  CHECK(m->training());
  CHECK(m->counters()[0] == 1);
  const auto after_step = buffers(*m);
  CHECK(after_step != std::vector<float>(after_step.size(), 0.0f));

  const double loss = trainer.evaluate(set);
  CHECK(std::isfinite(loss));
  CHECK_FALSE(m->training());
  CHECK(buffers(*m) == after_step);
  CHECK(m->counters()[0] == 1);

  m->set_training(true);
  const auto p = train::predict(*m, set, 10);
  CHECK_FALSE(m->training());
  CHECK(buffers(*m) == after_step);
  // Eval mode: a window's prediction does not depend on its batch.
  float one[2];
  train::predict_one(*m, set.window(5), one);
  CHECK(one[0] == Approx(p[10]).margin(1e-5));
  CHECK(one[1] == Approx(p[11]).margin(1e-5));
  CHECK(buffers(*m) == after_step);

  trainer.step(set.X.data(), set.y.data(), 16);
  CHECK(m->training());
  CHECK(m->counters()[0] == 2);
}

TEST_CASE("a step with a non-finite loss leaves the buffers as they were", "[train][modes]") {
  auto set = synthetic::angle_windows(16, 6, 4);
  const auto cfg = resnet_config();
  auto m = models::make_model<float>(train::model_config(cfg, set.features, set.steps), 1);
  train::Trainer trainer(*m, cfg);
  trainer.step(set.X.data(), set.y.data(), 16);
  const auto before = buffers(*m);
  set.X[7] = std::nanf("");
  CHECK(std::isnan(trainer.step(set.X.data(), set.y.data(), 16)));
  CHECK(buffers(*m) == before);
  CHECK(m->counters()[0] == 1);
}

TEST_CASE("ResNet-18 learns the synthetic angle task", "[train][modes]") {
  const auto set = synthetic::angle_windows(256, 6, 5);
  const auto trained = train::train_model(set, resnet_config());
  const auto& h = trained.result.history;
  REQUIRE(h.size() == 8);
  CHECK(h.back().train_loss < 0.5 * h.front().train_loss);
  // The eval-mode fit on the training windows is good too (running statistics are usable).
  train::Trainer t(*trained.model, resnet_config());
  CHECK(t.evaluate(set) < 0.2);
}
