// predict: the on-board estimate, streamed row by row (docs/predict.md).
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/experiment/predict_run.hpp"

namespace wavedir::app {

void add_predict_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input = "-", format, out, report;  // --model is declared with the command
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("predict");
  auto* cmd = add_command(app, spec, "stream estimates from a log or standard input, one line per row", o->common);
  cmd->add_option("--input,-i", o->input, "log to read (canonical CSV), or - for standard input (the default)");
  cmd->add_option("--format", o->format, "format file for a log from another export (a file, not a pipe)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "predictions CSV, written atomically at the end (default: standard output, "
                                      "one flushed line per row)");
  cmd->add_option("--report", o->report, "report JSON to write at the end (rows, estimates, resets per reason)");
  add_param_alias(cmd, o->common, "--smooth", "eval.smooth_s");
  cmd->callback([o, &spec] {
    if (!o->format.empty() && o->input == "-") throw ConfigError("--format reads a file: give it with --input");
    // --out and --report appear together at the end; standard output carries the stream, so
    // nothing else is printed there.
    run_command(
        spec, o->common,
        [&](const nlohmann::json& config) {
          const auto run = experiment::run_predict_command(o->common.files.paths("--model"), o->input, o->format, config,
                                                           {o->out, o->report});
          spdlog::info("predict: {} lines, {} estimates ({} steady), {} resets", run.stats.lines, run.stats.estimates,
                       run.stats.steady, run.stats.resets);
          return nlohmann::json();
        },
        {{"--input", {o->input}}, {"--format", {o->format}}, {"--out", {o->out}}, {"--report", {o->report}}});
  });
}

}  // namespace wavedir::app
