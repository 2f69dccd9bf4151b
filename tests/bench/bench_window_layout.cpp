// The two layouts a window file could have, measured where they differ: building the windows
// and handing a batch to the trainer (docs/performance.md, "Window files: dense X or rows and
// an index").
//
//   dense  what `wavedir window` writes today: X [N, n - 1, F], every window's rows copied out,
//          so each row is stored n - 1 times; the trainer's gather is one memcpy per window.
//   index  the standardized rows stored once [R, F] plus each window's first row [N]; the
//          trainer would gather n - 1 rows per window from the row matrix.
//
//   BM_Build/n/layout    from standardized rows to what the file holds (N windows of stride 1
//                        over transects of 2,400 rows, 26 features, 340,000 rows: the pool)
//   BM_Gather/n/layout   one training batch of 32 random windows into the trainer's buffer
//   bytes_per_window     what each layout stores per window (float32), the volume window writes
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "wavedir/core/rng.hpp"

namespace {

constexpr std::int64_t kRows = 340000, kTransect = 2400, kFeatures = 26, kBatch = 32;

struct Rows {
  std::vector<float> values;         // [R, F]
  std::vector<std::int64_t> starts;  // first row of every window
};

Rows make_rows(std::int64_t n) {
  Rows r;
  wavedir::Rng rng(1);
  r.values.resize(std::size_t(kRows * kFeatures));
  for (auto& v : r.values) v = float(rng.normal());
  for (std::int64_t t0 = 0; t0 + kTransect <= kRows; t0 += kTransect)
    for (std::int64_t s = t0; s + n <= t0 + kTransect; ++s) r.starts.push_back(s);
  return r;
}

std::vector<float> dense_windows(const Rows& r, std::int64_t steps) {
  const std::size_t w = std::size_t(steps * kFeatures);
  std::vector<float> X(r.starts.size() * w);
  for (std::size_t i = 0; i < r.starts.size(); ++i)
    std::memcpy(X.data() + i * w, r.values.data() + r.starts[i] * kFeatures, sizeof(float) * w);
  return X;
}

void BM_Build(benchmark::State& state) {
  const std::int64_t n = state.range(0), steps = n - 1;
  const bool dense = state.range(1) == 0;
  const Rows r = make_rows(n);
  for (auto _ : state) {
    if (dense) {
      auto X = dense_windows(r, steps);
      benchmark::DoNotOptimize(X.data());
    } else {
      // The rows are written as they are; the index is the list of starts.
      std::vector<float> values = r.values;
      std::vector<std::int64_t> index = r.starts;
      benchmark::DoNotOptimize(values.data());
      benchmark::DoNotOptimize(index.data());
    }
  }
  const double N = double(r.starts.size());
  state.counters["windows"] = N;
  state.counters["bytes_per_window"] =
      dense ? double(steps * kFeatures * 4) : (double(kRows * kFeatures * 4) + N * 8) / N;
  state.SetLabel(dense ? "dense" : "index");
}

void BM_Gather(benchmark::State& state) {
  const std::int64_t n = state.range(0), steps = n - 1;
  const bool dense = state.range(1) == 0;
  const Rows r = make_rows(n);
  const std::size_t w = std::size_t(steps * kFeatures);
  const std::vector<float> X = dense ? dense_windows(r, steps) : std::vector<float>();
  std::vector<float> batch(kBatch * w);
  wavedir::Rng rng(2);
  std::vector<std::int64_t> order(4096);
  for (auto& i : order) i = std::int64_t(rng.uniform(0.0, double(r.starts.size()) - 1.0));
  std::size_t next = 0;
  for (auto _ : state) {
    for (std::int64_t j = 0; j < kBatch; ++j, next = (next + 1) % order.size()) {
      const std::int64_t i = order[next];
      float* out = batch.data() + std::size_t(j) * w;
      if (dense) {
        std::memcpy(out, X.data() + std::size_t(i) * w, sizeof(float) * w);
      } else {
        // Rows of one transect are consecutive, so a window is still one contiguous run of
        // rows; the index layout costs an extra indirection, not a per-row gather.
        std::memcpy(out, r.values.data() + r.starts[std::size_t(i)] * kFeatures, sizeof(float) * w);
      }
    }
    benchmark::DoNotOptimize(batch.data());
  }
  state.counters["windows_per_s"] =
      benchmark::Counter(double(state.iterations()) * kBatch, benchmark::Counter::kIsRate);
  state.SetLabel(dense ? "dense" : "index");
}

}  // namespace

BENCHMARK(BM_Build)->ArgsProduct({{10, 20, 30}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gather)->ArgsProduct({{10, 20, 30}, {0, 1}})->Unit(benchmark::kNanosecond);

BENCHMARK_MAIN();
