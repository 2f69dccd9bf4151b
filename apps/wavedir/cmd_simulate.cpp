// simulate: physically based labelled USV logs (docs/design.md §6).
#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "wavedir/experiment/stage_runs.hpp"
#include "wavedir/sim/sim_params.hpp"

namespace wavedir::app {

void add_simulate_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&sim::simulate_section()};
  auto* cmd = app.add_subcommand("simulate", "simulate labelled USV logs in waves (one CSV per trajectory + truth.json)");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--out,-o", o->out, "output folder")->required();
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    plan.output_folder("--out", o->out);
    io::OutputTransaction outputs(plan);  // the logs, truth.json and report.json: all or none
    OutputDir dir(o->out);
    ProgressBar bar("simulate", "rows");
    const auto result = experiment::run_simulate_command(config, o->out, [&](std::size_t done, std::size_t total) {
      bar.update(static_cast<std::int64_t>(done), static_cast<std::int64_t>(total));
    });
    bar.finish();
    outputs.commit();
    dir.keep();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
