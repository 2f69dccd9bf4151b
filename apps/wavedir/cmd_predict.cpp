// predict: the on-board estimate, streamed row by row (docs/predict.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "common.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/experiment/predict_run.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/report.hpp"
#include "wavedir/metrics/eval_params.hpp"

namespace wavedir::app {

void add_predict_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string model, input = "-", format, out, report;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&metrics::eval_section(), &io::format_section()};
  auto* cmd = app.add_subcommand("predict", "stream estimates from a log or standard input, one line per row");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--model,-m", o->model, "checkpoint written by `wavedir train`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--input,-i", o->input, "log to read (canonical CSV), or - for standard input (the default)");
  cmd->add_option("--format", o->format, "format file for a log from another export (a file, not a pipe)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "predictions CSV, written atomically at the end (default: standard output, "
                                      "one flushed line per row)");
  cmd->add_option("--report", o->report, "report JSON to write at the end (rows, estimates, resets per reason)");
  add_param_alias(cmd, o->common, "--smooth", "eval.smooth_s");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    if (!o->format.empty() && o->input == "-") throw ConfigError("--format reads a file: give it with --input");
    auto plan = file_plan(o->common);
    plan.input("--model", o->model);
    plan.input("--input", o->input);
    plan.input("--format", o->format);
    plan.output_file("--out", o->out);
    plan.output_file("--report", o->report);
    io::OutputTransaction outputs(plan);  // --out and --report appear together at the end
    train::PredictorConfig pc;
    pc.smooth_s = metrics::eval_config_from_json(config.at("eval")).smooth_s;
    std::unique_ptr<io::AtomicFile> file;
    if (!o->out.empty()) file = std::make_unique<io::AtomicFile>(o->out);
    auto write = [&](const std::string& text) {
      if (file) {
        file->write(text);
      } else if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
        throw DataError("standard output: write failed");
      }
    };
    // The header as soon as the input's columns are known (they decide the position columns).
    std::vector<std::string> columns;
    std::unique_ptr<experiment::PredictionLine> line;
    const auto start = [&](const std::vector<std::string>& position_columns) {
      columns = experiment::stream_prediction_columns(position_columns);
      std::string header;
      for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
      write(header + "\n");
      line = std::make_unique<experiment::PredictionLine>(position_columns);
    };
    const auto stats = experiment::stream_predictions(
        o->model, o->input, o->format, pc, [&](const train::Estimate& e) { write(line->format(e)); }, start,
        io::format_overrides_from_config(config));
    if (file) file->commit();
    spdlog::info("predict: {} lines, {} estimates ({} steady), {} resets", stats.lines, stats.estimates, stats.steady,
                 stats.resets);
    if (!o->report.empty()) {
      io::Report report{"predict"};
      report.set_config(config);
      report.add_input(o->model, std::nullopt);
      if (o->input == "-") {
        report.add_input_hashed("-", "", stats.lines);  // a stream has no file to hash
      } else {
        report.add_input(o->input, stats.lines);
      }
      report.results() = stats.to_json();
      report.results()["columns"] = columns;
      report.finish();
      report.write(o->report);
    }
    outputs.commit();
  });
}

}  // namespace wavedir::app
