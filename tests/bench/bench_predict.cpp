// Streaming prediction latency per row (docs/predict.md, docs/performance.md): the paper's LSTM
// (n = 10, hidden 20, 1 layer, 26 features) through train::Predictor, per row:
//   BM_PredictRow        a parsed row in: causal cleaning, features, standardization, the
//                        row's input projection, the window's recurrence and head, steady test,
//                        smoothing
//   BM_PredictRowCsv     the same from CSV text (io::StreamCsvReader on a file)
//   BM_PredictRowCsvOut  ... and the output line formatted (experiment::PredictionLine)
//   BM_ModelRow          the model's share: the row's projection + the window from stored ones
//   BM_ForwardSingle     the model alone on one window (Model::forward_single), for reference
// items_per_second = rows/s. Run on one core beside the PyTorch peer's one-window latency:
//   scripts/bench_predict.sh
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "../support/stream_fixture.hpp"
#include "wavedir/experiment/predict_run.hpp"
#include "wavedir/io/stream_csv.hpp"
#include "wavedir/models/lstm_model.hpp"
#include "wavedir/train/predictor.hpp"

namespace {

using namespace wavedir;

constexpr int kN = 10;
// 440 s of rows: 200 periods of the fixture's 2.2 s motion, so the rows repeat seamlessly with
// only the time moved on.
constexpr int kRows = 4400;

std::vector<std::vector<double>> rows() {
  std::vector<std::vector<double>> r;
  for (int i = 0; i < kRows; ++i) r.push_back(test::stream_log_row_clean(i / test::kStreamRateHz, 0.4, 1.0));
  return r;
}

train::Predictor make_predictor() {
  return train::Predictor(test::stream_checkpoint({{"type", "lstm"}, {"hidden", 20}, {"layers", 1}}, kN),
                          test::stream_log_columns(), "bench");
}

void BM_PredictRow(benchmark::State& state) {
  Eigen::setNbThreads(1);
  auto p = make_predictor();
  const auto data = rows();
  std::vector<double> row = data[0];
  std::int64_t i = 0, estimates = 0;
  for (auto _ : state) {
    const auto& src = data[static_cast<std::size_t>(i % kRows)];
    std::copy(src.begin(), src.end(), row.begin());
    row[0] = static_cast<double>(i) / test::kStreamRateHz;
    const auto* e = p.push(row.data());
    estimates += e != nullptr;
    benchmark::DoNotOptimize(e);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["estimates"] = static_cast<double>(estimates);
  state.counters["resets"] = static_cast<double>(p.resets());
}

// A CSV file of `lines` rows with the time running on, for the parsing benchmarks.
std::string csv_file(int lines) {
  const auto data = rows();
  std::string path = "/tmp/wavedir-bench-predict-" + std::to_string(getpid()) + ".csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  const auto header = test::stream_csv_header();
  std::fwrite(header.data(), 1, header.size(), f);
  for (int i = 0; i < lines; ++i) {
    auto row = data[static_cast<std::size_t>(i % kRows)];
    row[0] = i / test::kStreamRateHz;
    const auto line = test::stream_csv_line(row);
    std::fwrite(line.data(), 1, line.size(), f);
  }
  std::fclose(f);
  return path;
}

void predict_csv(benchmark::State& state, bool format) {
  Eigen::setNbThreads(1);
  constexpr int kLines = 200000;
  const auto path = csv_file(kLines);
  auto p = make_predictor();
  experiment::PredictionLine line(p.position_columns());
  auto reader = std::make_unique<io::StreamCsvReader>(path);
  std::vector<double> row;
  std::int64_t estimates = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    if (reader->next(row) != io::StreamCsvReader::Status::Row) {
      // The file's time restarts: a fresh predictor, outside the timing.
      state.PauseTiming();
      reader = std::make_unique<io::StreamCsvReader>(path);
      reader->next(row);
      p = make_predictor();
      state.ResumeTiming();
    }
    const auto* e = p.push(row.data());
    if (e) {
      ++estimates;
      if (format) bytes += line.format(*e).size();
    }
    benchmark::DoNotOptimize(e);
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations());
  state.counters["estimates"] = static_cast<double>(estimates);
  state.counters["resets"] = static_cast<double>(p.resets());
  if (format) state.counters["out_bytes_per_row"] = static_cast<double>(bytes) / static_cast<double>(estimates);
}

void BM_PredictRowCsv(benchmark::State& state) { predict_csv(state, false); }
void BM_PredictRowCsvOut(benchmark::State& state) { predict_csv(state, true); }

// The model's share of a row: the new row's input projection, then the window's recurrence and
// head from the n-1 stored projections (what Predictor::push does for the LSTM).
void BM_ModelRow(benchmark::State& state) {
  Eigen::setNbThreads(1);
  auto ckpt = test::stream_checkpoint({{"type", "lstm"}, {"hidden", 20}, {"layers", 1}}, kN);
  auto* lstm = dynamic_cast<models::LstmModel<float>*>(ckpt.model.get());
  std::vector<float> z(26), proj(static_cast<std::size_t>(kN * 80)), alt(kN - 1, 0.1f);
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = 0.01f * static_cast<float>(k) - 0.1f;
  std::vector<const float*> steps(kN - 1);
  float out[2];
  std::int64_t i = 0;
  for (auto _ : state) {
    lstm->project_row(z.data(), proj.data() + (i % kN) * 80);
    for (int k = 0; k < kN - 1; ++k) steps[static_cast<std::size_t>(k)] = proj.data() + ((i + 1 + k) % kN) * 80;
    lstm->forward_projected(steps.data(), 12, alt.data(), out);
    benchmark::DoNotOptimize(out);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ForwardSingle(benchmark::State& state) {
  Eigen::setNbThreads(1);
  auto ckpt = test::stream_checkpoint({{"type", "lstm"}, {"hidden", 20}, {"layers", 1}}, kN);
  ckpt.model->set_training(false);
  std::vector<float> x(static_cast<std::size_t>((kN - 1) * 26));
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 0.01f * static_cast<float>(k % 37) - 0.2f;
  float out[2];
  for (auto _ : state) {
    ckpt.model->forward_single(x.data(), out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

// WAVEDIR_BENCH_ITERATIONS=N runs each benchmark exactly N times instead of for 1 s: two runs
// with different N under an instruction counter give the instructions per row by difference,
// the setup cancelling out (scripts/cross-aarch64.sh; Debian's Google Benchmark 1.7 has no
// --benchmark_min_time=Nx).
int main(int argc, char** argv) {
  const char* fixed = std::getenv("WAVEDIR_BENCH_ITERATIONS");
  const long long iterations = fixed ? std::atoll(fixed) : 0;
  if (fixed && iterations <= 0) {
    std::fprintf(stderr, "bench_predict: WAVEDIR_BENCH_ITERATIONS=%s is not a positive count\n", fixed);
    return 2;
  }
  const std::pair<const char*, void (*)(benchmark::State&)> all[] = {{"BM_PredictRow", BM_PredictRow},
                                                                      {"BM_PredictRowCsv", BM_PredictRowCsv},
                                                                      {"BM_PredictRowCsvOut", BM_PredictRowCsvOut},
                                                                      {"BM_ModelRow", BM_ModelRow},
                                                                      {"BM_ForwardSingle", BM_ForwardSingle}};
  for (const auto& [name, fn] : all) {
    auto* b = benchmark::RegisterBenchmark(name, fn);
    if (iterations > 0) {
      b->Iterations(iterations);
    } else {
      b->MinTime(1.0);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
