// The smallest embedding of wavedir's streaming estimate (docs/predict.md): what a ROS node or
// any other middleware would wrap. It reads a header line of canonical column names and then
// comma-separated rows on standard input, pushes each row into a wavedir::train::Predictor and
// prints "time,wave_dir_pred_deg,steady" for every estimate.
//   predict_example MODEL.safetensors < log.csv
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "wavedir/core/error.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/train/predictor.hpp"

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: predict_example MODEL.safetensors < LOG.csv\n";
    return 2;
  }
  try {
    std::string line;
    if (!std::getline(std::cin, line)) return 0;
    const auto columns = split(line);
    wavedir::train::Predictor predictor(wavedir::models::load_checkpoint(argv[1]), columns, argv[1]);
    // The middleware's logger would go here; resets are rare, one per event.
    predictor.set_reset_handler([](const wavedir::train::ResetEvent& e) { std::cerr << "reset: " << e.message << "\n"; });
    std::vector<double> row(columns.size());
    while (std::getline(std::cin, line)) {
      const auto cells = split(line);
      bool ok = cells.size() == columns.size();
      for (std::size_t k = 0; ok && k < cells.size(); ++k) {
        char* end = nullptr;
        row[k] = std::strtod(cells[k].c_str(), &end);
        ok = end != cells[k].c_str() && *end == '\0';
      }
      if (!ok) {
        predictor.push_unreadable("unreadable line '" + line.substr(0, 40) + "'");
        continue;
      }
      if (const auto* e = predictor.push(row.data())) {
        std::printf("%.3f,%.2f,%d\n", e->time, e->wave_dir_pred_deg, e->steady ? 1 : 0);
        std::fflush(stdout);  // one line per row, as it happens
      }
    }
  } catch (const wavedir::Error& e) {
    std::cerr << "predict_example: error: " << e.what() << "\n";
    return e.exit_code();
  }
  return 0;
}
