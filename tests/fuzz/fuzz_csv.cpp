// libFuzzer target: the canonical CSV reader without a format file (io::open_log on one file),
// every row read and every cell converted, as clean and eval read a log.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "wavedir/io/log_reader.hpp"

namespace {
// Rows per input: enough to cover every code path of a row, few enough to keep executions fast.
constexpr int kMaxRows = 10000;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = wavedir::fuzz::scratch_file("log.csv");
  wavedir::fuzz::write_file(path, {reinterpret_cast<const char*>(data), size});
  return wavedir::fuzz::run_one([&] {
    auto log = wavedir::io::open_log(path);
    std::vector<double> row;
    for (int i = 0; i < kMaxRows && log->next(row); ++i) {
      if (row.size() != log->columns().size()) std::abort();
      (void)log->row_text();
      (void)log->line();
    }
  });
}
