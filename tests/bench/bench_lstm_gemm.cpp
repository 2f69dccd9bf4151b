// The matrix products of one LSTM training batch, alone, at the shapes BM_TrainEpoch runs them
// (bench_train.cpp): what the products cost by themselves bounds what a training step can reach.
//
//   BM_LstmProducts/n/H/L/way   every product of one batch of 32 windows through L layers
//                               (T = n - 1 steps, 26 input features): the input projection of all
//                               steps, the recurrent product of each step, the recurrent
//                               gradient of each step, and the weight and input gradients; way
//                               0 = nn::gemm as lstm.cpp calls it (split so that no panel leaves
//                               the stack), 1 = Eigen's own product (`noalias() =`, Eigen's
//                               blocking, which mallocs panels above 128 KiB). GFLOP/s counts
//                               2 m n k per product.
//   BM_Product/m/k/n/way        one product [m x k] (row-major weights) times [k x n]; way as above;
//                               1024^3 is the CPU's practical single-core float GEMM peak.
//
// Run beside bench_train, pinned to one core: scripts/bench_lstm_gemm.sh.
#include <benchmark/benchmark.h>

#include <vector>

#include "wavedir/core/rng.hpp"
#include "wavedir/nn/gemm.hpp"

using namespace wavedir;
using nn::Index;

namespace {

constexpr Index kFeatures = 26, kBatch = 32;

std::vector<float> random_buffer(Index size, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<float> v(static_cast<std::size_t>(size));
  for (auto& x : v) x = float(rng.normal() * 0.1);
  return v;
}

// dst (+)= a * b through nn::gemm (way 0) or Eigen's product (way 1).
template <typename Dst, typename A, typename B>
void product(int way, Dst&& dst, const A& a, const B& b, bool accumulate) {
  if (way == 0) {
    nn::gemm(dst, a, b, accumulate);
  } else if (accumulate) {
    dst.noalias() += a * b;
  } else {
    dst.noalias() = a * b;
  }
}

// The buffers of one layer: weights as in lstm.cpp (row-major [4H, in]), activations and gate
// blocks column-major with steps as column blocks.
struct LayerBuffers {
  Index in, H, T;
  std::vector<float> w_ih, w_hh, x, gates, h, dgates, dh, gw_ih, gw_hh, dx;
  LayerBuffers(Index in_, Index H_, Index T_)
      : in(in_), H(H_), T(T_), w_ih(random_buffer(4 * H_ * in_, 1)), w_hh(random_buffer(4 * H_ * H_, 2)),
        x(random_buffer(in_ * T_ * kBatch, 3)), gates(std::size_t(4 * H_ * T_ * kBatch)),
        h(random_buffer(H_ * T_ * kBatch, 4)), dgates(random_buffer(4 * H_ * T_ * kBatch, 5)),
        dh(std::size_t(H_ * kBatch)), gw_ih(std::size_t(4 * H_ * in_)), gw_hh(std::size_t(4 * H_ * H_)),
        dx(std::size_t(in_ * T_ * kBatch)) {}
};

// Every product of one layer's forward and backward pass, in lstm.cpp's order; returns the
// floating-point operations (2 m n k per product).
double layer_products(int way, LayerBuffers& L, bool need_dx) {
  const Index H = L.H, G4 = 4 * H, B = kBatch, TB = L.T * B;
  const nn::ConstWeightMap<float> Wih(L.w_ih.data(), G4, L.in), Whh(L.w_hh.data(), G4, H);
  const nn::ConstMatMap<float> X(L.x.data(), L.in, TB), Hs(L.h.data(), H, TB), dG(L.dgates.data(), G4, TB);
  double flops = 0;
  product(way, nn::MatMap<float>(L.gates.data(), G4, TB), Wih, X, false);
  flops += 2.0 * G4 * L.in * TB;
  for (Index t = 1; t < L.T; ++t) {
    product(way, nn::MatMap<float>(L.gates.data() + t * G4 * B, G4, B), Whh,
            nn::ConstMatMap<float>(L.h.data() + (t - 1) * H * B, H, B), true);
    flops += 2.0 * G4 * H * B;
  }
  for (Index t = L.T - 1; t > 0; --t) {
    product(way, nn::MatMap<float>(L.dh.data(), H, B), Whh.transpose(),
            nn::ConstMatMap<float>(L.dgates.data() + t * G4 * B, G4, B), false);
    flops += 2.0 * G4 * H * B;
  }
  product(way, nn::WeightMap<float>(L.gw_ih.data(), G4, L.in), dG, X.transpose(), true);
  flops += 2.0 * G4 * L.in * TB;
  if (L.T > 1) {
    product(way, nn::WeightMap<float>(L.gw_hh.data(), G4, H), dG.rightCols(TB - B),
            Hs.leftCols(TB - B).transpose(), true);
    flops += 2.0 * G4 * H * (TB - B);
  }
  if (need_dx) {
    product(way, nn::MatMap<float>(L.dx.data(), L.in, TB), Wih.transpose(), dG, false);
    flops += 2.0 * G4 * L.in * TB;
  }
  return flops;
}

void BM_LstmProducts(benchmark::State& state) {
  const Index n = state.range(0), H = state.range(1), layers = state.range(2);
  const int way = int(state.range(3));
  std::vector<LayerBuffers> stack;
  for (Index l = 0; l < layers; ++l) stack.emplace_back(l == 0 ? kFeatures : H, H, n - 1);
  double flops = 0;
  for (auto _ : state) {
    flops = 0;
    for (Index l = 0; l < layers; ++l) flops += layer_products(way, stack[std::size_t(l)], l > 0);
    benchmark::ClobberMemory();
  }
  const double batches = double(state.iterations());
  state.counters["windows_per_s"] = benchmark::Counter(batches * kBatch, benchmark::Counter::kIsRate);
  state.counters["GFLOP/s"] = benchmark::Counter(batches * flops * 1e-9, benchmark::Counter::kIsRate);
  state.SetLabel(std::string(way == 0 ? "nn::gemm" : "Eigen") + " n=" + std::to_string(n) + " H=" +
                 std::to_string(H) + " L=" + std::to_string(layers));
}

void BM_Product(benchmark::State& state) {
  const Index m = state.range(0), k = state.range(1), n = state.range(2);
  const int way = int(state.range(3));
  const auto a = random_buffer(m * k, 1), b = random_buffer(k * n, 2);
  std::vector<float> c(std::size_t(m * n));
  const nn::ConstWeightMap<float> A(a.data(), m, k);
  const nn::ConstMatMap<float> Bm(b.data(), k, n);
  for (auto _ : state) {
    product(way, nn::MatMap<float>(c.data(), m, n), A, Bm, false);
    benchmark::ClobberMemory();
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(double(state.iterations()) * 2.0 * double(m * k * n) * 1e-9, benchmark::Counter::kIsRate);
  state.SetLabel(way == 0 ? "nn::gemm" : "Eigen");
}

}  // namespace

static void lstm_grid(benchmark::internal::Benchmark* b) {
  for (int n : {10, 30})
    for (int H : {20, 100})
      for (int L : {1, 5})
        for (int way : {0, 1}) b->Args({n, H, L, way});
}
// The H 100 products: recurrent step [400 x 100] x [100 x 32], input projection of layers 2-5
// over n = 30 ([100 x 928]), and the first layer's [400 x 26] projection; then a large square
// product, the practical single-core peak of this CPU for float GEMM.
static void product_grid(benchmark::internal::Benchmark* b) {
  for (auto [m, k, n] : {std::tuple{400, 100, 32}, {400, 100, 928}, {400, 26, 928}, {100, 400, 32}, {1024, 1024, 1024}})
    for (int way : {0, 1}) b->Args({m, k, n, way});
}
BENCHMARK(BM_LstmProducts)->Apply(lstm_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Product)->Apply(product_grid)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
