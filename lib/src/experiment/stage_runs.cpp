#include "wavedir/experiment/stage_runs.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <initializer_list>

#include "wavedir/core/error.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/sim/sim_params.hpp"

namespace wavedir::experiment {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Outputs never overwrite an input: inputs are never modified.
void check_not_an_input(const std::string& out, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs) {
    if (std::filesystem::exists(out) && std::filesystem::equivalent(out, in, ec))
      throw ConfigError("--out " + out + " is the input " + in + "; inputs are never modified");
  }
}

StageRun finished(io::Report report, const std::string& report_path) {
  report.finish();
  if (!report_path.empty()) report.write(report_path);
  return {std::move(report)};
}

// A data stage scores nothing, so its `metrics` stay empty (docs/design.md §10.3): the counts of
// its work (`count_keys` of what the stage reports) go under `counts`, the rest (the settings it
// applied, durations and statistics of the data, transects) under `results`.
void file_stage_report(io::Report& report, nlohmann::json stage, std::initializer_list<const char*> count_keys) {
  report.counts() = nlohmann::json::object();
  for (const char* key : count_keys) {
    report.counts()[key] = stage.at(key);
    stage.erase(key);
  }
  report.results() = std::move(stage);
}

}  // namespace

StageRun run_simulate_command(const nlohmann::json& config, const std::string& out_dir,
                                 const sim::ProgressCallback& progress) {
  io::Report report("simulate");
  const auto sim_config = sim::simulate_binder().read(config.at("simulate"));
  // Rows are streamed to their files as they are made: memory does not grow with the logs.
  const auto result = sim::write_simulation(sim_config, out_dir, progress, config["simulate"]);
  report.set_config(config);
  report.set_seed(config["simulate"]["seed"].get<std::uint64_t>());
  if (config["simulate"].contains("threads")) report.set_threads(config["simulate"]["threads"].get<int>());
  nlohmann::json files = nlohmann::json::array();
  for (const auto& t : result.trajectories)
    files.push_back({{"file", t.name + ".csv"}, {"rows", t.rows}, {"duration_s", t.duration_s},
                     {"faults", t.faults.size()}});
  report.results() = {{"trajectories", files}, {"rows", result.total_rows()}, {"truth", out_dir + "/truth.json"}};
  return finished(std::move(report), out_dir + "/report.json");
}

StageRun run_clean_command(const nlohmann::json& config, const std::string& input, const std::string& format_path,
                              const std::string& output, const std::string& report_path) {
  const auto clean_config = data::clean_binder().read(config.at("clean"));
  check_not_an_input(output, {input});
  io::Report report("clean");
  const auto start = std::chrono::steady_clock::now();
  std::string input_sha256;
  const auto result =
      data::clean_log(input, format_path, output, clean_config, io::format_overrides_from_config(config), &input_sha256);
  // Hashed as the log was read (a file that is no log, a sparse gigabyte, is refused by its
  // first block before it is hashed whole); a source that could not hash as it read (a
  // format's files) is hashed now. The output is still staged in the command's transaction: an
  // interrupt while hashing leaves none.
  const auto input_index = input_sha256.empty() ? report.add_input(input) : report.add_input_read(input, input_sha256);
  // Beside the log, how it was cleaned: segment, window and train carry it on to the checkpoint.
  data::write_provenance(output, {{"clean", config["clean"]}});
  report.set_config(config);
  report.set_input_rows(input_index, result.rows_in);
  file_stage_report(report, result.to_json(), {"rows_in", "rows_out", "rows_dropped", "pieces"});
  report.timings()["rows_per_s"] = static_cast<double>(result.rows_in) / std::max(1e-9, seconds_since(start));
  return finished(std::move(report), report_path);
}

StageRun run_segment_command(const nlohmann::json& config, const std::string& input, const std::string& transects_path,
                                const std::string& output, const std::string& report_path) {
  const auto segment_config = data::segment_binder().read(config.at("segment"));
  check_not_an_input(output, {input});
  nlohmann::json stages = data::read_provenance(input);  // how the input was cleaned, if it says
  stages["segment"] = config["segment"];
  io::Report report("segment");
  std::string input_sha256;
  const auto result = data::segment_log(input, transects_path, output, segment_config, &input_sha256);
  // The input hashed as it was read, as in clean, and the transects file once read (within its
  // bound), so that neither a gigabyte given as a log nor one given as transects is hashed
  // before refused.
  const auto input_index = input_sha256.empty() ? report.add_input(input) : report.add_input_read(input, input_sha256);
  data::write_provenance(output, stages);
  if (!transects_path.empty()) report.add_input(transects_path, static_cast<std::int64_t>(result.transects.size()));
  report.set_config(config);
  report.set_input_rows(input_index, result.rows_in);
  file_stage_report(report, result.to_json(), {"rows_in", "rows_out"});
  return finished(std::move(report), report_path);
}

StageRun run_window_command(const nlohmann::json& config, const std::vector<std::string>& inputs,
                               const std::string& out_dir) {
  const auto window_config = data::window_binder().read(config.at("window"));
  io::Report report("window");
  std::vector<std::string> input_sha256;
  auto result = data::make_windows(inputs, window_config, &input_sha256);
  // The checkpoint carries the window config so that eval can window new logs the same way.
  result.train.info["window_config"] = config["window"];
  result.test.info["window_config"] = config["window"];
  report.set_config(config);
  // Each input hashed as it was read, as in clean and segment.
  for (std::size_t k = 0; k < inputs.size(); ++k)
    report.add_input_read(inputs[k], input_sha256[k], result.report["sources"][k]["rows"].get<std::int64_t>());
  report.set_seed(window_config.split.seed);
  // The stage's timings go with the other timings, not among its results.
  report.timings() = result.report.value("timings", nlohmann::json::object());
  nlohmann::json stage = result.report;
  stage.erase("timings");
  file_stage_report(report, std::move(stage), {"windows"});
  const auto write_start = std::chrono::steady_clock::now();
  data::write_window_outputs(result, out_dir);
  report.timings()["write_s"] = seconds_since(write_start);
  return finished(std::move(report), out_dir + "/report.json");
}

}  // namespace wavedir::experiment
