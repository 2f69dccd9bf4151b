// predict: the on-board estimate, streamed row by row (docs/predict.md).
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "common.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/experiment/predict_run.hpp"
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
    const auto result = experiment::run_predict_command(o->model, o->input, o->format, config, {o->out, o->report});
    spdlog::info("predict: {} lines, {} estimates ({} steady), {} resets", result.stats.lines, result.stats.estimates,
                 result.stats.steady, result.stats.resets);
    outputs.commit();
  });
}

}  // namespace wavedir::app
