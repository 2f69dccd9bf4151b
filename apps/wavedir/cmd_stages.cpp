// clean, segment, window: the data pipeline's three stages (issue 2, DESIGN.md §4, §5).
#include <chrono>
#include <filesystem>

#include "commands.hpp"
#include "common.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/report.hpp"

namespace wavedir::app {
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

void finish(io::Report& report, const std::string& report_path) {
  if (!report_path.empty()) report.write(report_path);
  print_result(report.to_json());
}

}  // namespace

void add_clean_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, format, out, report;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("clean", "drop bad rows and stationary periods, add sin/cos of the Euler angles");
  add_config_options(cmd, o->common);
  cmd->add_option("--input,-i", o->input, "raw log: canonical CSV, or an export read through --format")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for another export (configs/formats/)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "cleaned CSV to write")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->callback([o] {
    const auto config = resolve_config({&data::clean_section()}, o->common);
    const auto clean = data::clean_config_from_json(config["clean"]);
    check_not_an_input(o->out, {o->input});
    const auto start = std::chrono::steady_clock::now();
    const auto result = data::clean_log(o->input, o->format, o->out, clean);
    io::Report report("clean");
    report.set_config(config);
    report.add_input(o->input, result.rows_in);
    report.metrics() = result.to_json();
    report.timings()["total_s"] = seconds_since(start);
    report.timings()["rows_per_s"] = static_cast<double>(result.rows_in) / std::max(1e-9, seconds_since(start));
    finish(report, o->report);
  });
}

void add_segment_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, transects, out, report;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("segment", "cut a cleaned log into transects (straight runs at a steady heading)");
  add_config_options(cmd, o->common);
  cmd->add_option("--input,-i", o->input, "cleaned CSV")->required()->check(CLI::ExistingFile);
  cmd->add_option("--transects", o->transects, "manual transects JSON [[start_s, end_s], ...]; wins over automatic")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "segmented CSV to write")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->callback([o] {
    const auto config = resolve_config({&data::segment_section()}, o->common);
    const auto seg = data::segment_config_from_json(config["segment"]);
    check_not_an_input(o->out, {o->input});
    const auto start = std::chrono::steady_clock::now();
    const auto result = data::segment_log(o->input, o->transects, o->out, seg);
    io::Report report("segment");
    report.set_config(config);
    report.add_input(o->input, result.rows_in);
    if (!o->transects.empty()) report.add_input(o->transects, static_cast<std::int64_t>(result.transects.size()));
    report.metrics() = result.to_json();
    report.timings()["total_s"] = seconds_since(start);
    finish(report, o->report);
  });
}

void add_window_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::vector<std::string> inputs;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("window", "make labelled windows, split and standardize them");
  add_config_options(cmd, o->common);
  cmd->add_option("--input,-i", o->inputs, "segmented CSV (repeat for several trajectories)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "folder for train.safetensors, test.safetensors and report.json")->required();
  cmd->callback([o] {
    const auto config = resolve_config({&data::window_section()}, o->common);
    const auto win = data::window_config_from_json(config["window"]);
    const auto start = std::chrono::steady_clock::now();
    auto result = data::make_windows(o->inputs, win);
    // The checkpoint carries the window config so that eval can window new logs the same way.
    result.train.info["window_config"] = config["window"];
    result.test.info["window_config"] = config["window"];
    OutputDir dir(o->out);
    io::Report report("window");
    report.set_config(config);
    for (std::size_t k = 0; k < o->inputs.size(); ++k)
      report.add_input(o->inputs[k], result.report["sources"][k]["rows"].get<std::int64_t>());
    report.set_seed(win.seed);
    report.metrics() = result.report;
    const auto write_start = std::chrono::steady_clock::now();
    data::write_window_outputs(result, o->out);
    report.timings() = result.report["timings"];
    report.timings()["write_s"] = seconds_since(write_start);
    report.timings()["total_s"] = seconds_since(start);
    report.write(o->out + "/report.json");
    dir.keep();
    print_result(report.to_json());
  });
}

}  // namespace wavedir::app
