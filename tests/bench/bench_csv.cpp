// Rows per second of the CSV reader and writer on a 30-column numeric log (the shape of a
// clean log). Run: build/tests/bench/bench_csv  (items_per_second = rows/s).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "wavedir/io/csv.hpp"

namespace {

constexpr int kColumns = 30;
constexpr int kRows = 200000;

std::string bench_path(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

std::vector<std::string> header() {
  std::vector<std::string> names;
  for (int c = 0; c < kColumns; ++c) names.push_back("c" + std::to_string(c));
  return names;
}

// Values like an INS log's: a time stamp and noisy channels with full double precision.
std::vector<double> row_values(int row) {
  std::vector<double> values(kColumns);
  values[0] = row / 40.0;
  for (int c = 1; c < kColumns; ++c) values[c] = std::sin(0.001 * row * c + c) * (c % 7 + 1) + 1e-3 * ((row * 2654435761u + c) % 1000);
  return values;
}

void write_log(const std::string& path) {
  wavedir::io::CsvWriter writer(path, header());
  for (int r = 0; r < kRows; ++r) writer.row(row_values(r));
  writer.commit();
}

void BM_CsvRead(benchmark::State& state) {
  const std::string path = bench_path("wavedir_bench_read.csv");
  write_log(path);
  double sum = 0.0;
  for (auto _ : state) {
    wavedir::io::CsvReader reader(path);
    while (reader.next())
      for (int c = 0; c < kColumns; ++c) sum += reader.number(c);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * kRows);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(std::filesystem::file_size(path)));
  std::remove(path.c_str());
}
BENCHMARK(BM_CsvRead)->Unit(benchmark::kMillisecond);

void BM_CsvWrite(benchmark::State& state) {
  const std::string path = bench_path("wavedir_bench_write.csv");
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < 1000; ++r) rows.push_back(row_values(r));
  for (auto _ : state) {
    wavedir::io::CsvWriter writer(path, header());
    for (int r = 0; r < kRows; ++r) writer.row(rows[static_cast<std::size_t>(r % 1000)]);
    writer.commit();
  }
  state.SetItemsProcessed(state.iterations() * kRows);
  std::remove(path.c_str());
}
BENCHMARK(BM_CsvWrite)->Unit(benchmark::kMillisecond);

// Read and write back: what a streaming stage pays for its I/O per row.
void BM_CsvReadWrite(benchmark::State& state) {
  const std::string in = bench_path("wavedir_bench_rw_in.csv"), out = bench_path("wavedir_bench_rw_out.csv");
  write_log(in);
  std::vector<double> row(kColumns);
  for (auto _ : state) {
    wavedir::io::CsvReader reader(in);
    wavedir::io::CsvWriter writer(out, reader.header());
    while (reader.next()) {
      for (int c = 0; c < kColumns; ++c) row[static_cast<std::size_t>(c)] = reader.number(c);
      writer.row(row);
    }
    writer.commit();
  }
  state.SetItemsProcessed(state.iterations() * kRows);
  std::remove(in.c_str());
  std::remove(out.c_str());
}
BENCHMARK(BM_CsvReadWrite)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
