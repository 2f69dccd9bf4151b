// window: labelled, split and standardized windows (docs/design.md §4, §5).
#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/experiment/stage_runs.hpp"

namespace wavedir::app {

void add_window_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::vector<std::string> inputs;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("window");
  auto* cmd = add_command(app, spec, "make labelled windows, split and standardize them", o->common);
  cmd->add_option("--input,-i", o->inputs, "segmented CSV (repeat for several trajectories)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "folder for train.safetensors, test.safetensors and report.json")->required();
  cmd->callback([o, &spec] {
    // train, test and report.json: all or none.
    run_command(spec, o->common, {{"--input", o->inputs}, {"--out", {o->out}}}, [&](const nlohmann::json& config) {
      return experiment::run_window_command(config, o->inputs, o->out).to_report();
    });
  });
}

}  // namespace wavedir::app
