#pragma once
// The commands that produce data, as library functions returning their report: simulate, and
// the pipeline's clean, segment and window (docs/design.md §4, §6). Each takes the resolved config
// of the sections it reads, does the work, writes its outputs atomically and returns the
// report. clean, segment and window score nothing: their `metrics` are empty, `counts` hold the
// rows, drops and windows, `results` the rest; timings: seconds and rates, total_s once.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/io/report.hpp"
#include "wavedir/sim/simulate.hpp"

namespace wavedir::experiment {

// A command's outcome: the report it wrote (or would write) and prints.
struct StageRun {
  io::Report report;
  nlohmann::json to_report() const { return report.to_json(); }
};

// simulate: the `simulate` section; one CSV per trajectory, truth.json and report.json in
// out_dir (which must exist).
StageRun run_simulate_command(const nlohmann::json& config, const std::string& out_dir,
                                 const sim::ProgressCallback& progress = {});

// clean: `input` (read through `format_path` when given) to `output`; the report goes to
// `report_path` when not empty. ConfigError when `output` is the input.
StageRun run_clean_command(const nlohmann::json& config, const std::string& input, const std::string& format_path,
                              const std::string& output, const std::string& report_path);

// segment: `input` to `output`, with manual transects from `transects_path` when given.
StageRun run_segment_command(const nlohmann::json& config, const std::string& input, const std::string& transects_path,
                                const std::string& output, const std::string& report_path);

// window: the segmented `inputs` to out_dir/{train,test}.safetensors and out_dir/report.json
// (out_dir must exist).
StageRun run_window_command(const nlohmann::json& config, const std::vector<std::string>& inputs,
                               const std::string& out_dir);

}  // namespace wavedir::experiment
