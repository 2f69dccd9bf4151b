// Training throughput of every model type (windows/s) at the peer's settings: batch 32, one
// thread, paper shapes (n = 10 -> 9 steps, 26 features), MSE + Adam lr 1e-3 through the
// Trainer. Compare with the PyTorch peer (PEER of scripts/bench_vs_torch.sh) --threads 1 --batch 32 run beside it.
//   build/tests/bench/bench_models [--benchmark_filter=cnn]   (items_per_second = windows/s)
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <vector>

#include "wavedir/models/model.hpp"
#include "wavedir/train/trainer.hpp"

namespace {

using namespace wavedir;

constexpr std::int64_t kSteps = 9, kFeatures = 26, kBatch = 32, kBatches = 64;

void train_windows(benchmark::State& state, nlohmann::json model_json) {
  Eigen::setNbThreads(1);
  train::TrainConfig cfg;
  cfg.model = model_json;
  cfg.batch_size = int(kBatch);
  auto model = models::make_model<float>(train::model_config(cfg, kFeatures, kSteps), 1);
  train::Trainer trainer(*model, cfg);
  Rng rng(2);
  std::vector<float> x(std::size_t(kBatches * kBatch * kSteps * kFeatures)), y(std::size_t(kBatches * kBatch * 2));
  for (auto& v : x) v = float(rng.normal());
  for (auto& v : y) v = float(rng.uniform(-1, 1));
  std::int64_t b = 0;
  for (auto _ : state) {
    const std::int64_t k = b++ % kBatches;
    benchmark::DoNotOptimize(trainer.step(x.data() + k * kBatch * kSteps * kFeatures, y.data() + k * kBatch * 2, kBatch));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  // Training = 3 x forward, 2 FLOP per multiply-add (the peer's convention).
  state.counters["GFLOP/s"] = benchmark::Counter(6.0 * model->macs_per_window() * double(kBatch) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

}  // namespace

BENCHMARK_CAPTURE(train_windows, lstm_h20, nlohmann::json{{"type", "lstm"}, {"hidden", 20}, {"layers", 1}})->MinTime(2.0);
BENCHMARK_CAPTURE(train_windows, mlstm_h20, nlohmann::json{{"type", "mlstm"}, {"hidden", 20}, {"layers", 1}})->MinTime(2.0);
BENCHMARK_CAPTURE(train_windows, mlp, nlohmann::json{{"type", "mlp"}})->MinTime(2.0);
BENCHMARK_CAPTURE(train_windows, transformer, nlohmann::json{{"type", "transformer"}})->MinTime(2.0);
BENCHMARK_CAPTURE(train_windows, cnn, nlohmann::json{{"type", "cnn"}})->MinTime(2.0);
BENCHMARK_CAPTURE(train_windows, resnet18, nlohmann::json{{"type", "resnet18"}})->MinTime(4.0);
BENCHMARK_CAPTURE(train_windows, resnet18_w025, nlohmann::json{{"type", "resnet18"}, {"width", 0.25}})->MinTime(2.0);

BENCHMARK_MAIN();
