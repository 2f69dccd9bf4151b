// clean: the first stage of the data pipeline (docs/design.md §4).
#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/experiment/stage_runs.hpp"

namespace wavedir::app {

void add_clean_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, format, out, report;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("clean");
  auto* cmd = add_command(app, spec, "drop bad rows and stationary periods, add sin/cos of the Euler angles", o->common);
  cmd->add_option("--input,-i", o->input, "raw log: canonical CSV, or an export read through --format")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for another export (configs/formats/)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "cleaned CSV to write")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->callback([o, &spec] {
    run_command(spec, o->common,
                {{"--input", {o->input}}, {"--format", {o->format}}, {"--out", {o->out}}, {"--report", {o->report}}},
                [&](const nlohmann::json& config) {
                  return experiment::run_clean_command(config, o->input, o->format, o->out, o->report).to_report();
                });
  });
}

}  // namespace wavedir::app
