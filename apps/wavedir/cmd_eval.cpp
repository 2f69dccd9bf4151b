// eval: a checkpoint scored on windows or raw logs (docs/design.md §8).
#include "commands.hpp"
#include "common.hpp"
#include "wavedir/io/format_params.hpp"
#include "wavedir/experiment/eval_run.hpp"
#include "wavedir/metrics/eval_params.hpp"

namespace wavedir::app {

void add_eval_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string model, format;
    std::vector<std::string> data;
    experiment::EvalOutputs outputs;
    bool causal = false;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&metrics::eval_section(), &io::format_section()};
  auto* cmd = app.add_subcommand("eval", "evaluate a model on a window file or on raw/cleaned logs");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--model,-m", o->model, "checkpoint written by `wavedir train`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--data,-d", o->data, "TEST.safetensors, or one or more logs (CSV, or exports with --format)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for logs from another export")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->outputs.report, "report JSON to write")->required();
  cmd->add_option("--predictions", o->outputs.predictions, "per-window predictions CSV");
  cmd->add_flag("--causal", o->causal,
                 "score raw logs as `wavedir predict` streams them: causal cleaning, no segmentation, steady rows only");
  add_param_alias(cmd, o->common, "--reference-dir", "eval.reference_dir_deg");
  add_param_alias(cmd, o->common, "--smooth", "eval.smooth_s");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    plan.input("--model", o->model);
    for (const auto& data : o->data) plan.input("--data", data);
    plan.input("--format", o->format);
    plan.output_file("--out", o->outputs.report);
    plan.output_file("--predictions", o->outputs.predictions);
    io::OutputTransaction outputs(plan);
    const auto result = experiment::run_eval_command(o->model, o->data, o->format, config, o->outputs, o->causal);
    outputs.commit();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
