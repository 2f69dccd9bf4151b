// Simulator speed: the full sea and pool scenarios (configs/sim/), and the inner kernel
// (hull-averaged forcing of a 400-component sea). Run from the source tree:
//   build/tests/bench/bench_sim            (reads configs/sim/*.json relative to the cwd,
//   or set WAVEDIR_SOURCE_DIR)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "wavedir/sim/hull.hpp"
#include "wavedir/sim/sea_state.hpp"
#include "wavedir/sim/sim_params.hpp"
#include "wavedir/sim/simulate.hpp"

namespace {

wavedir::sim::SimConfig load(const std::string& name) {
  const char* root = std::getenv("WAVEDIR_SOURCE_DIR");
  std::ifstream in((root ? std::string(root) + "/" : std::string()) + "configs/sim/" + name);
  if (!in) throw std::runtime_error("cannot open configs/sim/" + name + " (run from the source tree)");
  return wavedir::sim::simulate_binder().read(nlohmann::json::parse(in).at("simulate"));
}

void scenario(benchmark::State& state, const std::string& name, int threads) {
  wavedir::sim::SimConfig c = load(name);
  c.threads = threads;
  std::size_t rows = 0;
  for (auto _ : state) {
    const auto res = wavedir::sim::simulate(c);
    rows = res.total_rows();
    benchmark::DoNotOptimize(res.trajectories.data());
  }
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_SeaScenario_1thread(benchmark::State& s) { scenario(s, "sea.json", 1); }
void BM_SeaScenario_2threads(benchmark::State& s) { scenario(s, "sea.json", 2); }
void BM_PoolScenario_1thread(benchmark::State& s) { scenario(s, "pool.json", 1); }

void BM_HullForcing400(benchmark::State& state) {
  wavedir::sim::IrregularSeaParams p;
  p.components = 400;
  wavedir::Rng rng(1);
  const auto sea = wavedir::sim::irregular_sea(p, 20.0, rng);
  const wavedir::sim::HullGeometry g;
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wavedir::sim::hull_forcing(sea, g, 1.0, 2.0, 0.3, t));
    t += 0.025;
  }
}

}  // namespace

BENCHMARK(BM_SeaScenario_1thread)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SeaScenario_2threads)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_PoolScenario_1thread)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_HullForcing400)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
