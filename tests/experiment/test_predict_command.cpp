// experiment::run_predict_command: the predictions file (header, then one line per estimate)
// and the report that `wavedir predict` writes, from the library alone.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "stream_fixture.hpp"
#include "temp_dir.hpp"
#include "wavedir/core/params.hpp"
#include "wavedir/experiment/predict_run.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/metrics/eval_params.hpp"

using namespace wavedir;

TEST_CASE("predict command: the header, a line per estimate, and the report's counts and columns", "[predict]") {
  test::TempDir dir;
  const auto model = dir.file("m.safetensors");
  test::save_stream_checkpoint(model, {{"type", "lstm"}}, 10);
  std::string csv = test::stream_csv_header();
  const int rows = 30;
  for (int i = 0; i < rows; ++i) csv += test::stream_csv_line(test::stream_log_row(i / test::kStreamRateHz, 0.4, 1.0));
  const auto log = dir.write("log.csv", csv);
  const nlohmann::json config = {{"eval", params::with_defaults(metrics::eval_section(), nlohmann::json::object())},
                                 {"format", params::with_defaults(io::format_section(), nlohmann::json::object())}};
  const auto predictions = dir.file("pred.csv"), report = dir.file("report.json");
  const auto result = experiment::run_predict_command({model}, log, "", config, {predictions, report});

  // The log has no fix: the position columns are north_m, east_m.
  const auto columns = experiment::stream_prediction_columns({"north_m", "east_m"});
  CHECK(result.columns == columns);
  CHECK(result.stats.lines == rows);
  CHECK(result.stats.estimates == rows - 9);  // one per row once the first window of n = 10 is full
  std::istringstream lines(test::read_text(predictions));
  std::string line, header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
  REQUIRE(std::getline(lines, line));
  CHECK(line == header);
  int estimates = 0;
  while (std::getline(lines, line)) ++estimates;
  CHECK(estimates == result.stats.estimates);

  const auto written = nlohmann::json::parse(test::read_text(report));
  CHECK(written["command"] == "predict");
  CHECK(written["results"]["columns"] == nlohmann::json(columns));
  CHECK(written["results"]["lines"] == rows);
  CHECK(written["results"]["estimates"] == rows - 9);
  CHECK(written["inputs"].size() == 2);  // the model and the log
}
