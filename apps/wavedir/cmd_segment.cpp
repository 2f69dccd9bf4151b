// segment: cuts a cleaned log into transects (docs/design.md §4).
#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/experiment/stage_runs.hpp"

namespace wavedir::app {

void add_segment_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string input, transects, out, report;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("segment");
  auto* cmd = add_command(app, spec, "cut a cleaned log into transects (straight runs at a steady heading)", o->common);
  cmd->add_option("--input,-i", o->input, "cleaned CSV")->required()->check(CLI::ExistingFile);
  cmd->add_option("--transects", o->transects, "manual transects JSON [[start_s, end_s], ...]; wins over automatic")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "segmented CSV to write")->required();
  cmd->add_option("--report", o->report, "also write the report JSON here");
  cmd->callback([o, &spec] {
    run_command(spec, o->common,
                {{"--input", {o->input}}, {"--transects", {o->transects}}, {"--out", {o->out}}, {"--report", {o->report}}},
                [&](const nlohmann::json& config) {
                  return experiment::run_segment_command(config, o->input, o->transects, o->out, o->report).to_report();
                });
  });
}

}  // namespace wavedir::app
