// eval: a checkpoint scored on windows or raw logs (docs/design.md §8).
#include "commands.hpp"
#include "driver.hpp"
#include "wavedir/experiment/eval_run.hpp"

namespace wavedir::app {

void add_eval_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string model, format;
    std::vector<std::string> data;
    ReportFlag report;
    experiment::EvalOutputs outputs;
    bool causal = false;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("eval");
  auto* cmd = add_command(app, spec, "evaluate a model on a window file or on raw/cleaned logs", o->common);
  cmd->add_option("--model,-m", o->model, "checkpoint written by `wavedir train`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--data,-d", o->data, "TEST.safetensors, or one or more logs (CSV, or exports with --format)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--format", o->format, "format file for logs from another export")->check(CLI::ExistingFile);
  add_report_flag(cmd, o->report, "REQUIRED: report JSON to write");
  cmd->add_option("--predictions", o->outputs.predictions, "per-window predictions CSV");
  cmd->add_flag("--causal", o->causal,
                 "score raw logs as `wavedir predict` streams them: causal cleaning, no segmentation, steady rows only");
  add_param_alias(cmd, o->common, "--reference-dir", "eval.reference_dir_deg");
  add_param_alias(cmd, o->common, "--smooth", "eval.smooth_s");
  cmd->callback([o, &spec] {
    check_report_flag(o->report, "eval", true);
    o->outputs.report = o->report.path;
    run_command(spec, o->common,
                {{"--model", {o->model}}, {"--data", o->data}, {"--format", {o->format}}, {"--report", {o->outputs.report}},
                 {"--predictions", {o->outputs.predictions}}},
                [&](const nlohmann::json& config) {
                  return experiment::run_eval_command(o->model, o->data, o->format, config, o->outputs, o->causal)
                      .to_report();
                });
  });
}

}  // namespace wavedir::app
