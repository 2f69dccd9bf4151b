// window: labelled, split and standardized windows (docs/design.md §4, §5).
#include "commands.hpp"
#include "common.hpp"
#include "wavedir/data/window.hpp"
#include "wavedir/experiment/stage_runs.hpp"

namespace wavedir::app {

void add_window_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::vector<std::string> inputs;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&data::window_section()};
  auto* cmd = app.add_subcommand("window", "make labelled windows, split and standardize them");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--input,-i", o->inputs, "segmented CSV (repeat for several trajectories)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "folder for train.safetensors, test.safetensors and report.json")->required();
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    for (const auto& input : o->inputs) plan.input("--input", input);
    plan.output_folder("--out", o->out);
    io::OutputTransaction outputs(plan);  // train, test and report.json: all or none
    OutputDir dir(o->out);
    const auto result = experiment::run_window_command(config, o->inputs, o->out);
    outputs.commit();
    dir.keep();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
